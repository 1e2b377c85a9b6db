// Benchmarks of the ARFlow network: offline sampling, naive streaming (recompute the prefix each
// frame) and a training step, for the configs `small` and `paper`; the peer to compare with is
// ../shared/peers/arflow_ref.py (DESIGN.md §7). Second argument = LibTorch intra-op threads.
#include <benchmark/benchmark.h>
#include <torch/torch.h>

#include "arflow/flow.h"
#include "arflow/model.h"
#include "arflow/pair_layout.h"
#include "arflow/train.h"

using namespace arflow;

namespace {
ARFlowNet make_net(const std::string& preset) {
  torch::manual_seed(0);
  ARFlowNet net(config_preset(preset).model);
  net->eval();
  return net;
}
Predictor predictor(ARFlowNet net) {
  return [net](const torch::Tensor& x, const torch::Tensor& t) mutable { return net->forward(x, t); };
}
}  // namespace

// Offline: a batch of 64 actors x 60 frames, 5 Euler steps (peer: 6.37 s, 1 thread).
static void BM_SampleOfflinePaper(benchmark::State& state) {
  torch::set_num_threads(static_cast<int>(state.range(0)));
  auto net = make_net("paper");
  auto x0 = torch::randn({64, 60, kFeatureDim});
  for (auto _ : state) benchmark::DoNotOptimize(sample_forward(predictor(net), x0, 5, PredictionType::X1, 1e-4));
}
BENCHMARK(BM_SampleOfflinePaper)->Arg(1)->Arg(2)->Unit(benchmark::kSecond)->UseRealTime()->Iterations(2);

// Naive streaming: when frame h arrives, rerun the 5 steps on frames 1..h (peer: 67 / 121 / 219 ms
// at h = 10 / 60 / 150). The KV-cache engine of the streaming issue is the real answer.
static void BM_StreamNaivePaper(benchmark::State& state) {
  torch::set_num_threads(1);
  auto net = make_net("paper");
  auto x0 = torch::randn({1, state.range(0), kFeatureDim});
  for (auto _ : state) benchmark::DoNotOptimize(sample_forward(predictor(net), x0, 5, PredictionType::X1, 1e-4));
}
BENCHMARK(BM_StreamNaivePaper)->Arg(10)->Arg(60)->Arg(150)->Unit(benchmark::kMillisecond)->UseRealTime();

// One training step (forward, L_fm + L_inter, backward, AdamW) at batch 32 x 60 (peer, paper
// config, L_fm only: 1.81 s).
static void BM_TrainStep(benchmark::State& state, const std::string& preset) {
  torch::set_num_threads(static_cast<int>(state.range(0)));
  torch::manual_seed(0);
  auto config = config_preset(preset);
  ARFlowNet net(config.model);
  net->train();
  torch::optim::AdamW opt(net->parameters(), torch::optim::AdamWOptions(1e-4));
  auto skeleton = Skeleton::default_adult();
  auto x0 = torch::randn({32, 60, kFeatureDim}) * 0.3, x1 = torch::randn({32, 60, kFeatureDim}) * 0.3;
  auto mask = torch::ones({32, 60}, torch::kBool);
  for (auto _ : state) {
    auto t = torch::rand({32});
    auto p = net->forward(interpolate(x0, x1, t, 1e-4), t);
    auto loss = flow_matching_loss(p.x1_hat, x1, mask) + flow_matching_loss(p.x0_hat, x0, mask) +
                interaction_loss(skeleton, x0, x1, p.x1_hat, mask);
    opt.zero_grad();
    loss.backward();
    opt.step();
  }
}
BENCHMARK_CAPTURE(BM_TrainStep, small, std::string("small"))->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(5);
BENCHMARK_CAPTURE(BM_TrainStep, paper, std::string("paper"))->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);

BENCHMARK_MAIN();
