// src/flow: the probability path, its conversions (Eq. 4, 7/21, 8, 9/24, 11, 12, 19, 23) and samplers.
#include "arflow/flow.h"
#include "arflow/sampler.h"
#include "arflow/errors.h"
#include "test_helpers.h"

using namespace arflow;
using arflow::testing::max_abs_diff;

namespace {
const double kSigma = 1e-4;
torch::Tensor rand64(std::vector<int64_t> s) { return torch::randn(s, torch::kFloat64); }
SamplerOptions options(int steps, PredictionType type, Direction direction = Direction::Forward) {
  SamplerOptions o;
  o.steps = steps;
  o.prediction = type;
  o.direction = direction;
  o.sigma_min = kSigma;
  return o;
}
torch::Tensor sample_forward(const Predictor& G, const torch::Tensor& x, int steps, PredictionType type) {
  return sample(G, x, options(steps, type));
}
torch::Tensor sample_reverse(const Predictor& G, const torch::Tensor& x, int steps, PredictionType type) {
  return sample(G, x, options(steps, type, Direction::Reverse));
}
}  // namespace

TEST(FlowPath, InterpolationEndpointsAndInverses) {
  auto x0 = rand64({3, 5, 4}), x1 = rand64({3, 5, 4});
  auto t = torch::tensor({0.0, 0.3, 0.8}, torch::kFloat64);
  auto xt = interpolate(x0, x1, t, kSigma);
  // Eq. 4 by hand for sample 1 (t = 0.3)
  EXPECT_LT(max_abs_diff(xt[1], 0.3 * x1[1] + (1 - (1 - kSigma) * 0.3) * x0[1]), 1e-15);
  EXPECT_LT(max_abs_diff(xt[0], x0[0]), 1e-15);  // t = 0 is the actor
  auto at_one = interpolate(x0, x1, torch::ones({3}, torch::kFloat64), kSigma);
  EXPECT_LT(max_abs_diff(at_one, x1 + kSigma * x0), 1e-15);  // t = 1: the reactor (+ sigma_min x_0)
  // Eq. 11 recovers x_0 from the true x_1 (the paper's form equals (x_t - t x_1) / (1 - (1-s) t)).
  EXPECT_LT(max_abs_diff(x0_from_x1(x1, xt, t, kSigma), x0), 1e-12);
  // Its mirror recovers x_1 from the true x_0 (t > 0).
  auto tp = torch::tensor({0.2, 0.5, 1.0}, torch::kFloat64);
  EXPECT_LT(max_abs_diff(x1_from_x0(x0, interpolate(x0, x1, tp, kSigma), tp, kSigma), x1), 1e-12);
}

TEST(FlowPath, VelocityAndX1ConversionsInvertEachOther) {
  auto x = rand64({2, 6, 3}), x1 = rand64({2, 6, 3});
  auto t = torch::tensor({0.1, 0.9}, torch::kFloat64);
  auto v = velocity_from_x1(x1, x, t, kSigma);                        // Eq. 7
  EXPECT_LT(max_abs_diff(x1_from_velocity(v, x, t, kSigma), x1), 1e-12);  // Eq. 23
  // On the path the conditional velocity (Eq. 19) is what Eq. 7 gives for the true x_1.
  auto x0 = rand64({2, 6, 3});
  EXPECT_LT(max_abs_diff(velocity_from_x1(x1, interpolate(x0, x1, t, kSigma), t, kSigma), target_velocity(x0, x1, kSigma)), 1e-12);
  // And it is the time derivative of Eq. 4 (central finite difference).
  const double h = 1e-6;
  auto d = (interpolate(x0, x1, t + h, kSigma) - interpolate(x0, x1, t - h, kSigma)) / (2 * h);
  EXPECT_LT(max_abs_diff(d, target_velocity(x0, x1, kSigma)), 1e-8);
}

TEST(FlowSteps, Eq9IsEq8WithEq7AndEq12WithEq11) {
  auto x = rand64({2, 4, 3}), x1_hat = rand64({2, 4, 3});
  for (auto [t, t2] : std::vector<std::pair<double, double>>{{0.0, 0.2}, {0.4, 0.6}, {0.8, 1.0}}) {
    auto tt = torch::full({2}, t, torch::kFloat64);
    auto eq9 = euler_step_x1(x, x1_hat, t, t2, kSigma);
    EXPECT_LT(max_abs_diff(eq9, euler_step_v(x, velocity_from_x1(x1_hat, x, tt, kSigma), t, t2)), 1e-12);
    EXPECT_LT(max_abs_diff(eq9, reproject(x1_hat, x0_from_x1(x1_hat, x, tt, kSigma), t2, kSigma)), 1e-12);
  }
  EXPECT_EQ(time_grid(5), (std::vector<double>{0, 0.2, 0.4, 0.6, 0.8, 1.0}));
}

TEST(FlowSampler, OracleReproducesTheTargetForAnyStepCount) {
  auto x0 = rand64({3, 7, 5}), x1 = rand64({3, 7, 5});
  Predictor x1_oracle = [&](const torch::Tensor&, const torch::Tensor&) { return Prediction{x1, x0, {}}; };
  Predictor v_oracle = [&](const torch::Tensor&, const torch::Tensor&) {
    return Prediction{{}, {}, target_velocity(x0, x1, kSigma)};
  };
  for (int steps : {1, 2, 5, 10, 100}) {
    // The path's endpoint is x_1 + sigma_min x_0 (Eq. 4 at t = 1): exact up to float64 rounding.
    auto forward = sample_forward(x1_oracle, x0, steps, PredictionType::X1);
    EXPECT_LT(max_abs_diff(forward, x1 + kSigma * x0), 1e-12) << steps;
    EXPECT_LT(max_abs_diff(sample_forward(v_oracle, x0, steps, PredictionType::V), x1 + kSigma * x0), 1e-12);
    // Reverse: from the reaction back to the action, exactly x_0 at t = 0.
    EXPECT_LT(max_abs_diff(sample_reverse(x1_oracle, x1 + kSigma * x0, steps, PredictionType::X1), x0), 1e-12) << steps;
    EXPECT_LT(max_abs_diff(sample_reverse(v_oracle, x1 + kSigma * x0, steps, PredictionType::V), x0), 1e-12);
  }
}

TEST(FlowSampler, TrainedOnGaussianToGaussianMatchesTheTargetMoments) {
  // x_0 ~ N(0, 1) -> x_1 ~ N(3, 0.5^2), independent coupling; G: a small MLP trained with Eq. 5.
  torch::manual_seed(0);
  torch::nn::Sequential G(torch::nn::Linear(2, 64), torch::nn::SiLU(), torch::nn::Linear(64, 64), torch::nn::SiLU(),
                          torch::nn::Linear(64, 1));
  torch::optim::Adam opt(G->parameters(), 1e-2);
  for (int step = 0; step < 4000; ++step) {
    if (step == 2500)  // anneal: the regression target is noisy
      for (auto& g : opt.param_groups()) static_cast<torch::optim::AdamOptions&>(g.options()).lr(1e-3);
    auto x0 = torch::randn({512, 1, 1}), x1 = 3 + 0.5 * torch::randn({512, 1, 1}), t = torch::rand({512});
    auto xt = interpolate(x0, x1, t, kSigma);
    auto pred = G->forward(torch::cat({xt.reshape({512, 1}), t.reshape({512, 1})}, 1)).reshape({512, 1, 1});
    auto loss = (pred - x1).pow(2).mean();
    opt.zero_grad();
    loss.backward();
    opt.step();
  }
  Predictor predictor = [&](const torch::Tensor& x, const torch::Tensor& t) {
    auto in = torch::cat({x.reshape({x.size(0), 1}), t.reshape({x.size(0), 1})}, 1);
    return Prediction{G->forward(in).reshape(x.sizes()), {}, {}};
  };
  auto out = sample_forward(predictor, torch::randn({4000, 1, 1}), 20, PredictionType::X1);
  EXPECT_NEAR(out.mean().item<double>(), 3.0, 0.06);
  EXPECT_NEAR(out.std().item<double>(), 0.5, 0.08);
  // The same sampler with the exact posterior mean E[x_1 | x_t] (closed form for Gaussians) as G.
  Predictor exact = [&](const torch::Tensor& x, const torch::Tensor& t) {
    auto T = expand_time(t, x), a = 1 - (1 - kSigma) * T;
    return Prediction{3 + (0.25 * T) / (0.25 * T * T + a * a) * (x - 3 * T), {}, {}};
  };
  auto ideal = sample_forward(exact, torch::randn({20000, 1, 1}, torch::kFloat64), 20, PredictionType::X1);
  EXPECT_NEAR(ideal.mean().item<double>(), 3.0, 0.02);
  EXPECT_NEAR(ideal.std().item<double>(), 0.5, 0.05);  // 20 Euler steps: 0.465 (numpy recompute)
}

TEST(FlowSampler, X0FromVelocityIsExactAtEveryTime) {
  auto x0 = rand64({2, 3, 4}), x1 = rand64({2, 3, 4});
  for (double t : {0.0, 0.5, 1.0}) {
    auto tt = torch::full({2}, t, torch::kFloat64);
    auto xt = interpolate(x0, x1, tt, kSigma);
    EXPECT_LT(max_abs_diff(x0_from_velocity(target_velocity(x0, x1, kSigma), xt, tt), x0), 1e-12) << t;
  }
}

TEST(FlowSampler, TheHookSeesEachStepWithGradientsAndItsEditsAreUsed) {
  auto x0 = rand64({2, 3, 4}), x1 = rand64({2, 3, 4});
  int calls = 0;
  std::vector<double> times;
  Predictor garbage = [&](const torch::Tensor& x, const torch::Tensor&) {
    EXPECT_FALSE(torch::GradMode::is_enabled());  // G never runs with gradients
    ++calls;
    return Prediction{torch::zeros_like(x), torch::zeros_like(x), {}};
  };
  auto o = options(4, PredictionType::X1);
  o.hook = [&](StepState& s) {
    EXPECT_TRUE(torch::GradMode::is_enabled());
    EXPECT_TRUE(torch::equal(s.x_start, x0));
    times.push_back(s.t);
    EXPECT_NEAR(s.t_next - s.t, 0.25, 1e-12);
    // A differentiable loss of x1_hat inside the hook (what RE-GUID does through FK).
    auto y = s.x1_hat.clone().requires_grad_(true);
    auto loss = (y - x1).pow(2).sum();
    auto grad = torch::autograd::grad({loss}, {y})[0];
    s.x1_hat = y.detach() - 0.5 * grad;  // one exact Newton step: x1
    s.x0_hat = x0;
  };
  auto out = sample(garbage, x0, o);
  EXPECT_EQ(calls, 4);
  EXPECT_EQ(times, (std::vector<double>{0, 0.25, 0.5, 0.75}));
  EXPECT_LT(max_abs_diff(out, x1 + kSigma * x0), 1e-12);  // the edited endpoints were followed
  // Reverse: the times run down, x_start is the reaction.
  auto r = options(2, PredictionType::X1, Direction::Reverse);
  std::vector<double> down;
  r.hook = [&](StepState& s) { down.push_back(s.t); EXPECT_LT(s.t_next, s.t); };
  sample(garbage, x1, r);
  EXPECT_EQ(down, (std::vector<double>{1.0, 0.5}));
  // Without the x0 head, reverse x1-prediction is refused; x0 from the head is used when asked.
  Predictor no_head = [&](const torch::Tensor& x, const torch::Tensor&) { return Prediction{x, {}, {}}; };
  EXPECT_THROW(sample(no_head, x1, r), UserError);
  Predictor oracle = [&](const torch::Tensor&, const torch::Tensor&) { return Prediction{x1, x0, {}}; };
  auto head = options(3, PredictionType::X1);
  head.x0_from_head = true;
  EXPECT_LT(max_abs_diff(sample(oracle, x0, head), x1 + kSigma * x0), 1e-12);
}
