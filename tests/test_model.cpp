// src/model and src/train: the network G, the losses (Eq. 5, 6), training, checkpoints and resume.
#include <filesystem>

#include "arflow/errors.h"
#include "arflow/files.h"
#include "arflow/model.h"
#include "arflow/pair_layout.h"
#include "arflow/rotation.h"
#include "arflow/synth.h"
#include "arflow/train.h"
#include "test_helpers.h"

using namespace arflow;
using arflow::testing::max_abs_diff;
using arflow::testing::TempDir;

namespace {
// Parameters of the paper config counted by hand from its shapes.
int64_t paper_parameter_count() {
  const int64_t d = 512, ff = 1024, D = 336, L = 8;
  const int64_t input = D * d + d, time = 2 * (d * d + d);
  const int64_t layer = (d * 3 * d + 3 * d) + (d * d + d) + (d * ff + ff) + (ff * d + d) + 2 * 2 * d;
  const int64_t heads = 2 * (d * D + D);  // x1_hat and x0_hat
  return input + time + L * layer + heads;
}
}  // namespace

TEST(Model, PaperConfigHasTheCountedParametersCloseToThePapers) {
  ARFlowNet net(config_preset("paper").model);
  EXPECT_EQ(net->parameter_count(), paper_parameter_count());
  EXPECT_EQ(net->parameter_count(), 17864864);  // the paper reports 17.87M
}

TEST(Model, OnlineOutputAtAFrameIgnoresLaterFramesOfflineDoesNot) {
  auto c = config_preset("tiny").model;
  c.dropout = 0;
  ARFlowNet online(c);
  c.causal = false;
  ARFlowNet offline(c);
  auto x = torch::randn({2, 12, kFeatureDim}), t = torch::rand({2});
  auto later = x.clone();
  later.narrow(1, 7, 5).add_(torch::randn({2, 5, kFeatureDim}));
  auto a = online->forward(x, t), b = online->forward(later, t);
  EXPECT_LT(max_abs_diff(a.x1_hat.narrow(1, 0, 7), b.x1_hat.narrow(1, 0, 7)), 1e-6);
  EXPECT_LT(max_abs_diff(a.x0_hat.narrow(1, 0, 7), b.x0_hat.narrow(1, 0, 7)), 1e-6);
  EXPECT_GT(max_abs_diff(a.x1_hat.narrow(1, 7, 5), b.x1_hat.narrow(1, 7, 5)), 1e-4);
  EXPECT_GT(max_abs_diff(offline->forward(x, t).x1_hat.narrow(1, 0, 7), offline->forward(later, t).x1_hat.narrow(1, 0, 7)), 1e-4);
  EXPECT_EQ(a.x1_hat.sizes(), (std::vector<int64_t>{2, 12, kFeatureDim}));
}

TEST(Model, VPredictionHasOneHeadAndTimestepMatters) {
  auto c = config_preset("tiny").model;
  c.predict_v = true;
  c.dropout = 0;
  ARFlowNet net(c);
  auto x = torch::randn({1, 5, kFeatureDim});
  auto p = net->forward(x, torch::tensor({0.1f}));
  EXPECT_TRUE(p.v.defined());
  EXPECT_FALSE(p.x1_hat.defined());
  EXPECT_GT(max_abs_diff(p.v, net->forward(x, torch::tensor({0.9f})).v), 1e-4);
  EXPECT_THROW(net->forward(torch::randn({1, 400, kFeatureDim}), torch::tensor({0.1f})), UserError);  // > max_frames
}

TEST(Losses, FlowMatchingLossIsTheMaskedMeanSquare) {
  auto pred = torch::zeros({1, 3, 2}), target = torch::tensor({1.f, 1.f, 2.f, 2.f, 9.f, 9.f}).reshape({1, 3, 2});
  auto mask = torch::tensor({true, true, false}).reshape({1, 3});
  EXPECT_NEAR(flow_matching_loss(pred, target, mask).item<float>(), (1 + 1 + 4 + 4) / 4.0, 1e-6);
}

TEST(Losses, InteractionLossByHand) {
  const int64_t T = 4;
  auto person = [&](double z) {
    auto p = torch::randn({T, kNumRows, 3}, torch::kFloat64) * 0.3;
    p.select(1, kTranslationRow).zero_();
    p.select(1, kTranslationRow).select(1, 2).fill_(z);
    return person_to_features(p, torch::zeros({3}, torch::kFloat64)).reshape({1, T, kFeatureDim});
  };
  auto x0 = person(0), x1 = person(1.0);
  auto mask = torch::ones({1, T}, torch::kBool);
  auto skeleton = Skeleton::default_adult();
  EXPECT_LT(interaction_loss(skeleton, x0, x1, x1, mask).item<double>(), 1e-20);
  // Shifting the reactor by delta moves every joint and the translation by delta; q is unchanged:
  // loss = mean_c(delta_c^2) [theta] + 0 [q] + mean_c(delta_c^2) [gamma] = 2 |delta|^2 / 3.
  auto shifted = x1.clone().reshape({1, T, kNumRows, 6});
  shifted.select(2, kTranslationRow).narrow(2, 0, 3).add_(torch::tensor({0.1, -0.2, 0.3}, torch::kFloat64));
  const double expected = 2 * (0.01 + 0.04 + 0.09) / 3;
  EXPECT_NEAR(interaction_loss(skeleton, x0, x1, shifted.reshape({1, T, kFeatureDim}), mask).item<double>(), expected, 1e-10);
  // A rotated root: only theta and q change; q term = mean of |R0^T (R - R')|^2 entries.
  auto turned = x1.clone().reshape({1, T, kNumRows, 6});
  auto R = rotation_6d_to_matrix(turned.select(2, 0));
  auto Rz = axis_angle_to_matrix(torch::tensor({0.0, 0.0, 0.5}, torch::kFloat64));
  turned.select(2, 0).copy_(matrix_to_rotation_6d(torch::matmul(R, Rz)));
  EXPECT_GT(interaction_loss(skeleton, x0, x1, turned.reshape({1, T, kFeatureDim}), mask).item<double>(), 1e-4);
  // Gradient flows to x1_hat.
  auto y = shifted.reshape({1, T, kFeatureDim}).clone().requires_grad_(true);
  interaction_loss(skeleton, x0, x1, y, mask).backward();
  EXPECT_GT(y.grad().abs().sum().item<double>(), 0);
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
}  // namespace

TEST(Training, ResumeContinuesExactlyAndCheckpointsAreChecked) {
  TempDir dir;
  SynthOptions so;
  so.frames = 30;
  write_synth_dataset(dir.path().string(), 20, 4, so);
  const std::string data = dir / "synth_train.h5";
  train(tiny_run(data, dir / "straight", 20));
  train(tiny_run(data, dir / "resumed", 10));
  auto again = tiny_run(data, dir / "resumed", 20);
  again.resume = true;
  train(again);
  auto a = load_run(dir / "straight"), b = load_run(dir / "resumed");
  EXPECT_EQ(a.step, 20);
  EXPECT_EQ(b.step, 20);
  auto pa = a.net->parameters(), pb = b.net->parameters();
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
  auto la = nlohmann::json::parse(last(dir / "straight/log.jsonl")), lb = nlohmann::json::parse(last(dir / "resumed/log.jsonl"));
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
  EXPECT_THROW(load_run(dir / "straight"), UserError);
  write_file_atomic(dir / "resumed/model.pt", "garbage");
  EXPECT_THROW(load_run(dir / "resumed"), UserError);
}

TEST(Training, NonFiniteLossStopsNamingTheStepAndKeepsTheLastGoodCheckpoint) {
  TempDir dir;
  SynthOptions so;
  so.frames = 20;
  write_synth_dataset(dir.path().string(), 8, 2, so);
  auto o = tiny_run(dir / "synth_train.h5", dir / "run", 40);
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
  if (std::filesystem::exists(dir / "run/model.pt")) {
    auto run = load_run(dir / "run");
    for (const auto& p : run.net->parameters()) EXPECT_TRUE(torch::isfinite(p).all().item<bool>());
  }
}
