// Benchmarks of the motion core, with the machine's two ceilings (docs/benchmarks.md):
// sgemm GFLOP/s (2048^3 through LibTorch) and copy bandwidth (256 MB, bytes read + written).
// Second argument of each benchmark = LibTorch intra-op threads.
#include <fstream>

#include <benchmark/benchmark.h>
#include <torch/torch.h>
#include <torch/version.h>

#include <unistd.h>

#include <filesystem>

#include "arflow/bvh.h"
#include "arflow/pair_layout.h"
#include "arflow/physics.h"
#include "arflow/render.h"
#include "arflow/rotation.h"
#include "arflow/skeleton.h"
#include "synth.h"

using namespace arflow;

static void BM_Sgemm2048(benchmark::State& state) {
  torch::set_num_threads(static_cast<int>(state.range(1)));
  const int64_t n = state.range(0);
  auto a = torch::randn({n, n}), b = torch::randn({n, n});
  for (auto _ : state) benchmark::DoNotOptimize(torch::mm(a, b));
  state.counters["GFLOP/s"] =
      benchmark::Counter(2.0 * n * n * n, benchmark::Counter::kIsIterationInvariantRate, benchmark::Counter::kIs1000);
}
BENCHMARK(BM_Sgemm2048)->Args({2048, 1})->Args({2048, 2})->Unit(benchmark::kMillisecond)->UseRealTime();

static void BM_Copy256MB(benchmark::State& state) {
  torch::set_num_threads(static_cast<int>(state.range(0)));
  auto src = torch::rand({64 * 1024 * 1024});  // 256 MB of float32
  auto dst = torch::zeros_like(src);           // touch the pages before timing
  dst.copy_(src);
  for (auto _ : state) dst.copy_(src);
  state.counters["GB/s"] = benchmark::Counter(2.0 * src.numel() * 4, benchmark::Counter::kIsIterationInvariantRate,
                                              benchmark::Counter::kIs1000);
}
BENCHMARK(BM_Copy256MB)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

// FK of B*T poses (a training batch is 32 sequences x 60 frames x 2 persons = 3840 poses).
static void BM_ForwardKinematics(benchmark::State& state) {
  torch::set_num_threads(static_cast<int>(state.range(1)));
  const int64_t poses = state.range(0);
  auto skeleton = Skeleton::default_adult();
  auto R = axis_angle_to_matrix(torch::randn({poses, kNumJoints, 3}) * 0.5);
  auto transl = torch::randn({poses, 3});
  for (auto _ : state) benchmark::DoNotOptimize(forward_kinematics(skeleton, R, transl).joints);
  state.counters["poses/s"] = benchmark::Counter(double(poses), benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_ForwardKinematics)
    ->Args({60, 1})
    ->Args({3840, 1})
    ->Args({3840, 2})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// FK forward + backward (what L_inter costs per training step).
static void BM_ForwardKinematicsBackward(benchmark::State& state) {
  torch::set_num_threads(static_cast<int>(state.range(1)));
  const int64_t poses = state.range(0);
  auto skeleton = Skeleton::default_adult();
  auto d6 = torch::randn({poses, kNumJoints, 6}).requires_grad_(true);
  auto transl = torch::randn({poses, 3});
  for (auto _ : state) {
    auto joints = forward_kinematics(skeleton, rotation_6d_to_matrix(d6), transl).joints;
    joints.square().sum().backward();
  }
  state.counters["poses/s"] = benchmark::Counter(double(poses), benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_ForwardKinematicsBackward)->Args({3840, 1})->Args({3840, 2})->Unit(benchmark::kMillisecond)->UseRealTime();

// Pair file -> model features: axis-angle -> 6D for 56 rows of a batch.
static void BM_AxisAngleTo6D(benchmark::State& state) {
  torch::set_num_threads(1);
  auto aa = torch::randn({state.range(0), kNumJoints, 3});
  for (auto _ : state) benchmark::DoNotOptimize(axis_angle_to_rotation_6d(aa));
  state.counters["poses/s"] = benchmark::Counter(double(state.range(0)), benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_AxisAngleTo6D)->Arg(3840)->Unit(benchmark::kMillisecond)->UseRealTime();

// The physical metrics of 200 x 60 frames (one core): 200 synthetic pairs (20 per class), with
// the reactor where it is (real), or replaced by the actor itself moved `shift` cm along x: 0 is
// two bodies in one place (every capsule inside its twin), the deepest overlap there is.
static void BM_PhysicalMetrics(benchmark::State& state) {
  torch::set_num_threads(1);
  SynthOptions options;
  options.frames = 60;
  std::vector<torch::Tensor> pairs;
  for (int k = 0; k < 200; ++k) pairs.push_back(synth_sequence(k % 10, 1000 + uint64_t(k), options).motion);
  auto motion = torch::stack(pairs).to(torch::kFloat64);  // [200,60,56,6]
  if (state.range(0) >= 0) {
    auto moved = motion.narrow(-1, 0, 3).clone();
    moved.select(-2, kTranslationRow).select(-1, 0).add_(double(state.range(0)) / 100);
    motion = torch::cat({motion.narrow(-1, 0, 3), moved}, -1);
  }
  auto skeleton = Skeleton::default_adult();
  auto joints = torch::stack(
      {person_joints(skeleton, motion.narrow(-1, 0, 3)), person_joints(skeleton, motion.narrow(-1, 3, 3))}, 1);
  PhysicalMetrics m;
  for (auto _ : state) m = physical_metrics(joints);
  state.counters["frames"] = double(m.frames);
  state.counters["IF %"] = m.if_percent;
  state.counters["IV cm3"] = m.iv_cm3;
}
BENCHMARK(BM_PhysicalMetrics)
    ->ArgName("shift_cm")
    ->Arg(-1)
    ->Arg(0)
    ->Arg(10)
    ->Arg(30)
    ->Unit(benchmark::kSecond)
    ->UseRealTime()
    ->Iterations(1);

// Outputs of render/export for one 60-frame pair (a synthetic hug): the GIF (480x360), the HTML
// viewer page, the BVH text of one person. frames/s = motion frames per second.
static torch::Tensor hug_pair() {
  SynthOptions options;
  options.frames = 60;
  return synth_sequence(3, 7, options).motion;
}

static void BM_WriteGif(benchmark::State& state) {
  torch::set_num_threads(1);
  auto pair = hug_pair();
  auto skeleton = Skeleton::default_adult();
  const std::string path = "/tmp/arflow-bench-" + std::to_string(::getpid()) + ".gif";
  for (auto _ : state) write_gif(path, pair, skeleton, GifOptions{});
  state.counters["frames/s"] = benchmark::Counter(60.0, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["KB"] = double(std::filesystem::file_size(path)) / 1000;
  std::filesystem::remove(path);
}
BENCHMARK(BM_WriteGif)->Unit(benchmark::kMillisecond)->UseRealTime();

static void BM_ViewerHtml(benchmark::State& state) {
  torch::set_num_threads(1);
  auto pair = hug_pair();
  auto skeleton = Skeleton::default_adult();
  size_t bytes = 0;
  for (auto _ : state) bytes = viewer_html({{"hug", pair}}, skeleton, 30, "hug").size();
  state.counters["frames/s"] = benchmark::Counter(60.0, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["KB"] = double(bytes) / 1000;
}
BENCHMARK(BM_ViewerHtml)->Unit(benchmark::kMillisecond)->UseRealTime();

static void BM_BvhText(benchmark::State& state) {
  torch::set_num_threads(1);
  auto person = hug_pair().narrow(-1, 0, 3);
  auto skeleton = Skeleton::default_adult();
  size_t bytes = 0;
  for (auto _ : state) bytes = bvh_text(person, skeleton, 30).size();
  state.counters["frames/s"] = benchmark::Counter(60.0, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["KB"] = double(bytes) / 1000;
}
BENCHMARK(BM_BvhText)->Unit(benchmark::kMillisecond)->UseRealTime();

int main(int argc, char** argv) {
  std::ifstream cpuinfo("/proc/cpuinfo");
  std::string line, model = "unknown";
  while (std::getline(cpuinfo, line))
    if (line.rfind("model name", 0) == 0) {
      model = line.substr(line.find(':') + 2);
      break;
    }
  benchmark::AddCustomContext("cpu_model", model);
  benchmark::AddCustomContext("libtorch", TORCH_VERSION);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
}
