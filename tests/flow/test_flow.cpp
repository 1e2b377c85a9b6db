// src/flow: the probability path, its conversions (Eq. 4, 7/21, 8, 9/24, 11, 12, 19, 23), samplers
// and guidance (Alg. 1-2, Eq. 13-17).
#include <cmath>
#include <functional>
#include <tuple>

#include "arflow/config.h"
#include "arflow/errors.h"
#include "arflow/flow.h"
#include "arflow/generate.h"
#include "arflow/guidance.h"
#include "arflow/model.h"
#include "arflow/physics.h"
#include "arflow/sampler.h"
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
// A small MLP G(x_t, t) -> x1_hat trained with Eq. 5 on 1-D samples: `draw()` gives a batch
// (x_t [512,1,1], x_1 [512,1,1], t [512]); Adam at 1e-2, then 1e-3 from anneal_at on (the regression
// target is noisy). Returned as the sampler's Predictor (x1_hat only).
Predictor trained_mlp(int steps, int anneal_at,
                      const std::function<std::tuple<torch::Tensor, torch::Tensor, torch::Tensor>()>& draw) {
  torch::nn::Sequential G(torch::nn::Linear(2, 64), torch::nn::SiLU(), torch::nn::Linear(64, 64), torch::nn::SiLU(),
                          torch::nn::Linear(64, 1));
  torch::optim::Adam opt(G->parameters(), 1e-2);
  auto in = [](const torch::Tensor& x, const torch::Tensor& t) {
    return torch::cat({x.reshape({x.size(0), 1}), t.reshape({x.size(0), 1})}, 1);
  };
  for (int step = 0; step < steps; ++step) {
    if (step == anneal_at)
      for (auto& group : opt.param_groups()) static_cast<torch::optim::AdamOptions&>(group.options()).lr(1e-3);
    auto [xt, x1, t] = draw();
    auto loss = (G->forward(in(xt, t)).reshape({512, 1, 1}) - x1).pow(2).mean();
    opt.zero_grad();
    loss.backward();
    opt.step();
  }
  return [G, in](const torch::Tensor& x, const torch::Tensor& t) mutable {
    return Prediction{G->forward(in(x, t)).reshape(x.sizes()), {}, {}};
  };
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
  auto v = velocity_from_x1(x1, x, t, kSigma);                            // Eq. 7
  EXPECT_LT(max_abs_diff(x1_from_velocity(v, x, t, kSigma), x1), 1e-12);  // Eq. 23
  // On the path the conditional velocity (Eq. 19) is what Eq. 7 gives for the true x_1.
  auto x0 = rand64({2, 6, 3});
  EXPECT_LT(
      max_abs_diff(velocity_from_x1(x1, interpolate(x0, x1, t, kSigma), t, kSigma), target_velocity(x0, x1, kSigma)),
      1e-12);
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
  Predictor predictor = trained_mlp(4000, 2500, [] {
    auto x0 = torch::randn({512, 1, 1}), x1 = 3 + 0.5 * torch::randn({512, 1, 1}), t = torch::rand({512});
    return std::make_tuple(interpolate(x0, x1, t, kSigma), x1, t);
  });
  auto out = sample_forward(predictor, torch::randn({4000, 1, 1}), 20, PredictionType::X1);
  EXPECT_NEAR(out.mean().item<double>(), 3.0, 0.06);
  // The same sampler with the exact posterior mean E[x_1 | x_t] (closed form for Gaussians) as G.
  Predictor exact = [&](const torch::Tensor& x, const torch::Tensor& t) {
    auto T = expand_time(t, x), a = 1 - (1 - kSigma) * T;
    return Prediction{3 + (0.25 * T) / (0.25 * T * T + a * a) * (x - 3 * T), {}, {}};
  };
  auto start = torch::randn({20000, 1, 1}, torch::kFloat64);
  auto ideal = sample_forward(exact, start, 20, PredictionType::X1);
  // With the exact posterior mean every step is affine in x, so the sampler maps x_0 to
  // slope x_0 + intercept. Recompute slope and intercept with scalar float64 arithmetic: the posterior
  // mean, Eq. 11 for x0_hat and Eq. 12 to the next time, step by step on the same grid.
  double slope = 1, intercept = 0;  // x = slope x_0 + intercept
  const auto grid = time_grid(20);
  for (int n = 0; n < 20; ++n) {
    const double t = grid[n], t2 = grid[n + 1], a = 1 - (1 - kSigma) * t, k = 0.25 * t / (0.25 * t * t + a * a);
    const double x1_slope = k * slope, x1_icpt = 3 + k * (intercept - 3 * t);                     // x1_hat
    const double x0_slope = (slope - t * x1_slope) / a, x0_icpt = (intercept - t * x1_icpt) / a;  // Eq. 11
    const double a2 = 1 - (1 - kSigma) * t2;
    slope = t2 * x1_slope + a2 * x0_slope;  // Eq. 12
    intercept = t2 * x1_icpt + a2 * x0_icpt;
  }
  EXPECT_LT(max_abs_diff(ideal, slope * start + intercept), 1e-12);
  EXPECT_NEAR(slope, 0.465, 0.001);    // 20 Euler steps shrink the spread: 0.5 becomes 0.465
  EXPECT_NEAR(intercept, 3.0, 0.001);  // and keep the mean
  // The trained network matches the same sampler bias, within what 4000 training steps reach.
  EXPECT_NEAR(out.std().item<double>() / 0.465, 1.0, 0.1);
}

TEST(BridgePath, EndpointsAreExactAndTheNoiseIsGammaSqrtTOneMinusT) {
  auto x0 = rand64({3, 5, 4}), x1 = rand64({3, 5, 4}), z = rand64({3, 5, 4});
  auto t = torch::tensor({0.0, 0.25, 1.0}, torch::kFloat64);
  EXPECT_EQ(max_abs_diff(bridge_interpolate(x0, x1, t, kSigma, 0, z), interpolate(x0, x1, t, kSigma)), 0);
  auto xt = bridge_interpolate(x0, x1, t, kSigma, 1.5, z);
  EXPECT_LT(max_abs_diff(xt[0], x0[0]), 1e-15);                   // t = 0: the actor, exact
  EXPECT_LT(max_abs_diff(xt[2], x1[2] + kSigma * x0[2]), 1e-15);  // t = 1: the reactor (+ sigma_min x_0)
  EXPECT_LT(max_abs_diff(xt[1], 0.25 * x1[1] + (1 - (1 - kSigma) * 0.25) * x0[1] + 1.5 * std::sqrt(0.1875) * z[1]),
            1e-14);
}

TEST(BridgePath, EachPosteriorStepKeepsTheMarginalVarianceGammaSquaredTOneMinusT) {
  // A state at t with variance g^2 t (1 - t) around the path, carried by Eq. 12 with Eq. 11's x0_hat
  // (scale (1 - t') / (1 - t)), plus the step's own noise, has variance g^2 t' (1 - t') at t'.
  const double g = 0.8;
  for (auto [t, t2] : std::vector<std::pair<double, double>>{{0.0, 0.2}, {0.2, 0.4}, {0.6, 0.8}, {0.3, 0.9}}) {
    const double carried = g * g * t * (1 - t) * std::pow((1 - t2) / (1 - t), 2),
                 own = bridge_step_std(g, 1 - t, 1 - t2);
    EXPECT_NEAR(carried + own * own, g * g * t2 * (1 - t2), 1e-12) << t << " " << t2;
  }
  EXPECT_EQ(bridge_step_std(g, 0.2, 0.0), 0);  // the step onto the generated endpoint adds nothing
  EXPECT_EQ(bridge_step_std(0, 0.6, 0.4), 0);  // no bridge: the paper's path
  EXPECT_NEAR(bridge_step_std(g, 0.6, 0.4), g * std::sqrt(0.2 * 0.4 / 0.6), 1e-15);
}

TEST(BridgePath, TheSamplerWandersOnTheWayAndEndsOnTheEndpointBothWays) {
  auto x0 = rand64({3, 7, 5}), x1 = rand64({3, 7, 5});
  Predictor oracle = [&](const torch::Tensor&, const torch::Tensor&) { return Prediction{x1, x0, {}}; };
  for (auto direction : {Direction::Forward, Direction::Reverse}) {
    SamplerOptions o = options(5, PredictionType::X1, direction);
    o.bridge = 0.8;
    double wandered = 0;
    o.hook = [&](StepState& s) {  // the state at each inner time is off the straight path
      if (s.step > 0)
        wandered = std::max(wandered, max_abs_diff(s.x_t, interpolate(x0, x1, torch::tensor(s.t), kSigma)));
    };
    const bool forward = direction == Direction::Forward;
    auto out = sample(oracle, forward ? x0 : x1 + kSigma * x0, o);
    EXPECT_GT(wandered, 0.1);
    // Forward: x1 + sigma_min x0_hat, whose noise is sigma_min's share; reverse: x0 exactly.
    EXPECT_LT(max_abs_diff(out, forward ? x1 + kSigma * x0 : x0), forward ? 1e-3 : 1e-12);
  }
}

TEST(BridgePath, FromOneActorTheSamplerDrawsTheSpreadOfItsReactionsAndTrainingLearnsIt) {
  // One actor x_0 = 0 and its reactions x_1 ~ N(3, 0.5^2). The straight path's sampler is a function
  // of x_0: one reaction. The bridge's draws a spread: with the exact posterior mean
  // E[x_1 | x_t] = 3 + k (x_t - 3 t), k = 0.25 / (0.25 t + g^2 (1 - t)), every step is affine in x
  // plus Gaussian noise, so the output's mean and variance follow by a scalar recursion.
  const double g = 1.0, sd = 0.5;
  const int steps = 20;
  auto k_of = [&](double t) { return sd * sd / (sd * sd * t + g * g * (1 - t)); };
  Predictor exact = [&](const torch::Tensor& x, const torch::Tensor& t) {
    const double tt = t[0].item<double>();
    return Prediction{3 + k_of(tt) * (x - 3 * tt), {}, {}};
  };
  SamplerOptions o = options(steps, PredictionType::X1);
  const auto start = torch::zeros({20000, 1, 1}, torch::kFloat64);
  torch::manual_seed(3);
  EXPECT_LT(sample(exact, start, o).std().item<double>(), 1e-12);  // no bridge: one reaction
  o.bridge = g;
  const auto out = sample(exact, start, o);
  double mean = 0, var = 0;  // x ~ N(mean, var)
  const auto grid = time_grid(steps);
  for (int n = 0; n < steps; ++n) {
    const double t = grid[n], t2 = grid[n + 1], a = 1 - (1 - kSigma) * t, a2 = 1 - (1 - kSigma) * t2, k = k_of(t);
    // x1_hat = k x + 3 (1 - k t); x0_hat (Eq. 11) = (x - t x1_hat) / a; next = t2 x1_hat + a2 x0_hat
    const double c = t2 * k + a2 * (1 - t * k) / a, d = 3 * (1 - k * t) * (t2 - a2 * t / a);
    const double own = bridge_step_std(g, 1 - t, 1 - t2);
    mean = c * mean + d;
    var = c * c * var + own * own;
  }
  EXPECT_NEAR(out.mean().item<double>(), mean, 0.02);
  EXPECT_NEAR(out.std().item<double>(), std::sqrt(var), 0.02);
  EXPECT_GT(std::sqrt(var), 0.4);  // most of the reactions' spread of 0.5

  // A small network trained on the bridge (Eq. 5 on bridge_interpolate) learns it.
  torch::manual_seed(0);
  Predictor trained = trained_mlp(3000, 2000, [&] {
    auto x0 = torch::zeros({512, 1, 1}), x1 = 3 + sd * torch::randn({512, 1, 1}), t = torch::rand({512});
    return std::make_tuple(bridge_interpolate(x0, x1, t, kSigma, g, torch::randn({512, 1, 1})), x1, t);
  });
  const auto learnt = sample(trained, torch::zeros({4000, 1, 1}), o);
  EXPECT_NEAR(learnt.mean().item<double>(), 3.0, 0.06);
  EXPECT_NEAR(learnt.std().item<double>() / std::sqrt(var), 1.0, 0.1);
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
  r.hook = [&](StepState& s) {
    down.push_back(s.t);
    EXPECT_LT(s.t_next, s.t);
  };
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

// ---------------------------------------------------------------- guidance (Alg. 1-2, Eq. 13-17)

namespace {

// An interpenetrating pair in normalised features: the actor standing still at the origin, the
// reactor (what G predicts) standing 0.15 m in front, the bodies deep in each other.
struct Scene {
  FeatureStats stats;
  torch::Tensor frame;   // [B,4] the clip frame
  torch::Tensor x0, x1;  // [B,T,336] normalised: actor, penetrating reactor
};
Scene penetrating_scene(int64_t B, int64_t T, torch::ScalarType dtype = torch::kFloat32) {
  torch::manual_seed(21);
  auto person = [&](double z) {
    auto p = torch::zeros({B, T, kNumRows, 3}, torch::kFloat64);
    p.narrow(2, 1, kNumJoints - 1).copy_(torch::randn({B, T, kNumJoints - 1, 3}, torch::kFloat64) * 0.1);
    p.select(2, 0).select(-1, 1).fill_(z > 0 ? M_PI : 0);  // the reactor faces the actor
    p.select(2, kTranslationRow).select(-1, 2).fill_(z);
    return p.to(dtype);
  };
  auto actor = person(0), reactor = person(0.15);
  Scene s;
  s.frame = clip_frame_of(actor);
  auto f0 = person_to_features(actor, s.frame).reshape({B, T, kFeatureDim});
  auto f1 = person_to_features(reactor, s.frame).reshape({B, T, kFeatureDim});
  auto both = torch::cat({f0, f1}).reshape({-1, kFeatureDim});
  s.stats = {both.mean(0), both.std(0).clamp_min(0.05)};
  s.x0 = normalise(f0, s.stats);
  s.x1 = normalise(f1, s.stats);
  return s;
}

// G that predicts the penetrating reactor plus whatever the state deviates from the straight path
// x0 -> x1 (so guidance pushes persist and G has a Jacobian for traditional guidance). Reverse:
// the x0 head predicts the actor plus the deviation.
Predictor follower(const Scene& s) {
  return [s](const torch::Tensor& x_t, const torch::Tensor& t) {
    auto deviation = x_t - interpolate(s.x0, s.x1, t, kSigma);
    return Prediction{s.x1 + deviation, s.x0 + deviation, {}};
  };
}

PhysicalMetrics scene_metrics(const Scene& s, const torch::Tensor& known, const torch::Tensor& generated) {
  const auto skeleton = Skeleton::default_adult();
  auto joints = [&](const torch::Tensor& x) {
    auto raw = denormalise(x, s.stats).reshape({x.size(0), x.size(1), kNumRows, 6});
    return person_joints(skeleton, features_to_person(raw, s.frame));
  };
  return physical_metrics(torch::stack({joints(known), joints(generated)}, 1));
}

torch::Tensor guided_sample(const Scene& s, const GuidanceOptions& g, Direction direction = Direction::Forward) {
  auto o = options(5, PredictionType::X1, direction);
  const auto& start = direction == Direction::Forward ? s.x0 : s.x1;
  auto parts = make_guidance(g, Skeleton::default_adult(), s.stats, o, start);
  o.hook = parts.hook;
  Predictor G = follower(s);
  if (parts.wrap_predictor) G = parts.wrap_predictor(G);
  return sample(G, start, o);
}

GuidanceOptions guidance(GuidanceKind kind, double lambda, double w = 0.7, double beta = 0) {
  GuidanceOptions g;
  g.kind = kind;
  g.lambda_pene = lambda;
  g.w = w;
  g.beta = beta;
  return g;
}

}  // namespace

TEST(Guidance, WithoutStrengthCorrectionOrRandomnessItIsPlainSamplingBitForBit) {
  auto s = penetrating_scene(2, 8);
  for (auto direction : {Direction::Forward, Direction::Reverse}) {
    const auto& start = direction == Direction::Forward ? s.x0 : s.x1;
    auto plain = sample(follower(s), start, options(5, PredictionType::X1, direction));
    EXPECT_TRUE(torch::equal(guided_sample(s, guidance(GuidanceKind::ReGuid, 0, 1, 0), direction), plain));
    EXPECT_TRUE(torch::equal(guided_sample(s, guidance(GuidanceKind::Traditional, 0, 0.3, 0), direction), plain));
    EXPECT_TRUE(torch::equal(guided_sample(s, guidance(GuidanceKind::None, 2, 0.3, 0), direction), plain));
    EXPECT_FALSE(
        torch::equal(guided_sample(s, guidance(GuidanceKind::ReGuid, 0, 0.7, 0), direction), plain));  // w acts
  }
}

TEST(Guidance, ReGuidAndTraditionalLowerIntersectionOfAnInterpenetratingPair) {
  auto s = penetrating_scene(2, 8);
  const auto none = scene_metrics(s, s.x0, guided_sample(s, guidance(GuidanceKind::None, 0)));
  EXPECT_EQ(none.if_percent, 100);
  EXPECT_GT(none.iv_cm3, 1000);
  for (auto kind : {GuidanceKind::ReGuid, GuidanceKind::Traditional}) {
    const auto guided = scene_metrics(s, s.x0, guided_sample(s, guidance(kind, 2)));
    EXPECT_LT(guided.iv_cm3, none.iv_cm3 / 4) << int(kind);
    EXPECT_LT(guided.if_percent, none.if_percent) << int(kind);
  }
  // reverse: the generated actor is pushed out of the known reactor
  const auto none_r = scene_metrics(s, s.x1, guided_sample(s, guidance(GuidanceKind::None, 0), Direction::Reverse));
  const auto re_r = scene_metrics(s, s.x1, guided_sample(s, guidance(GuidanceKind::ReGuid, 2), Direction::Reverse));
  EXPECT_LT(re_r.iv_cm3, none_r.iv_cm3 / 4);
}

TEST(Guidance, Eq13IsTheGradientStepInRawFeaturesWithFiniteDifferences) {
  auto s = penetrating_scene(1, 2, torch::kFloat64);
  const GuidanceLoss loss(Skeleton::default_adult(), denormalise(s.x0, s.stats), 0.5, 0);
  auto stepped = guided_endpoint(s.x1, loss, s.stats, 2.0);
  auto grad_raw = (s.x1 - stepped) * s.stats.std / 2.0;  // what Eq. 13 says it subtracted, in raw units
  auto raw = denormalise(s.x1, s.stats);
  EXPECT_GT(grad_raw.abs().max().item<double>(), 1e-3);
  // translation x, z of frame 1 and a few rotation entries
  for (int64_t k : {kTranslationRow * 6 + 0, kTranslationRow * 6 + 2, 3, 40, 100}) {
    const double h = 1e-6;
    auto e = torch::zeros_like(raw);
    e[0][1][k] = h;
    const double fd = (loss(raw + e).item<double>() - loss(raw - e).item<double>()) / (2 * h);
    EXPECT_NEAR(grad_raw[0][1][k].item<double>(), fd, 1e-6 + 1e-4 * std::abs(fd)) << k;
  }
}

TEST(Guidance, TheGradientByHandOfAFewFramesEqualsAutogradsOfTheLoss) {
  // B = 3, T = 6 (18 frames: by hand) against autograd of the same loss; float64 and float32.
  for (auto dtype : {torch::kFloat64, torch::kFloat32}) {
    auto s = penetrating_scene(3, 6, dtype);
    for (double touch : {-1.0, 0.0}) {
      const GuidanceLoss loss(Skeleton::default_adult(), denormalise(s.x0, s.stats), 0.5, 0, touch);
      auto raw = denormalise(s.x1, s.stats);
      auto by_hand = loss.gradient(raw);
      auto x = raw.detach().to(torch::kFloat64).requires_grad_(true);
      const GuidanceLoss loss64(Skeleton::default_adult(), denormalise(s.x0, s.stats).to(torch::kFloat64), 0.5, 0,
                                touch);
      auto expected = torch::autograd::grad({loss64(x)}, {x})[0];
      ASSERT_GT(expected.abs().max().item<double>(), 1e-3) << "the scene penetrates";
      EXPECT_EQ(by_hand.sizes(), raw.sizes());
      EXPECT_EQ(by_hand.scalar_type(), dtype);
      EXPECT_LT(max_abs_diff(by_hand, expected),
                (dtype == torch::kFloat64 ? 1e-10 : 1e-4) * expected.abs().max().item<double>())
          << touch;
    }
  }
}

TEST(Guidance, Eq14Eq16Eq17AndTheRandomDirection) {
  auto a = rand64({2, 3, 4}), b = rand64({2, 3, 4}), r = rand64({2, 3, 4});
  EXPECT_LT(max_abs_diff(corrected_start(a, b, 0.7), 0.7 * a + 0.3 * b), 1e-15);              // Eq. 14
  EXPECT_LT(max_abs_diff(mixed_direction(a, b, r, 0.25), 0.75 * (a - b) + 0.25 * r), 1e-15);  // Eq. 16
  // Eq. 17 with beta = 0 is Eq. 12; its mirror for reverse likewise
  for (double t : {0.2, 0.6, 1.0}) {
    EXPECT_LT(
        max_abs_diff(stochastic_reproject(b, a, mixed_direction(a, b, r, 0), t, kSigma), reproject(b, a, t, kSigma)),
        1e-14);
    EXPECT_LT(max_abs_diff(stochastic_reproject_reverse(a, mixed_direction(b, a, r, 0), t, kSigma),
                           reproject(b, a, t, kSigma)),
              1e-14);
  }
  torch::manual_seed(3);
  auto d = random_direction(a);
  EXPECT_LT(max_abs_diff(d.norm(2, -1), a.norm(2, -1)), 1e-12);  // each frame as long as d's
  torch::manual_seed(3);
  EXPECT_TRUE(torch::equal(random_direction(a), d));
}

TEST(Guidance, CorrelatedNoiseStaysStandardNormalWithCorrelationRhoToTheLagAndContinuesAcrossCalls) {
  torch::manual_seed(5);
  auto xi = torch::randn({64, 400, 8}, torch::kFloat64);
  EXPECT_TRUE(torch::equal(correlate_in_time(xi, 0), xi));
  const double rho = 0.9;
  auto e = correlate_in_time(xi, rho);
  EXPECT_TRUE(torch::equal(e.select(1, 0), xi.select(1, 0)));  // e_0 = xi_0
  // The recursion recomputed independently, in closed form: e_i = rho^i xi_0 + fresh sum_k rho^(i-k) xi_k.
  const double fresh = std::sqrt(1 - rho * rho);
  auto closed = std::pow(rho, 5) * xi.select(1, 0);
  for (int k = 1; k <= 5; ++k) closed = closed + fresh * std::pow(rho, 5 - k) * xi.select(1, k);
  EXPECT_LT(max_abs_diff(e.select(1, 5), closed), 1e-12);
  // Statistics past the start: unit variance, correlation rho^k at lag k (204,800 values each).
  auto tail = e.narrow(1, 50, 350);
  EXPECT_NEAR(tail.var().item<double>(), 1.0, 0.03);
  for (int lag : {1, 2, 5}) {
    auto a = tail.narrow(1, 0, 350 - lag), b = tail.narrow(1, lag, 350 - lag);
    EXPECT_NEAR((a * b).mean().item<double>(), std::pow(rho, lag), 0.03) << lag;
  }
  EXPECT_NEAR((xi.narrow(1, 0, 399) * xi.narrow(1, 1, 399)).mean().item<double>(), 0.0, 0.01);  // white
  // A stream's frame at a time, each continuing the last: the same process as one call.
  std::vector<torch::Tensor> frames = {correlate_in_time(xi.narrow(1, 0, 1), rho)};
  for (int i = 1; i < 10; ++i) frames.push_back(correlate_in_time(xi.narrow(1, i, 1), rho, frames.back()));
  EXPECT_LT(max_abs_diff(torch::cat(frames, 1), e.narrow(1, 0, 10)), 1e-12);
  // rho = 1: one direction for the whole clip.
  auto constant = correlate_in_time(xi, 1);
  EXPECT_TRUE(torch::equal(constant.select(1, 399), xi.select(1, 0)));
  EXPECT_THROW(correlate_in_time(xi.select(1, 0), rho), UserError);
  GuidanceOptions bad;
  bad.beta_correlation = 1.5;
  EXPECT_THROW(check_guidance(bad), UserError);
  // Through random_direction: each frame still as long as d's, and neighbouring frames' directions
  // agree far more than white noise's.
  auto d = torch::ones({4, 200, 336}, torch::kFloat64);
  torch::manual_seed(3);
  auto smooth = random_direction(d, nullptr, 0.97), white = random_direction(d);
  EXPECT_LT(max_abs_diff(smooth.norm(2, -1), d.norm(2, -1)), 1e-9);
  auto agreement = [](const torch::Tensor& r) {  // mean cosine of frame i and i+1
    auto u = r / r.norm(2, -1, true);
    return (u.narrow(1, 0, 199) * u.narrow(1, 1, 199)).sum(-1).mean().item<double>();
  };
  EXPECT_GT(agreement(smooth), 0.9);
  EXPECT_LT(std::abs(agreement(white)), 0.05);
}

TEST(Guidance, StochasticSamplingIsSeededAndGivesDifferentReactions) {
  auto s = penetrating_scene(3, 6);
  s.x0 = s.x0[0].expand_as(s.x0).contiguous();  // one actor three times
  s.x1 = s.x1[0].expand_as(s.x1).contiguous();
  auto run = [&](uint64_t seed, double beta) {
    torch::manual_seed(seed);
    return guided_sample(s, guidance(GuidanceKind::ReGuid, 2, 0.7, beta));
  };
  auto first = run(1, 0.05);
  EXPECT_TRUE(torch::equal(first, run(1, 0.05)));
  EXPECT_FALSE(torch::equal(first, run(2, 0.05)));
  EXPECT_GT(max_abs_diff(first[0], first[1]), 1e-3);      // three different reactions to one actor
  EXPECT_TRUE(torch::equal(run(1, 0)[0], run(2, 0)[1]));  // beta = 0: deterministic, all alike
  // more beta, more spread
  auto spread = [](const torch::Tensor& x) { return (x - x.mean(0)).pow(2).mean().item<double>(); };
  EXPECT_GT(spread(run(1, 0.2)), spread(first));
}

// Each step's share of the 5-step correction: the paper's values at a 5-step grid; over any grid
// the pushes sum to 5 lambda, the pulls multiply to w^5, and the random shares add in variance to
// 5 beta^2; whole (the paper's Alg. 2) at every step when scale_by_step is off.
TEST(Guidance, StepCorrectionsAddToTheFiveStepTotalAtAnyStepCount) {
  GuidanceOptions o;
  o.lambda_pene = 2;
  o.w = 0.7;
  o.beta = 0.05;
  const auto five = step_correction(o, 0.2);
  EXPECT_DOUBLE_EQ(five.lambda_pene, 2);
  EXPECT_DOUBLE_EQ(five.w, 0.7);
  EXPECT_DOUBLE_EQ(five.beta, 0.05);
  for (int steps : {5, 10, 100}) {
    double pushes = 0, pulls = 1, variance = 0;
    const auto grid = time_grid(steps);
    for (int n = 0; n < steps; ++n) {
      const auto c = step_correction(o, grid[n + 1] - grid[n]);
      pushes += c.lambda_pene;
      pulls *= c.w;
      variance += c.beta * c.beta;
    }
    EXPECT_NEAR(pushes, 5 * 2.0, 1e-9) << steps;
    EXPECT_NEAR(pulls, std::pow(0.7, 5), 1e-9) << steps;
    EXPECT_NEAR(variance, 5 * 0.05 * 0.05, 1e-12) << steps;
  }
  EXPECT_DOUBLE_EQ(step_correction(o, 0.01).lambda_pene, 0.1);
  o.beta = 0.9;
  EXPECT_DOUBLE_EQ(step_correction(o, 1.0).beta, 1.0);  // a share of the direction: at most all of it
  o.scale_by_step = false;
  const auto whole = step_correction(o, 0.01);
  EXPECT_DOUBLE_EQ(whole.lambda_pene, 2);
  EXPECT_DOUBLE_EQ(whole.w, 0.7);
  EXPECT_DOUBLE_EQ(whole.beta, 0.9);
  EXPECT_NE(describe(o).find("per_step=whole"), std::string::npos);
  o.scale_by_step = true;
  EXPECT_EQ(describe(o).find("per_step"), std::string::npos);
}

// smooth_in_time against the sum it is: y_i = (1-s) sum_{k<=i} s^(i-k) x_k + s^(i+1) y_{-1}, with
// y_{-1} = x_0 when no previous frame is given; white noise of variance v keeps (1-s)/(1+s) v.
TEST(Smoothing, IsTheCausalExponentialSumAndTakesTheNoisesShare) {
  torch::manual_seed(13);
  const double s = 0.7;
  auto x = torch::randn({2, 9, 5}, torch::kFloat64);
  auto previous = torch::randn({2, 5}, torch::kFloat64);
  auto by_sum = [&](const torch::Tensor& start) {
    std::vector<torch::Tensor> frames;
    for (int64_t i = 0; i < x.size(1); ++i) {
      auto y = std::pow(s, i + 1) * start;
      for (int64_t k = 0; k <= i; ++k) y = y + (1 - s) * std::pow(s, i - k) * x.select(1, k);
      frames.push_back(y);
    }
    return torch::stack(frames, 1);
  };
  EXPECT_LT(max_abs_diff(smooth_in_time(x, s, previous), by_sum(previous)), 1e-12);
  EXPECT_LT(max_abs_diff(smooth_in_time(x, s), by_sum(x.select(1, 0))), 1e-12);
  EXPECT_EQ(max_abs_diff(smooth_in_time(x, 0), x), 0.0);
  // Frame by frame, each call continuing the last output: the same as all at once.
  torch::Tensor last;
  std::vector<torch::Tensor> one_by_one;
  for (int64_t i = 0; i < x.size(1); ++i) {
    one_by_one.push_back(smooth_in_time(x.narrow(1, i, 1), s, last));
    last = one_by_one.back().select(1, 0);
  }
  EXPECT_LT(max_abs_diff(torch::cat(one_by_one, 1), smooth_in_time(x, s)), 1e-12);
  auto noise = torch::randn({1, 20000, 1}, torch::kFloat64);
  const double kept = smooth_in_time(noise, s).narrow(1, 100, 19900).var().item<double>();
  EXPECT_NEAR(kept, (1 - s) / (1 + s), 0.02);
  EXPECT_THROW(smooth_in_time(x, 1), UserError);
  EXPECT_THROW(smooth_in_time(x, -0.1), UserError);
}

TEST(Guidance, OutOfRangeValuesAreUserErrors) {
  for (auto bad : {guidance(GuidanceKind::ReGuid, -1), guidance(GuidanceKind::ReGuid, 2, 1.5),
                   guidance(GuidanceKind::ReGuid, 2, 0.7, -0.1), guidance(GuidanceKind::ReGuid, 2, 0.7, 1.01),
                   guidance(GuidanceKind::ReGuid, 2, std::nan(""))})
    EXPECT_THROW(check_guidance(bad), UserError);
  EXPECT_NO_THROW(check_guidance(guidance(GuidanceKind::ReGuid, 0, 1, 1)));
  EXPECT_EQ(parse_guidance("re-guid"), GuidanceKind::ReGuid);
  EXPECT_THROW(parse_guidance("reguid"), UserError);
}

TEST(Guidance, NoGradientReachesTheNetworkAndGuidedModelsGenerate) {
  auto config = config_preset("tiny");
  torch::manual_seed(4);
  auto net = std::make_shared<ARFlowNetImpl>(config.model);
  auto s = penetrating_scene(2, 8);
  auto model = make_arflow_model(config, net, s.stats, 0, torch::kCPU);
  auto known = denormalise(s.x0, s.stats);
  GenerateOptions plain;
  auto reference = model->generate(known, {}, plain);
  for (auto kind : {GuidanceKind::ReGuid, GuidanceKind::Traditional}) {
    GenerateOptions g;
    g.guidance = guidance(kind, 2, 0.7, 0.001);
    auto out = model->generate(known, {}, g);
    EXPECT_TRUE(torch::isfinite(out).all().item<bool>());
    EXPECT_FALSE(torch::equal(out, reference));
    for (const auto& p : net->parameters()) EXPECT_FALSE(p.grad().defined()) << int(kind);  // never through G's weights
  }
  GenerateOptions off;
  off.guidance = guidance(GuidanceKind::ReGuid, 0, 1, 0);
  EXPECT_TRUE(torch::equal(model->generate(known, {}, off), reference));  // the model path is bit for bit too
}

// ---------------------------------------------------------------- generation through G

TEST(Sampler, MultiStepGenerationIsCausalOnline) {
  // Changing actor frames after h leaves every generated frame <= h bit-identical (5 steps).
  torch::manual_seed(6);
  auto c = config_preset("tiny");
  c.model.dropout = 0;
  FeatureStats stats{torch::zeros({kFeatureDim}), torch::ones({kFeatureDim})};
  auto model = make_arflow_model(c, ARFlowNet(c.model).ptr(), stats, 0, torch::kCPU);
  auto x0 = torch::randn({2, 12, kFeatureDim});
  auto later = x0.clone();
  later.narrow(1, 7, 5).add_(torch::randn({2, 5, kFeatureDim}));
  GenerateOptions g;
  for (bool reverse : {false, true}) {
    g.reverse = reverse;
    auto a = model->generate(x0, {}, g), b = model->generate(later, {}, g);
    EXPECT_EQ(max_abs_diff(a.narrow(1, 0, 7), b.narrow(1, 0, 7)), 0.0) << reverse;
    EXPECT_GT(max_abs_diff(a.narrow(1, 7, 5), b.narrow(1, 7, 5)), 1e-4) << reverse;
  }
  // A wrapper around G (traditional guidance's place) sees every evaluation; the identity wrapper
  // changes nothing.
  int calls = 0;
  g.reverse = false;
  g.wrap_predictor = [&](const Predictor& G) {
    return Predictor([&calls, G](const torch::Tensor& x, const torch::Tensor& t) {
      ++calls;
      return G(x, t);
    });
  };
  auto wrapped = model->generate(x0, {}, g);
  EXPECT_EQ(calls, 5);
  g.wrap_predictor = nullptr;
  EXPECT_EQ(max_abs_diff(wrapped, model->generate(x0, {}, g)), 0.0);
}

// ---------------------------------------------------------------- the diffusion process of the baseline

#include "diffusion.h"

TEST(Diffusion, CosineScheduleAndRespacingAreReGenNets) {
  const auto full = cosine_schedule(1000);
  auto alpha_bar = [](double s) { return std::pow(std::cos((s + 0.008) / 1.008 * M_PI / 2), 2); };
  for (int i : {0, 1, 500, 998})
    EXPECT_NEAR(full.betas[i].item<double>(), 1 - alpha_bar((i + 1) / 1000.0) / alpha_bar(i / 1000.0), 1e-15) << i;
  EXPECT_NEAR(full.betas[0].item<double>(), 4.1284e-5, 1e-8);
  EXPECT_DOUBLE_EQ(full.betas[999].item<double>(), 0.999);                                // clipped
  EXPECT_EQ(respaced_timesteps(1000, 5), (std::vector<int64_t>{0, 200, 400, 600, 800}));  // "ddim5"
  EXPECT_EQ(respaced_timesteps(1000, 2), (std::vector<int64_t>{0, 500}));
  EXPECT_EQ(respaced_timesteps(1000, 100).size(), 100u);
  EXPECT_THROW(respaced_timesteps(1000, 999), UserError);
  const auto five = respace(full, respaced_timesteps(1000, 5));
  const double betas[] = {4.128e-5, 0.10220, 0.28045, 0.47471, 0.72553};  // guided-diffusion's SpacedDiffusion
  for (int k = 0; k < 5; ++k) EXPECT_NEAR(five.betas[k].item<double>(), betas[k], 2e-5) << k;
  EXPECT_NEAR(five.alphas_cumprod[4].item<double>(), full.alphas_cumprod[800].item<double>(), 1e-12);
}

TEST(Diffusion, AncestralStepIsTheGaussianPosteriorOfTheForwardProcess) {
  // x_{k-1} = sqrt(ab_{k-1}) x0 + sqrt(1 - ab_{k-1}) e1, x_k = sqrt(a_k) x_{k-1} + sqrt(1 - a_k) e2:
  // E[x_{k-1} | x_k, x0] and Var by Gaussian conditioning, in float64, against the step.
  const auto s = respace(cosine_schedule(1000), respaced_timesteps(1000, 5));
  auto x0 = torch::tensor({0.3, -1.2}, torch::kFloat64).unsqueeze(0),
       x_k = torch::tensor({0.8, 0.1}, torch::kFloat64).unsqueeze(0);
  for (int k = 1; k < 5; ++k) {
    const double ab = s.alphas_cumprod[k].item<double>(), ab_prev = s.alphas_cumprod[k - 1].item<double>();
    const double a = ab / ab_prev;
    const double mu_prev = std::sqrt(ab_prev), mu_k = std::sqrt(ab);  // times x0
    const double cov = std::sqrt(a) * (1 - ab_prev), var_k = 1 - ab;
    auto mean = mu_prev * x0 + cov / var_k * (x_k - mu_k * x0);
    const double var = (1 - ab_prev) - cov * cov / var_k;
    auto zero = torch::zeros_like(x0), one = torch::ones_like(x0);
    EXPECT_LT((ancestral_step(s, k, x_k, x0, zero) - mean).abs().max().item<double>(), 1e-12) << k;
    EXPECT_NEAR((ancestral_step(s, k, x_k, x0, one) - mean)[0][0].item<double>(), std::sqrt(var), 1e-12) << k;
  }
  EXPECT_LT((ancestral_step(s, 0, x_k, x0, torch::ones_like(x0)) - x0).abs().max().item<double>(),
            1e-9);  // the last step lands on x0_hat
  // The forward process at index k.
  auto noise = torch::tensor({0.5, 0.5}, torch::kFloat64).unsqueeze(0);
  const double ab = s.alphas_cumprod[3].item<double>();
  EXPECT_LT((diffuse(s, x0, torch::tensor({3}), noise) - (std::sqrt(ab) * x0 + std::sqrt(1 - ab) * noise))
                .abs()
                .max()
                .item<double>(),
            1e-12);
}
