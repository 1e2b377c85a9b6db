// src/train: the losses (Eq. 5, 6 and ours), the training loop, checkpoints and resume, the
// data-parallel pieces, and a short run's quality.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <set>

#include "arflow/checkpoint.h"
#include "arflow/dataset.h"
#include "arflow/errors.h"
#include "arflow/generate.h"
#include "arflow/loader.h"
#include "arflow/model.h"
#include "arflow/pair_layout.h"
#include "arflow/rotation.h"
#include "arflow/train.h"
#include "files.h"
#include "synth.h"
#include "test_helpers.h"

using namespace arflow;
using arflow::testing::expect_user_error;
using arflow::testing::max_abs_diff;
using arflow::testing::TempDir;

TEST(Losses, FlowMatchingLossIsTheMaskedMeanSquare) {
  auto pred = torch::zeros({1, 3, 2}), target = torch::tensor({1.f, 1.f, 2.f, 2.f, 9.f, 9.f}).reshape({1, 3, 2});
  auto mask = torch::tensor({true, true, false}).reshape({1, 3});
  EXPECT_NEAR(flow_matching_loss(pred, target, mask).item<float>(), (1 + 1 + 4 + 4) / 4.0, 1e-6);
}

namespace {
// A random person's features [1,T,336] (float64): small joint rotations, root at (x, 0, z).
torch::Tensor random_person(int64_t T, double x, double z) {
  auto p = torch::randn({T, kNumRows, 3}, torch::kFloat64) * 0.3;
  p.select(1, kTranslationRow).zero_();
  p.select(1, kTranslationRow).select(1, 0).fill_(x);
  p.select(1, kTranslationRow).select(1, 2).fill_(z);
  return person_to_features(p, torch::zeros({kClipFrameDim}, torch::kFloat64)).reshape({1, T, kFeatureDim});
}
// Both persons moved by one rigid motion: rotation by `yaw` about the vertical axis through the
// world origin, then a shift. features [1,T,336] -> same.
torch::Tensor move_rigidly(const torch::Tensor& features, double yaw, const torch::Tensor& shift) {
  auto f = features.clone().reshape({1, -1, kNumRows, 6});
  auto Ry = axis_angle_to_matrix(torch::tensor({0.0, yaw, 0.0}, torch::kFloat64));
  auto root = rotation_6d_to_matrix(f.select(2, 0));
  f.select(2, 0).copy_(matrix_to_rotation_6d(torch::matmul(Ry, root)));
  // The pelvis (rest offset p0 + translation) must move rigidly: t' = Ry (t + p0) - p0 + shift.
  auto p0 = Skeleton::default_adult().rest_joints[0].to(torch::kFloat64);
  auto t = f.select(2, kTranslationRow).narrow(-1, 0, 3);
  t.copy_(torch::matmul(t + p0, Ry.t()) - p0 + shift);
  return f.reshape({1, -1, kFeatureDim});
}
double inter(const torch::Tensor& x0, const torch::Tensor& x1, const torch::Tensor& x1_hat) {
  auto mask = torch::ones({x0.size(0), x0.size(1)}, torch::kBool);
  return interaction_loss(Skeleton::default_adult(), x0, x1, x1_hat, mask).total().item<double>();
}
}  // namespace

TEST(Losses, InteractionLossDependsOnTheActor) {
  torch::manual_seed(3);
  const int64_t T = 5;
  auto x0 = random_person(T, 0, 0), x1 = random_person(T, 0.2, 0.8), x1_hat = random_person(T, -0.1, 1.1);
  const double base = inter(x0, x1, x1_hat);
  EXPECT_GT(base, 1e-4);
  EXPECT_LT(inter(x0, x1, x1), 1e-20);  // the truth itself: 0, whatever the actor
  // Only the actor moves (steps towards the reactors / turns / changes pose): the loss changes.
  auto stepped = x0.clone().reshape({1, T, kNumRows, 6});
  stepped.select(2, kTranslationRow).select(-1, 2).add_(0.5);
  EXPECT_GT(std::abs(inter(stepped.reshape({1, T, kFeatureDim}), x1, x1_hat) - base), 1e-3);
  EXPECT_GT(std::abs(inter(move_rigidly(x0, 1.0, torch::zeros({3}, torch::kFloat64)), x1, x1_hat) - base), 1e-3);
  EXPECT_GT(std::abs(inter(random_person(T, 0, 0), x1, x1_hat) - base), 1e-4);
  // Both persons (and the prediction) moved by one rigid motion about the vertical: unchanged.
  const auto shift = torch::tensor({1.5, 0.0, -2.0}, torch::kFloat64);
  for (double yaw : {0.7, -2.5, 3.1}) {
    const double moved =
        inter(move_rigidly(x0, yaw, shift), move_rigidly(x1, yaw, shift), move_rigidly(x1_hat, yaw, shift));
    EXPECT_NEAR(moved, base, 1e-9 * std::max(1.0, base)) << yaw;
  }
  // Each part is reported and they add up to the total.
  auto mask = torch::ones({1, T}, torch::kBool);
  auto terms = interaction_loss(Skeleton::default_adult(), x0, x1, x1_hat, mask);
  EXPECT_NEAR((terms.body + terms.orient + terms.transl).item<double>(), base, 1e-12);
  for (const auto& part : {terms.body, terms.orient, terms.transl}) EXPECT_GT(part.item<double>(), 0);
}

TEST(Losses, InteractionLossByHandOnAToyPose) {
  // One frame, everybody in the rest pose. Actor at the origin, true reactor 1 m ahead facing it
  // (turned by pi), predicted reactor 2 m ahead turned by pi - a.
  const double a = 0.5;
  auto person = [](double z, double yaw) {
    auto p = torch::zeros({1, kNumRows, 3}, torch::kFloat64);
    p[0][0][1] = yaw;
    p[0][kTranslationRow][2] = z;
    return person_to_features(p, torch::zeros({kClipFrameDim}, torch::kFloat64)).reshape({1, 1, kFeatureDim});
  };
  auto x0 = person(0, 0), x1 = person(1, M_PI), x1_hat = person(2, M_PI - a);
  auto mask = torch::ones({1, 1}, torch::kBool);
  auto terms = interaction_loss(Skeleton::default_adult(), x0, x1, x1_hat, mask);
  // orient: angles pi (truth) and pi - a (prediction); transl: distances 1 and 2. (Tolerance 1e-7:
  // safe_norm is within eps = 1e-8 of the norm.)
  EXPECT_NEAR(terms.orient.item<double>(), a * a, 1e-7);
  EXPECT_NEAR(terms.transl.item<double>(), 1.0, 1e-7);
  // body: pelvis-relative joints r_j (rest pose) against R_y(yaw) r_j: |r - R_y(y) r| = 2 sin(y/2) rho_j
  // with rho_j the horizontal distance of joint j from the pelvis axis.
  auto rest = Skeleton::default_adult().rest_joints.to(torch::kFloat64);
  auto rel = rest - rest[0];
  auto rho = (rel.select(1, 0).pow(2) + rel.select(1, 2).pow(2)).sqrt();
  auto d_true = 2 * std::sin(M_PI / 2) * rho, d_pred = 2 * std::sin((M_PI - a) / 2) * rho;
  EXPECT_NEAR(terms.body.item<double>(), (d_true - d_pred).pow(2).mean().item<double>(), 1e-7);
  EXPECT_GT(terms.body.item<double>(), 1e-5);
}

// L_place: the mean squared distance of the FK joints, against a per-joint float64 recompute; a
// reactor in the wrong place costs its squared offset, the actor does not enter.
TEST(Losses, PlacementLossIsTheMeanSquaredJointDistance) {
  torch::manual_seed(8);
  const int64_t T = 4;
  const auto skeleton = Skeleton::default_adult();
  auto x1 = random_person(T, 0.2, 0.8), x1_hat = random_person(T, -0.1, 1.1);
  auto mask = torch::tensor({true, true, true, false}).reshape({1, T});
  auto joints = [&](const torch::Tensor& x) {
    return person_joints(
        skeleton, features_to_person(x.reshape({T, kNumRows, 6}), torch::zeros({kClipFrameDim}, torch::kFloat64)));
  };
  auto d2 = (joints(x1) - joints(x1_hat)).pow(2).sum(-1).narrow(0, 0, 3);  // [3 real frames,55]
  EXPECT_NEAR(placement_loss(skeleton, x1, x1_hat, mask).item<double>(), d2.mean().item<double>(), 1e-9);
  EXPECT_LT(placement_loss(skeleton, x1, x1, mask).item<double>(), 1e-20);
  // The same pose 0.5 m off: exactly 0.25 m^2; the padded frame does not count.
  auto off = x1.clone().reshape({1, T, kNumRows, 6});
  off.select(2, kTranslationRow).select(-1, 0).add_(0.5);
  EXPECT_NEAR(placement_loss(skeleton, x1, off.reshape({1, T, kFeatureDim}), mask).item<double>(), 0.25, 1e-9);
  auto last = x1_hat.clone().reshape({1, T, kNumRows, 6});
  last[0][3].add_(0.3);
  EXPECT_EQ(placement_loss(skeleton, x1, last.reshape({1, T, kFeatureDim}), mask).item<double>(),
            placement_loss(skeleton, x1, x1_hat, mask).item<double>());
}

// L_vel: 0 for a prediction off by a constant shift (L_place is not); for one whose root translation
// alternates by +-d from frame to frame, (2d)^2 per move, 3 moves over 4 real frames: 3 d^2; the
// moves into and out of a padded frame do not count.
TEST(Losses, VelocityLossSeesJitterAndNotAConstantOffset) {
  torch::manual_seed(9);
  const int64_t T = 5;
  const auto skeleton = Skeleton::default_adult();
  auto x1 = random_person(T, 0.2, 0.8);
  auto mask = torch::tensor({true, true, true, true, false}).reshape({1, T});
  auto with_offset = [&](const torch::Tensor& offsets) {  // [T] metres along x added to the root translation
    auto y = x1.clone().reshape({1, T, kNumRows, 6});
    y.select(2, kTranslationRow).select(-1, 0).add_(offsets.to(y.dtype()));
    return y.reshape({1, T, kFeatureDim});
  };
  auto shifted = with_offset(torch::full({T}, 0.5));
  EXPECT_LT(velocity_loss(skeleton, x1, shifted, mask).item<double>(), 1e-18);
  EXPECT_GT(placement_loss(skeleton, x1, shifted, mask).item<double>(), 0.2);
  const double d = 0.01;
  auto shaking = with_offset(torch::tensor({d, -d, d, -d, 3.0}));  // the padded last frame far off
  EXPECT_NEAR(velocity_loss(skeleton, x1, shaking, mask).item<double>(), 3 * d * d, 1e-9);
  EXPECT_LT(velocity_loss(skeleton, x1, x1, mask).item<double>(), 1e-20);
  // Moves are whatever FK gives: a float64 recompute from the joints of a random prediction.
  auto x1_hat = random_person(T, -0.1, 1.1);
  auto joints = [&](const torch::Tensor& x) {
    return person_joints(
        skeleton, features_to_person(x.reshape({T, kNumRows, 6}), torch::zeros({kClipFrameDim}, torch::kFloat64)));
  };
  auto moves = [](const torch::Tensor& j) { return j.narrow(0, 1, T - 1) - j.narrow(0, 0, T - 1); };
  auto d2 =
      (moves(joints(x1)) - moves(joints(x1_hat))).pow(2).sum(-1).narrow(0, 0, 3);  // the 3 moves between real frames
  EXPECT_NEAR(velocity_loss(skeleton, x1, x1_hat, mask).item<double>(), d2.sum().item<double>() / (4 * kNumJoints),
              1e-9);
  // Root only (vel_joints "root"): the pelvis' moves alone. A shaking root moves every joint alike,
  // so both see the same 3d^2; a shaking finger is seen by the whole-body term and not by the root's.
  EXPECT_NEAR(velocity_loss(skeleton, x1, shaking, mask, true).item<double>(), 3 * d * d, 1e-9);
  auto finger = x1.clone().reshape({1, T, kNumRows, 6});
  finger.select(2, 40).select(-1, 1).add_(torch::tensor({0.3, -0.3, 0.3, -0.3, 0.0}, finger.options()));
  finger = finger.reshape({1, T, kFeatureDim});
  EXPECT_GT(velocity_loss(skeleton, x1, finger, mask).item<double>(), 1e-8);
  EXPECT_LT(velocity_loss(skeleton, x1, finger, mask, true).item<double>(), 1e-20);
  auto pelvis = [&](const torch::Tensor& x) { return joints(x).narrow(1, 0, 1); };
  auto p2 = (moves(pelvis(x1)) - moves(pelvis(x1_hat))).pow(2).sum(-1).narrow(0, 0, 3);
  EXPECT_NEAR(velocity_loss(skeleton, x1, x1_hat, mask, true).item<double>(), p2.sum().item<double>() / 4, 1e-9);
}

// L_acc: 0 for a prediction off by a constant shift or drifting at a steady speed (L_vel sees the
// drift); for one whose root translation alternates by +-d, (4d)^2 per second difference, 3 of them
// over 5 real frames: 9.6 d^2; a padded frame takes no part. And a float64 recompute from FK.
TEST(Losses, AccelerationLossSeesShakeAndNotSteadyMotion) {
  torch::manual_seed(10);
  const int64_t T = 6;
  const auto skeleton = Skeleton::default_adult();
  auto x1 = random_person(T, 0.2, 0.8);
  auto mask = torch::tensor({true, true, true, true, true, false}).reshape({1, T});
  auto with_offset = [&](const torch::Tensor& offsets) {  // [T] metres along x added to the root translation
    auto y = x1.clone().reshape({1, T, kNumRows, 6});
    y.select(2, kTranslationRow).select(-1, 0).add_(offsets.to(y.dtype()));
    return y.reshape({1, T, kFeatureDim});
  };
  auto drifting = with_offset(torch::arange(T, torch::kFloat64) * 0.03 + 0.5);
  EXPECT_LT(acceleration_loss(skeleton, x1, drifting, mask).item<double>(), 1e-18);
  EXPECT_GT(velocity_loss(skeleton, x1, drifting, mask).item<double>(), 1e-4);
  const double d = 0.01;
  auto shaking = with_offset(torch::tensor({d, -d, d, -d, d, 3.0}));  // the padded last frame far off
  EXPECT_NEAR(acceleration_loss(skeleton, x1, shaking, mask).item<double>(), 9.6 * d * d, 1e-9);
  auto x1_hat = random_person(T, -0.1, 1.1);
  auto joints = [&](const torch::Tensor& x) {
    return person_joints(
        skeleton, features_to_person(x.reshape({T, kNumRows, 6}), torch::zeros({kClipFrameDim}, torch::kFloat64)));
  };
  auto second = [](const torch::Tensor& j) {
    return j.narrow(0, 2, T - 2) - 2 * j.narrow(0, 1, T - 2) + j.narrow(0, 0, T - 2);
  };
  auto a2 = (second(joints(x1)) - second(joints(x1_hat))).pow(2).sum(-1).narrow(0, 0, 3);  // over real frames
  EXPECT_NEAR(acceleration_loss(skeleton, x1, x1_hat, mask).item<double>(), a2.sum().item<double>() / (5 * kNumJoints),
              1e-9);
}

// L_plant: a foot the true person keeps on the ground must not slide. A person that stands still
// has every foot joint at its floor, in contact: a prediction sliding s per frame along x costs
// 4 joints x s^2 per move, 3 moves over 4 real frames: 3 s^2. Lifted out of contact (the true
// person 0.5 m up in frames 2 and 3), only the move 0 -> 1 counts; a vertical move never does.
TEST(Losses, PlantedFootLossCostsSlidingWhereTheTruthPlantsItsFeet) {
  const int64_t T = 5;
  const auto skeleton = Skeleton::default_adult();
  torch::manual_seed(11);
  auto pose = random_person(1, 0.2, 0.8);
  auto still = pose.expand({1, T, kFeatureDim}).clone();
  auto mask = torch::tensor({true, true, true, true, false}).reshape({1, T});
  auto moved = [&](const torch::Tensor& from, int axis, const torch::Tensor& offsets) {  // [T] m on the root
    auto y = from.clone().reshape({1, T, kNumRows, 6});
    y.select(2, kTranslationRow).select(-1, axis).add_(offsets.to(y.dtype()));
    return y.reshape({1, T, kFeatureDim});
  };
  const double s = 0.02;
  auto sliding =
      moved(still, 0, torch::arange(T, torch::kFloat64) * s + torch::tensor({0., 0., 0., 0., 5.}, torch::kFloat64));
  EXPECT_NEAR(planted_foot_loss(skeleton, still, sliding, mask).item<double>(), 3 * s * s, 1e-12);
  EXPECT_LT(planted_foot_loss(skeleton, still, still, mask).item<double>(), 1e-20);
  EXPECT_LT(
      planted_foot_loss(skeleton, still, moved(still, 1, torch::arange(T, torch::kFloat64) * s), mask).item<double>(),
      1e-20);
  auto jumping = moved(still, 1, torch::tensor({0.0, 0.0, 0.5, 0.5, 0.0}));
  EXPECT_NEAR(planted_foot_loss(skeleton, jumping, sliding, mask).item<double>(), 4 * s * s / 4, 1e-12);
}

TEST(Losses, InteractionLossGradientMatchesFiniteDifferencesAndIsFiniteAtZeroAndPi) {
  torch::manual_seed(5);
  const int64_t T = 3;
  auto mask = torch::ones({1, T}, torch::kBool);
  const auto skeleton = Skeleton::default_adult();
  auto x0 = random_person(T, 0, 0), x1 = random_person(T, 0.1, 0.9);
  auto check = [&](const torch::Tensor& at, const std::string& what) {
    auto y = at.clone().requires_grad_(true);
    interaction_loss(skeleton, x0, x1, y, mask).total().backward();
    auto grad = y.grad();
    EXPECT_TRUE(torch::isfinite(grad).all().item<bool>()) << what;
    // Central differences on 40 random coordinates (float64).
    auto index = torch::randint(0, at.numel(), {40}, torch::kLong);
    double worst = 0;
    for (int64_t k = 0; k < 40; ++k) {
      const int64_t i = index[k].item<int64_t>();
      const double h = 1e-6;
      auto plus = at.clone(), minus = at.clone();
      plus.view({-1})[i] += h;
      minus.view({-1})[i] -= h;
      const double fd = (interaction_loss(skeleton, x0, x1, plus, mask).total().item<double>() -
                         interaction_loss(skeleton, x0, x1, minus, mask).total().item<double>()) /
                        (2 * h);
      worst = std::max(worst, std::abs(fd - grad.view({-1})[i].item<double>()));
    }
    return worst;
  };
  EXPECT_LT(check(random_person(T, -0.2, 1.2), "generic"), 1e-6);
  // The prediction on top of the actor: every joint distance, the angle and the translation
  // distance are 0 (and the reactor turned by pi: the angle is pi). Gradients stay finite.
  check(x0, "distances and angle 0");
  check(move_rigidly(x0, M_PI, torch::zeros({3}, torch::kFloat64)), "angle pi");
}

TEST(Training, TheLogHasEveryPartOfTheLoss) {
  TempDir dir;
  SynthOptions so;
  so.frames = 20;
  write_synth_dataset(dir.path().string(), 8, 2, so);
  TrainOptions o;
  o.data = dir / "synth_train.h5";
  o.out = dir / "run";
  o.config = config_preset("tiny");
  o.config.train.steps = 5;
  o.config.train.log_every = 5;
  train(o);
  auto text = read_file_bytes(dir / "run/log.jsonl");
  auto record = nlohmann::json::parse(text.substr(0, text.find('\n')));
  for (const char* key :
       {"loss", "l_fm", "l_inter", "l_inter_body", "l_inter_orient", "l_inter_transl", "lr", "grad_norm"})
    EXPECT_TRUE(record.contains(key)) << key;
  EXPECT_NEAR(record["l_inter"].get<double>(),
              record["l_inter_body"].get<double>() + record["l_inter_orient"].get<double>() +
                  record["l_inter_transl"].get<double>(),
              1e-6);
  EXPECT_NEAR(record["loss"].get<double>(), record["l_fm"].get<double>() + record["l_inter"].get<double>(), 1e-6);
}

namespace {
TrainOptions tiny_run(const std::string& data, const std::string& out, int steps) {
  TrainOptions o;
  o.data = data;
  o.out = out;
  o.config = config_preset("tiny");
  o.config.train.steps = steps;
  o.config.train.save_every = 10;
  o.config.train.log_every = 5;
  o.seed = 7;
  return o;
}
// 20 training pairs of 30 frames in dir: its synth_train.h5.
std::string small_train_set(const TempDir& dir) {
  SynthOptions so;
  so.frames = 30;
  write_synth_dataset(dir.path().string(), 20, 4, so);
  return dir / "synth_train.h5";
}
}  // namespace

// The weights a run's checkpoint holds (its EMA) and its step.
std::pair<ARFlowNet, int64_t> run_weights(const std::string& dir) {
  const Config c = read_run_config(dir);
  ARFlowNet net(c.model);
  auto info = load_checkpoint(dir + "/model.pt", c, {{"ema", net.ptr().get()}}, nullptr, false);
  return {net, info.step};
}

// LibTorch's Module::load takes each tensor as the file has it, shape and dtype; the fused one-token
// pass sizes its buffers by the config and wrote past them for a crafted model.pt (a heap overflow).
// Now every tensor is checked against the config's model, and a mismatch changes nothing. (A float64
// tensor of the right shape is read into the float32 parameter: that one is safe.)
TEST(Checkpoint, TensorsOfAnotherShapeThanTheConfigsAreRefused) {
  TempDir dir;
  const Config c = config_preset("tiny");
  torch::manual_seed(3);
  ARFlowNet net(c.model);
  const FeatureStats stats{torch::zeros({kFeatureDim}), torch::ones({kFeatureDim})};
  save_checkpoint(dir / "good.pt", c, {{"model", net.ptr().get()}}, nullptr, stats, 1);
  auto params = net->named_parameters();
  const std::string name = params.keys()[params.size() / 2];
  const auto shape = params[name].sizes().vec();
  {
    torch::NoGradGuard no_grad;
    params[name].set_(torch::zeros({2, 3}));
    save_checkpoint(dir / "shape.pt", c, {{"model", net.ptr().get()}}, nullptr, stats, 1);
    params[name].set_(torch::zeros({shape[0] + 1}));
    save_checkpoint(dir / "length.pt", c, {{"model", net.ptr().get()}}, nullptr, stats, 1);
  }
  ARFlowNet fresh(c.model);
  load_checkpoint(dir / "good.pt", c, {{"model", fresh.ptr().get()}}, nullptr, false);
  const auto kept = fresh->named_parameters()[name].clone();
  for (const std::string file : {"shape.pt", "length.pt"}) {
    const auto what = expect_user_error([&] {
      load_checkpoint(dir / file, c, {{"model", fresh.ptr().get()}}, nullptr, false);
    });
    EXPECT_NE(what.find("tensor '" + name + "'"), std::string::npos) << file << ": " << what;
    EXPECT_NE(what.find("where the run's config.json makes it"), std::string::npos) << what;
    EXPECT_EQ(fresh->named_parameters()[name].sizes().vec(), shape) << file;
    EXPECT_TRUE(torch::equal(fresh->named_parameters()[name], kept)) << file << ": the module was changed";
  }
}

TEST(Training, ResumeContinuesExactlyAndCheckpointsAreChecked) {
  TempDir dir;
  const std::string data = small_train_set(dir);
  EXPECT_TRUE(train(tiny_run(data, dir / "straight", 20)));
  train(tiny_run(data, dir / "resumed", 10));
  auto again = tiny_run(data, dir / "resumed", 20);
  again.resume = true;
  EXPECT_TRUE(train(again));
  EXPECT_FALSE(train(again));  // already at step 20: nothing to do
  auto [na, step_a] = run_weights(dir / "straight");
  auto [nb, step_b] = run_weights(dir / "resumed");
  EXPECT_EQ(step_a, 20);
  EXPECT_EQ(step_b, 20);
  EXPECT_EQ(load_model(dir / "straight")->step(), 20);
  auto pa = na->parameters(), pb = nb->parameters();
  ASSERT_EQ(pa.size(), pb.size());
  double worst = 0;
  for (size_t i = 0; i < pa.size(); ++i) worst = std::max(worst, max_abs_diff(pa[i], pb[i]));
  EXPECT_LT(worst, 1e-6);
  // The last log records agree.
  auto last = [](const std::string& path) {
    auto text = read_file_bytes(path);
    auto end = text.rfind('\n', text.size() - 2);
    return text.substr(end + 1);
  };
  auto la = nlohmann::json::parse(last(dir / "straight/log.jsonl")),
       lb = nlohmann::json::parse(last(dir / "resumed/log.jsonl"));
  EXPECT_NEAR(la["loss"].get<double>(), lb["loss"].get<double>(), 1e-5);
  EXPECT_TRUE(std::filesystem::exists(dir / "straight/loss.html"));
  // Starting over an existing run, or resuming with another architecture, is refused.
  EXPECT_THROW(train(tiny_run(data, dir / "straight", 20)), UserError);
  auto other = tiny_run(data, dir / "straight", 30);
  other.config.model.d_model = 48;
  other.resume = true;
  EXPECT_THROW(train(other), UserError);
  // A config.json that does not match the weights is refused when loading.
  auto cfg = nlohmann::json::parse(read_file_bytes(dir / "straight/config.json"));
  cfg["model"]["layers"] = 3;
  write_file_atomic(dir / "straight/config.json", cfg.dump());
  EXPECT_THROW(load_model(dir / "straight"), UserError);
  write_file_atomic(dir / "resumed/model.pt", "garbage");
  EXPECT_THROW(load_model(dir / "resumed"), UserError);
}

// --init-from: a fresh run that starts from another run's sampling weights (its EMA) and
// statistics, counts its steps from 0 and says where it came from; not with --resume, not across
// architectures.
TEST(Training, InitFromStartsFromAnotherRunsWeights) {
  TempDir dir;
  const std::string data = small_train_set(dir);
  train(tiny_run(data, dir / "first", 10));
  auto tuned = tiny_run(data, dir / "tuned", 1);
  tuned.config.train.lr = 1e-12;  // one step that moves nothing measurable
  tuned.config.train.ema = 0;     // model.pt's weights are the trained ones
  tuned.init_from = dir / "first";
  EXPECT_TRUE(train(tuned));
  const auto source = run_weights(dir / "first").first->parameters();
  const Config c = read_run_config(dir / "tuned");
  ARFlowNet net(c.model);
  auto info = load_checkpoint(dir / "tuned/model.pt", c, {{"model", net.ptr().get()}}, nullptr, false);
  EXPECT_EQ(info.step, 1);
  auto first_info = load_checkpoint(dir / "first/model.pt", read_run_config(dir / "first"),
                                    {{"ema", ARFlowNet(c.model).ptr().get()}}, nullptr, false);
  EXPECT_TRUE(torch::equal(info.stats.mean, first_info.stats.mean));
  double worst = 0;
  const auto got = net->parameters();
  for (size_t i = 0; i < got.size(); ++i) worst = std::max(worst, max_abs_diff(got[i], source[i]));
  EXPECT_LT(worst, 1e-6);
  auto fresh = tiny_run(data, dir / "fresh", 1);  // without it the weights are a new initialisation
  fresh.seed = 8;
  train(fresh);
  ARFlowNet other(c.model);
  load_checkpoint(dir / "fresh/model.pt", c, {{"model", other.ptr().get()}}, nullptr, false);
  EXPECT_GT(max_abs_diff(other->parameters()[0], source[0]), 1e-3);
  const auto record = nlohmann::json::parse(read_file_bytes(dir / "tuned/init_from.json"));
  EXPECT_EQ(record["step"].get<int64_t>(), 10);
  EXPECT_EQ(record["weights"].get<std::string>(), "ema");
  auto both = tiny_run(data, dir / "tuned", 2);
  both.resume = true;
  both.init_from = dir / "first";
  EXPECT_NE(expect_user_error([&] { train(both); }).find("not both"), std::string::npos);
  auto wider = tiny_run(data, dir / "wider", 1);
  wider.config.model.d_model = 48;
  wider.init_from = dir / "first";
  EXPECT_NE(expect_user_error([&] { train(wider); }).find("another architecture"), std::string::npos);
}

TEST(Training, NonFiniteLossStopsNamingTheStepAndKeepsTheLastGoodCheckpoint) {
  TempDir dir;
  SynthOptions so;
  so.frames = 20;
  write_synth_dataset(dir.path().string(), 8, 2, so);
  // Two good steps leave a checkpoint; resumed with lr 1e30 the run must stop and keep it.
  auto good = tiny_run(dir / "synth_train.h5", dir / "run", 2);
  ASSERT_TRUE(train(good));
  auto o = tiny_run(dir / "synth_train.h5", dir / "run", 40);
  o.resume = true;
  o.config.train.lr = 1e30;
  o.config.train.warmup = 1;
  o.config.train.grad_clip = 1e30;
  o.config.train.save_every = 1;
  try {
    train(o);
    ADD_FAILURE() << "training with lr 1e30 did not stop";
  } catch (const UserError& e) {
    EXPECT_NE(std::string(e.what()).find("non-finite loss or gradient at step"), std::string::npos) << e.what();
  }
  ASSERT_TRUE(std::filesystem::exists(dir / "run/model.pt"));
  auto [net, step] = run_weights(dir / "run");
  EXPECT_GE(step, 2);
  for (const auto& p : net->parameters()) EXPECT_TRUE(torch::isfinite(p).all().item<bool>());
}

TEST(Training, SkipNonFiniteSkipsTheBadStepsAndFinishes) {
  TempDir dir;
  SynthOptions so;
  so.frames = 20;
  write_synth_dataset(dir.path().string(), 8, 2, so);
  ASSERT_TRUE(train(tiny_run(dir / "synth_train.h5", dir / "run", 2)));
  auto o = tiny_run(dir / "synth_train.h5", dir / "run", 12);  // as above, with --skip-nonfinite
  o.resume = true;
  o.config.train.lr = 1e30;
  o.config.train.warmup = 1;
  o.config.train.grad_clip = 1e30;
  o.skip_nonfinite = true;
  EXPECT_TRUE(train(o));
  auto [net, step] = run_weights(dir / "run");
  EXPECT_EQ(step, 12);
  for (const auto& p : net->parameters()) EXPECT_TRUE(torch::isfinite(p).all().item<bool>());
}

// ---------------------------------------------------------------- one test per feature of the loop

namespace {
// The 8-sequence dataset of the feature tests, written once per folder.
std::string feature_data(const TempDir& dir) {
  const auto path = dir / "synth_train.h5";
  if (!std::filesystem::exists(path)) {
    SynthOptions so;
    so.frames = 20;
    write_synth_dataset(dir.path().string(), 8, 2, so);
  }
  return path;
}
// One run of the tiny config from seed 7, 1e-3 peak lr, on `data` (default: feature_data);
// `edit` changes its config.
std::string feature_run(const TempDir& dir, const std::string& name, int steps,
                        const std::function<void(Config&)>& edit, const std::string& data = "") {
  auto o = tiny_run(data.empty() ? feature_data(dir) : data, dir / name, steps);
  o.config.model.dropout = 0;
  o.config.train.lr = 1e-3;
  o.config.train.log_every = 1;
  edit(o.config);
  EXPECT_TRUE(train(o));
  return dir / name;
}
std::vector<torch::Tensor> module_of(const std::string& run, const std::string& name) {
  const Config c = read_run_config(run);
  ARFlowNet net(c.model);
  load_checkpoint(run + "/model.pt", c, {{name, net.ptr().get()}}, nullptr, false);
  return net->parameters();
}
// The weights the loop starts from: the first network made after the seed (train_with's order).
std::vector<torch::Tensor> initial_weights(const std::string& run) {
  torch::manual_seed(7);
  return ARFlowNet(read_run_config(run).model)->parameters();
}
std::vector<double> logged(const std::string& run, const std::string& key) {
  std::vector<double> out;
  std::ifstream log(run + "/log.jsonl");
  for (std::string line; std::getline(log, line);) out.push_back(nlohmann::json::parse(line)[key].get<double>());
  return out;
}
double largest_move(const std::vector<torch::Tensor>& a, const std::vector<torch::Tensor>& b) {
  double d = 0;
  for (size_t i = 0; i < a.size(); ++i) d = std::max(d, max_abs_diff(a[i], b[i]));
  return d;
}
}  // namespace

TEST(TrainingFeatures, WarmUpRaisesTheLearningRateLinearly) {
  TempDir dir;
  const auto run = feature_run(dir, "warm", 6, [](Config& c) { c.train.warmup = 4; });
  const auto lr = logged(run, "lr");
  const std::vector<double> expected = {0.25e-3, 0.5e-3, 0.75e-3, 1e-3, 1e-3, 1e-3};
  ASSERT_EQ(lr.size(), expected.size());
  for (size_t k = 0; k < lr.size(); ++k) EXPECT_NEAR(lr[k], expected[k], 1e-15) << "step " << k + 1;
}

TEST(TrainingFeatures, TheCosineDecayFallsFromItsStepToTheFinalShare) {
  // lr 1e-3, decay from step 2 (0-based) of 6 to 0.1 of the peak: 1e-3 (0.1 + 0.9 (1 + cos(pi p)) / 2)
  // at p = 0, 1/4, 1/2, 3/4, written out from a separate (Python) computation.
  TempDir dir;
  const auto run = feature_run(dir, "decay", 6, [](Config& c) {
    c.train.warmup = 1;
    c.train.lr_decay_from = 2;
    c.train.lr_final = 0.1;
  });
  const auto lr = logged(run, "lr");
  const std::vector<double> expected = {1e-3, 1e-3, 1e-3, 8.681980515339464e-4, 5.5e-4, 2.3180194846605365e-4};
  ASSERT_EQ(lr.size(), expected.size());
  for (size_t k = 0; k < lr.size(); ++k) EXPECT_NEAR(lr[k], expected[k], 1e-15) << "step " << k + 1;
  EXPECT_EQ(read_run_config(run).train.lr_decay_from, 2);  // kept in config.json
  // A run resumed at step 20 with a decay from there to 30 starts at the peak and ends near 0.
  TrainConfig resumed;
  resumed.lr = 4e-4;
  resumed.warmup = 100;
  resumed.steps = 30;
  resumed.lr_decay_from = 20;
  EXPECT_NEAR(learning_rate(resumed, 19), 4e-4 * 20 / 100, 1e-18);  // still warming up: 20 of 100 steps
  resumed.warmup = 1;
  EXPECT_DOUBLE_EQ(learning_rate(resumed, 20), 4e-4);
  EXPECT_NEAR(learning_rate(resumed, 29), 4e-4 * 0.5 * (1 + std::cos(M_PI * 0.9)), 1e-18);
  resumed.lr_decay_from = -1;
  EXPECT_DOUBLE_EQ(learning_rate(resumed, 29), 4e-4);  // off: constant
}

TEST(TrainingFeatures, PackingSeveralCheckpointsWritesTheMeanOfTheirWeights) {
  TempDir dir;
  const auto a = feature_run(dir, "a", 3, [](Config&) {});
  const auto b = feature_run(dir, "b", 6, [](Config&) {});  // the same data and architecture, other weights
  pack_run({a, b}, dir / "mean");
  const auto ema_a = module_of(a, "ema"), ema_b = module_of(b, "ema"), mean = module_of(dir / "mean", "model");
  ASSERT_EQ(mean.size(), ema_a.size());
  double moved = 0;
  for (size_t k = 0; k < mean.size(); ++k) {
    moved = std::max(moved, max_abs_diff(ema_a[k], ema_b[k]));
    EXPECT_LT(max_abs_diff(mean[k], (ema_a[k].to(torch::kFloat64) + ema_b[k].to(torch::kFloat64)) / 2), 1e-7) << k;
  }
  EXPECT_GT(moved, 1e-4);               // the two differ, so the mean is not either of them
  EXPECT_EQ(run_weights(b).second, 6);  // b's step, the later one, is the mean's
  EXPECT_EQ(load_arflow_run(dir / "mean").step, 6);
  // Another training set (other normalisation statistics), or another architecture: refused.
  SynthOptions so;
  so.frames = 20;
  so.seed = 3;
  write_synth_dataset(dir / "other", 8, 2, so);
  const auto c = feature_run(
      dir, "c", 3, [](Config&) {}, dir / "other/synth_train.h5");
  auto refused = [&](const std::string& other, const std::string& why) {
    try {
      pack_run({a, other}, dir / "bad");
      ADD_FAILURE() << "packed " << other << " with " << a;
    } catch (const UserError& e) {
      EXPECT_NE(std::string(e.what()).find(why), std::string::npos) << e.what();
    }
  };
  refused(c, "normalisation");
  refused(feature_run(dir, "d", 3, [](Config& config) { config.model.ff = 48; }), "architecture");
}

TEST(TrainingFeatures, WeightDecayAndEmaAfterOneStepAreTheirClosedForms) {
  // AdamW (decoupled): w1 = w0 (1 - lr wd) - lr u, with u the same Adam step in both runs (same
  // gradient at w0), so w1(wd) - w1(0) = -lr wd w0 exactly. EMA: decay (1 + 1) / (10 + 1) after
  // step 1, ema = d w0 + (1 - d) w1.
  TempDir dir;
  const double lr = 1e-3 / 5;  // step 1 of a 5-step warm-up
  const auto plain = feature_run(dir, "wd0", 1, [](Config& c) {
    c.train.weight_decay = 0;
    c.train.warmup = 5;
  });
  const auto decayed = feature_run(dir, "wd", 1, [](Config& c) {
    c.train.weight_decay = 0.5;
    c.train.warmup = 5;
  });
  const auto w0 = initial_weights(plain), a = module_of(plain, "model"), b = module_of(decayed, "model");
  const auto ema = module_of(plain, "ema");
  const double d = 2.0 / 11.0;
  double decay_error = 0, ema_error = 0, moved = 0;
  for (size_t i = 0; i < w0.size(); ++i) {
    decay_error = std::max(decay_error, max_abs_diff(b[i] - a[i], -lr * 0.5 * w0[i]));
    ema_error = std::max(ema_error, max_abs_diff(ema[i], d * w0[i] + (1 - d) * a[i]));
    moved = std::max(moved, max_abs_diff(a[i], w0[i]));
  }
  EXPECT_LT(decay_error, 1e-6);  // float32 rounding; the decay term itself is lr wd |w0| ~ 3e-5
  EXPECT_LT(ema_error, 1e-6);
  EXPECT_GT(moved, 1e-4);  // the step did move the weights: the two checks are not about nothing
}

TEST(TrainingFeatures, ClippingBoundsTheGradientAdamSees) {
  // Adam divides by the gradient's scale, except below its eps (1e-8): clipped to a norm of 1e-12,
  // the first steps move the weights ~1e4 times less. The logged grad_norm is the one before clipping.
  TempDir dir;
  const auto free = feature_run(dir, "free", 2, [](Config& c) { c.train.grad_clip = 1e9; });
  const auto clipped = feature_run(dir, "clipped", 2, [](Config& c) { c.train.grad_clip = 1e-12; });
  const auto w0 = initial_weights(free);
  const double free_move = largest_move(module_of(free, "model"), w0),
               clipped_move = largest_move(module_of(clipped, "model"), w0);
  EXPECT_GT(free_move, 1e-4);
  EXPECT_LT(clipped_move, 1e-2 * free_move);
  EXPECT_EQ(logged(free, "grad_norm")[0], logged(clipped, "grad_norm")[0]);
}

namespace {
// The label embedding [num_classes + 1, d] of a run's trained network, and of the network it
// started from (row num_classes = "no label").
torch::Tensor trained_label_embedding(const std::string& run) {
  const Config c = read_run_config(run);
  ARFlowNet net(c.model);
  load_checkpoint(run + "/model.pt", c, {{"model", net.ptr().get()}}, nullptr, false);
  return net->label_embedding->weight.detach().clone();
}
torch::Tensor initial_label_embedding(const std::string& run) {
  torch::manual_seed(7);
  return ARFlowNet(read_run_config(run).model)->label_embedding->weight.detach().clone();
}
// Per row of the label embedding: did training move it?
std::vector<bool> moved_rows(const std::string& run) {
  const auto change = (trained_label_embedding(run) - initial_label_embedding(run)).abs().amax(1);
  std::vector<bool> out;
  for (int64_t r = 0; r < change.size(0); ++r) out.push_back(change[r].item<double>() > 1e-6);
  return out;
}
}  // namespace

TEST(TrainingFeatures, LabelConditioningTrainsTheSeenLabelsAndDropoutTheNullLabel) {
  // --condition label: the batch's labels reach the token z, so their embedding rows get a
  // gradient; the "no label" row only from label dropout. Without weight decay, a row without a
  // gradient stays where it started.
  TempDir dir;
  const int classes = static_cast<int>(read_dataset(feature_data(dir)).classes.size());
  auto labelled = [&](double dropout) {
    return [=](Config& c) {
      c.model.num_classes = classes;
      c.train.label_dropout = dropout;
      c.train.weight_decay = 0;
    };
  };
  const auto kept = moved_rows(feature_run(dir, "labels", 2, labelled(0)));
  const auto dropped = moved_rows(feature_run(dir, "dropped", 2, labelled(1)));
  ASSERT_EQ(kept.size(), static_cast<size_t>(classes + 1));
  const auto seen = std::count(kept.begin(), kept.end() - 1, true);
  EXPECT_GE(seen, 1) << "no class row moved: the labels did not reach the network";
  EXPECT_FALSE(kept.back()) << "the no-label row moved without label dropout";
  EXPECT_EQ(std::count(dropped.begin(), dropped.end() - 1, true), 0) << "a class row moved with every label dropped";
  EXPECT_TRUE(dropped.back()) << "the no-label row did not move with every label dropped";
}

TEST(TrainingFeatures, NormalisationMakesTheLossIndependentOfTheFeatureScale) {
  // The same data with every root translation (node 55, both persons) in decimetres instead of
  // metres: normalised, the flow-matching loss sees the same numbers (the translation features are
  // linear in the translation, and mean and std scale with it); unnormalised it does not.
  TempDir dir;
  auto data = read_dataset(feature_data(dir));
  for (auto& s : data.sequences) s.motion.select(1, 55).mul_(10);
  const std::string scaled = dir / "scaled.h5";
  write_dataset(scaled, data.classes, data.sequences);
  auto first_loss = [&](const std::string& name, bool normalise, const std::string& on) {
    const auto run = feature_run(
        dir, name, 1,
        [=](Config& c) {
          c.normalise = normalise;
          c.train.lambda_inter = 0;
        },
        on);
    return logged(run, "l_fm").at(0);
  };
  const double metres = first_loss("m", true, ""), decimetres = first_loss("dm", true, scaled);
  EXPECT_NEAR(decimetres, metres, 1e-4 * metres);
  const double raw_metres = first_loss("raw_m", false, ""), raw_decimetres = first_loss("raw_dm", false, scaled);
  EXPECT_GT(std::abs(raw_decimetres - raw_metres), 0.1 * raw_metres) << "the scale should matter without normalisation";
}

// ---------------------------------------------------------------- data parallel: shards and shares

namespace {
// Sequences of 30..65 frames (clips of 48 are padded differently), 2 classes.
MotionDataset uneven_dataset() {
  torch::manual_seed(3);
  RawDataset raw{"mem", Flavour::Synth, {"a", "b"}, {}};
  for (int i = 0; i < 12; ++i)
    raw.sequences.push_back({"s" + std::to_string(i), torch::randn({30 + 3 * i, kNumRows, 6}) * 0.3, i % 2, {}});
  return MotionDataset(raw);
}
Batch shard_of(const MotionDataset& data, int shard, int shards, int64_t b) {
  LoaderOptions lo;
  lo.batch_size = 8;
  lo.clip_frames = 48;
  lo.seed = 5;
  lo.prefetch = 0;
  lo.shard = shard;
  lo.shards = shards;
  return BatchLoader(data, lo, b).next();
}
}  // namespace

TEST(DataParallelLoader, ShardsAreSlicesOfTheGlobalBatchWithTheirShares) {
  const auto data = uneven_dataset();
  for (int64_t b : {0, 1, 4}) {  // 4: across an epoch boundary (12 items per epoch)
    const Batch whole = shard_of(data, 0, 1, b), first = shard_of(data, 0, 2, b), second = shard_of(data, 1, 2, b);
    EXPECT_EQ(whole.frame_share, 1.0);
    for (auto* part : {&first, &second}) EXPECT_EQ(part->sample_share, 0.5);
    EXPECT_TRUE(torch::equal(torch::cat({first.x_1, second.x_1}), whole.x_1));
    EXPECT_TRUE(torch::equal(torch::cat({first.sample_seeds, second.sample_seeds}), whole.sample_seeds));
    EXPECT_TRUE(torch::equal(torch::cat({first.mask, second.mask}), whole.mask));
    const double frames = whole.mask.sum().item<double>();
    EXPECT_DOUBLE_EQ(first.frame_share, first.mask.sum().item<double>() / frames);
    EXPECT_DOUBLE_EQ(first.frame_share + second.frame_share, 1.0);
  }
  EXPECT_NE(shard_of(data, 0, 2, 0).frame_share, 0.5);  // the lengths differ: the shares do too
  LoaderOptions odd;
  odd.batch_size = 7;
  odd.shards = 2;
  EXPECT_THROW(BatchLoader(data, odd), UserError);
}

TEST(DataParallelLoader, PerSampleDrawsDoNotDependOnTheBatch) {
  auto seeds = torch::tensor({11, 22, 33}, torch::kLong);
  auto all = per_sample_random(seeds, 1, {4}, Draw::Normal, torch::kCPU);
  auto last = per_sample_random(seeds.narrow(0, 2, 1), 1, {4}, Draw::Normal, torch::kCPU);
  EXPECT_TRUE(torch::equal(all[2], last[0]));
  EXPECT_FALSE(torch::equal(all[0], all[1]));                                                    // seeds differ
  EXPECT_FALSE(torch::equal(all, per_sample_random(seeds, 2, {4}, Draw::Normal, torch::kCPU)));  // streams differ
  auto u = per_sample_random(torch::arange(2000, torch::kLong), 1, {}, Draw::Uniform, torch::kCPU);
  EXPECT_GE(u.min().item<double>(), 0.0);
  EXPECT_LT(u.max().item<double>(), 1.0);
  EXPECT_NEAR(u.mean().item<double>(), 0.5, 0.03);  // 4.8 standard errors of a uniform mean
}

TEST(DataParallelLoader, ShareWeightedShardLossesSumToTheGlobalLoss) {
  // Eq. 5 + 6 for ARFlow and the baseline's loss, and ARFlow's joint terms (placement and velocity
  // of both heads): the masked means of two shards weighted by their frame shares are the mean
  // over the whole batch, with the same per-sample t and noise (the bridge's too).
  const auto data = uneven_dataset();
  struct Case {
    std::string method;
    bool joint_terms, bridge = false;
  };
  for (const Case& c :
       {Case{"arflow", false}, Case{"regennet", false}, Case{"arflow", true}, Case{"arflow", false, true}}) {
    SCOPED_TRACE(c.method + (c.joint_terms ? " with the joint terms" : "") + (c.bridge ? " on the bridge" : ""));
    Config config = config_preset("tiny");
    config.model.dropout = 0;
    config.method = c.method;
    config.train.lambda_inter = c.joint_terms ? 0 : 1;
    config.train.lambda_place = c.joint_terms ? 1 : 0;
    config.train.lambda_vel = c.joint_terms ? 100 : 0;
    config.train.lambda_acc = c.joint_terms ? 100 : 0;
    config.train.lambda_plant = c.joint_terms ? 10 : 0;
    config.train.x0_joint_terms = c.joint_terms;
    config.bridge_noise = c.bridge ? 1 : 0;
    config.bridge_correlation = c.bridge ? 0.9 : 0;
    const FeatureStats stats{torch::zeros({kFeatureDim}), torch::ones({kFeatureDim})};
    auto m = c.method == "arflow" ? make_arflow_method(config, Skeleton::default_adult())
                                  : make_regennet_method(config, Skeleton::default_adult());
    torch::manual_seed(0);
    auto net = m->make_network();
    const Batch whole = shard_of(data, 0, 1, 2), first = shard_of(data, 0, 2, 2), second = shard_of(data, 1, 2, 2);
    const auto terms = m->loss(*net, whole, stats);
    const double global = terms.total.item<double>();
    const double summed = m->loss(*net, first, stats).total.item<double>() * first.frame_share +
                          m->loss(*net, second, stats).total.item<double>() * second.frame_share;
    EXPECT_NEAR(summed, global, 1e-5 * global);
    if (c.bridge) {  // the bridge's noise reaches the network's input: the same batch scores otherwise
      Config straight = config;
      straight.bridge_noise = 0;
      const double plain =
          make_arflow_method(straight, Skeleton::default_adult())->loss(*net, whole, stats).total.item<double>();
      EXPECT_GT(std::abs(plain - global), 1e-3 * plain);
      EXPECT_EQ(m->loss(*net, whole, stats).total.item<double>(), global);  // drawn per sample: the same again
      continue;
    }
    if (c.joint_terms) {  // all four are there: the x0 head's are what reverse generation reads
      std::set<std::string> names;
      for (const auto& part : terms.parts) names.insert(part.first);
      for (const char* name :
           {"l_place", "l_vel", "l_acc", "l_plant", "l_place_x0", "l_vel_x0", "l_acc_x0", "l_plant_x0"})
        EXPECT_EQ(names.count(name), 1u) << name;
      continue;
    }
    const double unweighted =
        0.5 * (m->loss(*net, first, stats).total.item<double>() + m->loss(*net, second, stats).total.item<double>());
    EXPECT_GT(std::abs(unweighted - global), 1e-4 * global);  // the plain mean of the shards is not it
  }
}

// ---------------------------------------------------------------- quality

#include "arflow/evaluate.h"

// A short run must put its reactors where reactors stand. Before the clip frame turned with the
// actor, a model had to learn to turn the reactor's offset by the actor's heading; under uniform
// headings the average offset is zero, so a short run put the reactor on the actor (docs/model.md).
// Measured on the test actors: the mean horizontal pelvis distance within 25 % of the real pairs'
// and the intersection frequency under twice theirs.
TEST(Quality, AShortRunKeepsTheReactorWhereReactorsStand) {
  TempDir dir;
  write_synth_dataset(dir.path().string(), 320, 48, SynthOptions{});
  TrainOptions o;
  o.data = dir / "synth_train.h5";
  o.out = dir / "run";
  o.config = config_preset("small");
  o.config.model.layers = 2;
  o.config.model.d_model = 64;
  o.config.model.ff = 128;
  o.config.train.steps = 300;
  o.config.train.batch = 16;
  o.config.train.lr = 1e-3;
  o.config.train.warmup = 20;
  o.config.train.save_every = 300;
  o.config.train.log_every = 100;
  o.seed = 3;
  ASSERT_TRUE(train(o));
  auto model = load_model(o.out);
  const auto test = read_dataset(dir / "synth_test.h5");
  auto pairs = first_pairs(test, 48, 60);
  torch::manual_seed(0);
  const auto actors = pairs.narrow(-1, 0, 3).contiguous();
  auto generated = torch::cat({actors, generate_partners(*model, actors, GenerateOptions{})}, -1);
  const auto skeleton = Skeleton::default_adult();
  auto distance = [&](const torch::Tensor& p) {  // mean horizontal pelvis distance, m
    auto j = canonical_joints(skeleton, p);      // [N,2,T,55,3]
    auto d = j.select(1, 0).select(2, 0) - j.select(1, 1).select(2, 0);
    return d.select(-1, 0).hypot(d.select(-1, 2)).mean().item<double>();
  };
  const double real = distance(pairs), made = distance(generated);
  const double real_if = physical_metrics(canonical_joints(skeleton, pairs)).if_percent;
  const double made_if = physical_metrics(canonical_joints(skeleton, generated)).if_percent;
  std::cout << "pelvis distance real " << real << " m, generated " << made << " m; IF real " << real_if
            << " %, generated " << made_if << " %\n";
  EXPECT_LT(std::abs(made - real), 0.25 * real);
  EXPECT_LT(made_if, 2 * real_if);
}
