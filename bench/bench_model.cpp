// Benchmarks of the ARFlow network: offline sampling, naive streaming (recompute the prefix each
// frame) and the training loop, for the configs `small` and `paper`; the peer to compare with is
// ../shared/peers/arflow_ref.py. Measured as the peer measures itself: one untimed
// warm-up pass, then the median of several single passes (3 offline, 7 streaming), so the cold
// first pass is in neither side's figure. Argument = LibTorch intra-op threads.
#include <benchmark/benchmark.h>
#include <torch/torch.h>

#include <filesystem>

#include "arflow/flow.h"
#include "arflow/guidance.h"
#include "arflow/model.h"
#include "arflow/pair_layout.h"
#include "arflow/sampler.h"
#include "arflow/train.h"
#include "synth.h"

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
torch::Tensor sample_forward(ARFlowNet net, const torch::Tensor& x0) {
  SamplerOptions o;  // 5 steps, x1-prediction, forward
  return sample(predictor(net), x0, o);
}
}  // namespace

// Offline: a batch of 64 actors x 60 frames, 5 Euler steps. Peer, 1 thread: 5.92 s in the same
// session as ours (docs/benchmarks.md, 2026-12-13); an earlier measurement 6.37 s.
static void BM_SampleOfflinePaper(benchmark::State& state) {
  torch::set_num_threads(static_cast<int>(state.range(0)));
  auto net = make_net("paper");
  auto x0 = torch::randn({64, 60, kFeatureDim});
  benchmark::DoNotOptimize(sample_forward(net, x0));  // warm-up, untimed (the peer's bench() does it too)
  for (auto _ : state) benchmark::DoNotOptimize(sample_forward(net, x0));
}
BENCHMARK(BM_SampleOfflinePaper)
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kSecond)
    ->UseRealTime()
    ->Iterations(1)
    ->Repetitions(3)
    ->ReportAggregatesOnly(true);

// Naive streaming: when frame h arrives, rerun the 5 steps on frames 1..h. Peer, 1 thread: 66.2 /
// 123 / 222 ms at h = 10 / 60 / 150 (docs/benchmarks.md, 2026-12-13; earlier: 67 / 121 / 219).
// The KV-cached engine (src/stream/) is timed by `arflow bench`.
static void BM_StreamNaivePaper(benchmark::State& state) {
  torch::set_num_threads(1);
  auto net = make_net("paper");
  auto x0 = torch::randn({1, state.range(0), kFeatureDim});
  benchmark::DoNotOptimize(sample_forward(net, x0));  // warm-up, untimed
  for (auto _ : state) benchmark::DoNotOptimize(sample_forward(net, x0));
}
BENCHMARK(BM_StreamNaivePaper)
    ->Arg(10)
    ->Arg(60)
    ->Arg(150)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(1)
    ->Repetitions(7)
    ->ReportAggregatesOnly(true);

// One training step (forward, losses, backward, AdamW, by phase, warm-up and median, the peer in
// the same run): `arflow bench` (tools/arflow/commands_bench.cpp).

// The whole training loop (tiny config, 64 synthetic sequences of 60 frames, 1 thread): 300 steps
// of a fresh run, and 300 steps of a run resumed from a checkpoint at step 300. The issue measured
// a resumed run at half the speed of a fresh one; these two rows must agree.
static void BM_TrainLoop(benchmark::State& state, bool resumed) {
  torch::set_num_threads(1);
  const auto dir = std::filesystem::temp_directory_path() / ("arflow_bench_loop_" + std::to_string(resumed));
  std::filesystem::remove_all(dir);
  SynthOptions so;
  write_synth_dataset(dir.string(), 64, 2, so);
  TrainOptions o;
  o.data = (dir / "synth_train.h5").string();
  o.config = config_preset("tiny");
  o.config.train.save_every = 300;
  o.config.train.log_every = 100;
  o.seed = 1;
  int run = 0;
  for (auto _ : state) {
    state.PauseTiming();
    o.out = (dir / ("run" + std::to_string(run++))).string();
    o.resume = false;
    o.config.train.steps = 300;
    if (resumed) {
      train(o);  // to step 300, not timed
      o.resume = true;
      o.config.train.steps = 600;
    }
    state.ResumeTiming();
    train(o);
  }
  state.counters["steps_per_s"] = benchmark::Counter(300.0 * state.iterations(), benchmark::Counter::kIsRate);
  std::filesystem::remove_all(dir);
}
// A repetition is one whole run (loader, 300 steps, checkpoints); the median of 3 is reported.
BENCHMARK_CAPTURE(BM_TrainLoop, fresh, false)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(1)
    ->Repetitions(3)
    ->ReportAggregatesOnly(true);
BENCHMARK_CAPTURE(BM_TrainLoop, resumed, true)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(1)
    ->Repetitions(3)
    ->ReportAggregatesOnly(true);

// One sampling step with and without guidance (paper Tab. 5's time per step), batch 16 x 60 frames
// of real synthetic pairs (every class: half of them touch), 2 threads. G is the config's network
// (random weights, so its cost is real), but its prediction is replaced by the true reaction
// (plus 0 x G's, which keeps the graph through G for traditional guidance), so that the guidance
// losses are evaluated on real poses, contacts and all. Reported: ms per step for the batch.
static void BM_GuidedStep(benchmark::State& state, const std::string& preset, GuidanceKind kind) {
  torch::set_num_threads(2);
  auto net = make_net(preset);
  std::vector<torch::Tensor> pairs;
  for (int i = 0; i < 16; ++i) pairs.push_back(synth_sequence(i % 10, 100 + i, SynthOptions{}).motion.narrow(0, 0, 60));
  auto f = pair_to_features(torch::stack(pairs));
  auto x0_raw = f.actor.reshape({16, 60, kFeatureDim}), x1_raw = f.reactor.reshape({16, 60, kFeatureDim});
  auto all = torch::cat({x0_raw, x1_raw}).reshape({-1, kFeatureDim});
  const FeatureStats stats{all.mean(0), all.std(0).clamp_min(0.01)};
  auto x0 = normalise(x0_raw, stats), x1 = normalise(x1_raw, stats);
  Predictor G = [net, x1](const torch::Tensor& x, const torch::Tensor& t) mutable {
    auto p = net->forward(x, t);
    return Prediction{x1 + 0 * p.x1_hat, p.x0_hat, {}};
  };
  GuidanceOptions g;
  g.kind = kind;
  SamplerOptions o;
  o.steps = 1;
  auto parts = make_guidance(g, Skeleton::default_adult(), stats, o, x0);
  o.hook = parts.hook;
  if (parts.wrap_predictor) G = parts.wrap_predictor(G);
  benchmark::DoNotOptimize(sample(G, x0, o));  // warm-up, untimed
  for (auto _ : state) benchmark::DoNotOptimize(sample(G, x0, o));
}
BENCHMARK_CAPTURE(BM_GuidedStep, small_none, std::string("small"), GuidanceKind::None)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(2);
BENCHMARK_CAPTURE(BM_GuidedStep, small_reguid, std::string("small"), GuidanceKind::ReGuid)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(2);
BENCHMARK_CAPTURE(BM_GuidedStep, small_traditional, std::string("small"), GuidanceKind::Traditional)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(2);
BENCHMARK_CAPTURE(BM_GuidedStep, paper_none, std::string("paper"), GuidanceKind::None)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(2);
BENCHMARK_CAPTURE(BM_GuidedStep, paper_reguid, std::string("paper"), GuidanceKind::ReGuid)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(2);
BENCHMARK_CAPTURE(BM_GuidedStep, paper_traditional, std::string("paper"), GuidanceKind::Traditional)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(2);

BENCHMARK_MAIN();
