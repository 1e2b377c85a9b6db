// src/flow: the probability path, its conversions (Eq. 4, 7/21, 8, 9/24, 11, 12, 19, 23) and samplers.
#include "arflow/flow.h"
#include "test_helpers.h"

using namespace arflow;
using arflow::testing::max_abs_diff;

namespace {
const double kSigma = 1e-4;
torch::Tensor rand64(std::vector<int64_t> s) { return torch::randn(s, torch::kFloat64); }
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
    auto forward = sample_forward(x1_oracle, x0, steps, PredictionType::X1, kSigma);
    EXPECT_LT(max_abs_diff(forward, x1 + kSigma * x0), 1e-12) << steps;
    EXPECT_LT(max_abs_diff(sample_forward(v_oracle, x0, steps, PredictionType::V, kSigma), x1 + kSigma * x0), 1e-12);
    // Reverse: from the reaction back to the action, exactly x_0 at t = 0.
    EXPECT_LT(max_abs_diff(sample_reverse(x1_oracle, x1 + kSigma * x0, steps, PredictionType::X1, kSigma), x0), 1e-12) << steps;
    EXPECT_LT(max_abs_diff(sample_reverse(v_oracle, x1 + kSigma * x0, steps, PredictionType::V, kSigma), x0), 1e-12);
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
  auto out = sample_forward(predictor, torch::randn({4000, 1, 1}), 20, PredictionType::X1, kSigma);
  EXPECT_NEAR(out.mean().item<double>(), 3.0, 0.06);
  EXPECT_NEAR(out.std().item<double>(), 0.5, 0.08);
  // The same sampler with the exact posterior mean E[x_1 | x_t] (closed form for Gaussians) as G.
  Predictor exact = [&](const torch::Tensor& x, const torch::Tensor& t) {
    auto T = expand_time(t, x), a = 1 - (1 - kSigma) * T;
    return Prediction{3 + (0.25 * T) / (0.25 * T * T + a * a) * (x - 3 * T), {}, {}};
  };
  auto ideal = sample_forward(exact, torch::randn({20000, 1, 1}, torch::kFloat64), 20, PredictionType::X1, kSigma);
  EXPECT_NEAR(ideal.mean().item<double>(), 3.0, 0.02);
  EXPECT_NEAR(ideal.std().item<double>(), 0.5, 0.05);  // 20 Euler steps: 0.465 (numpy recompute)
}
