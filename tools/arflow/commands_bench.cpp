// arflow bench: the machine's ceilings, then streaming (KV-cached engine vs recomputing the prefix),
// many sessions at once, offline sampling and a training step, with the PyTorch peer
// (../shared/peers/arflow_ref.py) run in the same process tree when python3-torch is installed
// (docs/benchmarks.md). Prints tables; --json writes every number.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>

#include <nlohmann/json.hpp>

#include "arflow/checkpoint.h"
#include "arflow/errors.h"
#include "arflow/generate.h"
#include "arflow/model.h"
#include "arflow/pair_layout.h"
#include "arflow/sampler.h"
#include "arflow/stream.h"
#include "arflow/train.h"
#include "baseline.h"
#include "commands.h"
#include "diffusion.h"
#include "files.h"

namespace arflow::cli {

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// Median seconds of `reps` timed runs of f after one untimed warm-up run.
template <typename F>
double median_seconds(F f, int reps) {
  f();
  std::vector<double> t;
  for (int i = 0; i < reps; ++i) {
    auto t0 = Clock::now();
    f();
    t.push_back(since(t0));
  }
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}

double quantile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, size_t(q * double(v.size() - 1) + 0.5))];
}

struct BenchFlags {
  std::string config = "paper", model, peer, json;
  bool quick = false, full = false, stream_only = false;
};

// Matrix-product FLOPs of one evaluation of G on B sequences of T frames (linear layers on every
// token, attention scores and values over the 1+T tokens).
double forward_flops(const ARFlowNetImpl& net, int64_t B, int64_t T) {
  double weights = 0;  // multiply-adds per token of the linear layers
  for (const auto& p : net.named_parameters())
    if (p.value().dim() == 2 && p.key().find("label_embedding") == std::string::npos)
      weights += double(p.value().numel());
  const double tokens = double(T + 1);
  return double(B) * (2 * weights * tokens + net.config.layers * 4.0 * tokens * tokens * net.config.d_model);
}

// A smooth synthetic actor: [T,56,3] (a pose drifting slowly, the root walking).
torch::Tensor synthetic_actor(int64_t T) {
  torch::manual_seed(3);
  auto base = torch::randn({1, kNumRows, 3}) * 0.2, drift = torch::randn({1, kNumRows, 3}) * 0.004;
  auto actor = base + torch::arange(T, torch::kFloat32).reshape({T, 1, 1}) * drift;
  auto root = actor.select(1, kNumRows - 1);
  root.select(1, 0).copy_(0.01 * torch::arange(T, torch::kFloat32));
  root.select(1, 1).fill_(0.9);
  root.select(1, 2).fill_(0.0);
  return actor;
}

struct TrainTiming {
  double step = 0, forward = 0, backward = 0, optimizer = 0;  // medians, seconds
};
// One ARFlow training step at batch 32 x 60 of random features, by phase (median of `reps` after a
// warm-up step).
TrainTiming time_training_step(const Config& config, int reps) {
  torch::AutoGradMode grad(true);
  torch::manual_seed(0);
  auto method = make_arflow_method(config, Skeleton::default_adult());
  auto net = method->make_network();
  net->train();
  torch::optim::AdamW opt(net->parameters(), torch::optim::AdamWOptions(1e-4));
  Batch b;
  b.x_0 = torch::randn({32, 60, kFeatureDim}) * 0.3;
  b.x_1 = torch::randn({32, 60, kFeatureDim}) * 0.3;
  b.mask = torch::ones({32, 60}, torch::kBool);
  b.labels = torch::zeros({32}, torch::kLong);
  b.sample_seeds = torch::arange(32, torch::kLong);
  const FeatureStats stats{torch::zeros({kFeatureDim}), torch::ones({kFeatureDim})};
  std::vector<double> step, forward, backward, optimizer;
  for (int i = 0; i <= reps; ++i) {
    auto t0 = Clock::now();
    auto loss = method->loss(*net, b, stats).total;
    auto t1 = Clock::now();
    opt.zero_grad();
    loss.backward();
    auto t2 = Clock::now();
    opt.step();
    auto t3 = Clock::now();
    if (i == 0) continue;  // warm-up
    auto s = [](Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); };
    step.push_back(s(t0, t3));
    forward.push_back(s(t0, t1));
    backward.push_back(s(t1, t2));
    optimizer.push_back(s(t2, t3));
  }
  return {quantile(step, 0.5), quantile(forward, 0.5), quantile(backward, 0.5), quantile(optimizer, 0.5)};
}

struct Machine {
  double sgemm_gflops = 0, copy_gbs = 0;
};
Machine ceilings(int reps) {
  Machine m;
  auto a = torch::randn({2048, 2048}), b = torch::randn({2048, 2048});
  m.sgemm_gflops = 2.0 * 2048 * 2048 * 2048 / median_seconds([&] { torch::mm(a, b); }, reps) / 1e9;
  auto src = torch::ones({64 << 20}), dst = torch::empty({64 << 20});  // 256 MB each
  m.copy_gbs = 2.0 * 256 * (1 << 20) / median_seconds([&] { dst.copy_(src); }, reps) / 1e9;
  return m;
}

// The peer's JSON, or null when python3-torch or the file is missing.
nlohmann::json run_peer(const std::string& path, bool quick) {
  if (path.empty() || !std::ifstream(path)) return nullptr;
  std::string python;  // the first python3 that has torch (a pyenv shim may come before Debian's)
  for (const char* candidate : {"python3", "/usr/bin/python3"})
    if (std::system((std::string(candidate) + " -c 'import torch' > /dev/null 2>&1").c_str()) == 0) {
      python = candidate;
      break;
    }
  if (python.empty()) return nullptr;
  // The peer's BLAS gets our thread count too: torch.set_num_threads does not reach OpenBLAS's own
  // pool (allocator.h), so a peer told --threads 1 ran its products on every core, against our one
  // (set_compute_threads), from 2026-12-21 on (docs/benchmarks.md, 2026-12-25).
  const std::string threads = std::to_string(torch::get_num_threads());
  const std::string command = "OPENBLAS_NUM_THREADS=" + threads + " OMP_NUM_THREADS=" + threads + " " + python + " '" +
                              path + "' --threads " + threads + (quick ? " --quick" : "");
  std::cerr << "arflow: bench: running the peer: " << command << "\n";
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return nullptr;
  std::string out;
  char buf[4096];
  while (size_t n = fread(buf, 1, sizeof buf, pipe)) out.append(buf, n);
  if (pclose(pipe) != 0) return nullptr;
  auto j = nlohmann::json::parse(out, nullptr, false);
  return j.is_discarded() ? nlohmann::json(nullptr) : j;
}

// The paper's Tab. 3 for any generation method: ms per generated frame of PartnerModel::generate
// (unguided, deterministic) on a batch of 16 actors x 60 frames, at 2, 5, 10 (and with --full 100)
// steps, and the parameter counts. models: (name, model, parameters).
struct TimedModel {
  std::string name;
  std::unique_ptr<PartnerModel> model;
  int64_t parameters;
};
void bench_generation_by_steps(const std::vector<TimedModel>& models, const BenchFlags& f, int reps,
                               nlohmann::json& out) {
  const int64_t B = 16, T = 60;
  std::printf("generation by steps (Tab. 3), batch %lld x %lld frames, unguided, ms per generated frame\n%-34s %12s",
              (long long)B, (long long)T, "method", "parameters");
  std::vector<int> step_counts = {2, 5, 10};
  if (f.full) step_counts.push_back(100);
  for (int steps : step_counts) std::printf(" %5d steps", steps);
  std::printf("\n");
  auto actors = synthetic_actor(T).unsqueeze(0).expand({B, T, kNumRows, 3}).contiguous();
  for (const auto& m : models) {
    std::printf("%-34s %12lld", m.name.c_str(), (long long)m.parameters);
    out["by_steps"][m.name]["parameters"] = m.parameters;
    for (int steps : step_counts) {
      GenerateOptions o;
      o.steps = steps;
      const double s = median_seconds([&] { generate_partners(*m.model, actors, o); }, steps >= 10 ? 1 : reps);
      const double ms = 1e3 * s / double(B * T);
      std::printf(" %8.3f ms", ms);  // 11 wide, as the header
      out["by_steps"][m.name]["ms_per_frame"][std::to_string(steps)] = ms;
    }
    std::printf("\n");
  }
  std::printf("\n");
}

// The models of the Tab. 3 section: the ARFlow run being benchmarked (a trained one, or random
// weights at the preset, and then the baseline at the same preset and statistics too), or, with
// arflow null, the trained baseline run of --model.
std::vector<TimedModel> models_by_steps(const BenchFlags& f, const ARFlowRun* arflow) {
  std::vector<TimedModel> models;
  if (!arflow) {
    auto m = load_model(f.model, "cpu");
    const std::string name = m->describe();
    const int64_t parameters = RegenNet(m->config().model)->parameter_count();
    models.push_back({name, std::move(m), parameters});
    return models;
  }
  auto model = make_arflow_model(arflow->config, arflow->net, arflow->stats, arflow->step, torch::kCPU);
  const std::string name = f.model.empty() ? "arflow " + f.config + " (x1, online)" : model->describe();
  models.push_back({name, std::move(model), arflow->net->parameter_count()});
  if (!f.model.empty()) return models;
  torch::manual_seed(0);
  Config baseline = arflow->config;
  baseline.method = "regennet";
  RegenNet net(baseline.model);
  net->eval();
  const int64_t parameters = net->parameter_count();
  models.push_back({"regennet " + f.config + " (diffusion, online)",
                    make_regennet_model(baseline, net, arflow->stats, 0, torch::kCPU), parameters});
  return models;
}

// ARFlow's run being benchmarked: the trained run of --model, or random weights at --config's preset.
ARFlowRun bench_run(const BenchFlags& f) {
  if (!f.model.empty()) return load_arflow_run(f.model, "cpu");
  torch::manual_seed(0);
  ARFlowRun run;
  run.config = config_preset(f.config);
  run.config.model.max_frames = std::max(run.config.model.max_frames, 160);
  run.net = std::make_shared<ARFlowNetImpl>(run.config.model);
  run.net->eval();
  run.stats = {torch::zeros({kFeatureDim}), torch::full({kFeatureDim}, 0.3f)};
  return run;
}

// The frames whose latency the streaming tables print.
const std::vector<int64_t> kStreamMarks = {10, 60, 150};

// The engines the streaming tables compare, on the same weights: LibTorch ops (forward_streams,
// the code before the fused pass), the fused pass with fp32 weights, and with int8 weights.
struct BenchEngine {
  std::string name;  // "ops fp32", "fused fp32", "fused int8"
  std::shared_ptr<StreamEngine> engine;
};
std::vector<BenchEngine> bench_engines(const ARFlowRun& run) {
  auto make = [&](bool fused, WeightFormat w) {
    EngineOptions o;
    o.fused = fused;
    o.weights = w;
    return std::make_shared<StreamEngine>(run, o);
  };
  return {{"ops fp32", make(false, WeightFormat::Fp32)},
          {"fused fp32", make(true, WeightFormat::Fp32)},
          {"fused int8", make(true, WeightFormat::Int8)}};
}

// The floor of a streamed frame: every weight matrix read once per step by a matrix-vector product
// (what one token through G must do), and each engine's G on one token against 30 cached frames.
// -> {mv_floor_ms_per_step, weight_mb, g_one_token_ms_per_step: {engine: ms}}
nlohmann::json bench_stream_floor(const std::vector<BenchEngine>& engines) {
  std::vector<torch::Tensor> weights, inputs;
  double bytes = 0;
  for (const auto& p : engines[0].engine->net().named_parameters())
    if (p.value().dim() == 2 && p.key().find("label_embedding") == std::string::npos &&
        p.key().find("time_mlp") == std::string::npos) {
      weights.push_back(p.value());
      inputs.push_back(torch::randn({p.value().size(1)}));
      bytes += double(p.value().numel()) * 4;
    }
  const double mv_ms = 1e3 * median_seconds(
                                 [&] {
                                   for (size_t i = 0; i < weights.size(); ++i) torch::mv(weights[i], inputs[i]);
                                 },
                                 200);  // ~0.5 s: a median of 20 moved by 40 % from run to run
  std::printf("floor: %zu weight matrices (%.1f MB fp32) by mv: %.2f ms per step, x5 = %.1f ms per frame\n",
              weights.size(), bytes / 1e6, mv_ms, 5 * mv_ms);
  nlohmann::json out = {{"mv_floor_ms_per_step", mv_ms}, {"weight_mb", bytes / 1e6}};
  auto token = torch::randn({1, 1, kFeatureDim});
  for (const auto& e : engines) {
    std::vector<KVCache> caches;
    e.engine->net().prime(torch::zeros({1}), {}, caches);
    for (int i = 0; i < 30; ++i) e.engine->step(token, {&caches});  // 30 frames of history
    const double g_ms = 1e3 * median_seconds(
                                  [&] {
                                    e.engine->step(token, {&caches});
                                    for (auto& c : caches) c.used -= 1;  // keep the history at 30 frames
                                  },
                                  20);
    std::printf("  G on one token, %-10s %.2f ms per step (%.2f x the mv floor)\n", e.name.c_str(), g_ms, g_ms / mv_ms);
    out["g_one_token_ms_per_step"][e.name] = g_ms;
  }
  return out;
}

// Streaming, batch 1, over T frames (actor: [T,56,3]): per-frame latency by frame index, p50 and
// p99, for each engine, unguided and with the default sampling (RE-GUID + beta), the default
// context and crossfade. -> {"<engine>, <sampling>": {frameN_ms, p50_ms, p99_ms}, "none": the fused
// fp32 unguided row (the peer comparison's)}
nlohmann::json bench_stream_latency(const std::vector<BenchEngine>& engines, const torch::Tensor& actor,
                                    double floor_ms_per_frame, const BenchFlags& f) {
  const int64_t T = actor.size(0);
  nlohmann::json out;
  std::printf(
      "streaming, 1 session, %lld frames, 5 steps, context %lld frames (the oldest half slides out when full; the "
      "next context warm beside it), crossfade %lld\n",
      (long long)T, (long long)engines[0].engine->run().config.train.clip_frames, (long long)StreamOptions{}.fade);
  std::printf("%-30s %9s %9s %9s %9s %9s %8s %9s\n", "engine, sampling", "frame 10", "frame 60", "frame 150", "p50",
              "p99", "p99/p50", "p50/floor");
  GenerateOptions unguided;
  unguided.guidance.kind = GuidanceKind::None;
  unguided.guidance.beta = 0;
  const GenerateOptions standard = generate_options(SamplingSettings{}, false);  // re-guid, beta 0.001
  for (const auto& e : engines)
    for (const auto& [sampling, generate] :
         std::vector<std::pair<std::string, GenerateOptions>>{{"none", unguided}, {"re-guid + beta", standard}}) {
      StreamOptions o;
      o.generate = generate;
      std::vector<std::vector<double>> at(T);
      std::vector<double> all;
      for (int r = 0; r < (f.quick ? 2 : 4); ++r) {
        Reactor reactor(e.engine, o);
        for (int64_t h = 0; h < T; ++h) {
          auto t0 = Clock::now();
          reactor.push(actor[h]);
          const double ms = 1e3 * since(t0);
          if (r > 0) {  // the first session warms up
            at[h].push_back(ms);
            all.push_back(ms);
          }
        }
      }
      const std::string row = e.name + ", " + sampling;
      std::printf("%-30s", row.c_str());
      for (int64_t h : kStreamMarks) {
        std::printf(" %6.2f ms", quantile(at[h - 1], 0.5));
        out[row]["frame" + std::to_string(h) + "_ms"] = quantile(at[h - 1], 0.5);
      }
      const double p50 = quantile(all, 0.5), p99 = quantile(all, 0.99);
      std::printf(" %6.2f ms %6.2f ms %8.2f %9.2f\n", p50, p99, p99 / p50, p50 / floor_ms_per_frame);
      out[row]["p50_ms"] = p50;
      out[row]["p99_ms"] = p99;
      out[row]["p50_over_floor"] = p50 / floor_ms_per_frame;
    }
  out["none"] = out["fused fp32, none"];
  std::printf("\n");
  return out;
}

// Streaming without the cache: frames 1..h sampled again at every frame h, unguided (G: the net).
// -> {frameN_ms}
nlohmann::json bench_stream_naive(const Predictor& G, int64_t max_frames, int reps) {
  nlohmann::json out;
  SamplerOptions so;  // 5 steps, x1-prediction
  auto x = torch::randn({1, kStreamMarks.back(), kFeatureDim});
  std::printf("%-10s", "naive");
  for (int64_t h : kStreamMarks) {
    if (h > max_frames) continue;
    const double ms = 1e3 * median_seconds([&] { sample(G, x.narrow(1, 0, h), so); }, reps);
    std::printf(" %7.2f ms", ms);
    out["frame" + std::to_string(h) + "_ms"] = ms;
  }
  std::printf("   (recompute frames 1..h at every frame, unguided)\n\n");
  return out;
}

// 16 sessions at once through push_batch, unguided, for each engine (actor: [T,56,3]).
// -> {engine: {frames_per_s, p50_ms, p99_ms}}
nlohmann::json bench_push_batch(const std::vector<BenchEngine>& engines, const torch::Tensor& actor,
                                const BenchFlags& f) {
  const int S = 16;
  const int64_t frames = f.quick ? 30 : 90;
  std::printf("%d sessions with push_batch, %lld frames each, unguided\n%-12s %12s %12s %12s\n", S, (long long)frames,
              "engine", "frames/s", "p50 push", "p99 push");
  nlohmann::json out;
  for (const auto& e : engines) {
    std::vector<std::unique_ptr<Reactor>> sessions;
    std::vector<Reactor*> refs;
    StreamOptions o;
    o.generate.guidance.beta = 0;
    for (int s = 0; s < S; ++s) {
      sessions.push_back(std::make_unique<Reactor>(e.engine, o));
      refs.push_back(sessions.back().get());
    }
    std::vector<double> ms;
    auto t_all = Clock::now();
    for (int64_t h = 0; h < frames; ++h) {
      auto t0 = Clock::now();
      Reactor::push_batch(refs, actor[h].unsqueeze(0).expand({S, kNumRows, 3}).contiguous());
      ms.push_back(1e3 * since(t0));
    }
    const double fps = double(S * frames) / since(t_all);
    std::printf("%-12s %12.0f %9.1f ms %9.1f ms\n", e.name.c_str(), fps, quantile(ms, 0.5), quantile(ms, 0.99));
    out[e.name] = {{"frames_per_s", fps}, {"p50_ms", quantile(ms, 0.5)}, {"p99_ms", quantile(ms, 0.99)}};
  }
  std::printf("\n");
  return out;
}

// Offline sampling, batch 64 x 60, unguided, at 2, 5, 10 (and with --full 100) steps.
// -> {steps: {s, gflops}}
nlohmann::json bench_offline(const Predictor& G, const ARFlowNetImpl& net, const BenchFlags& f, int reps,
                             const Machine& m) {
  nlohmann::json out;
  std::printf("offline sampling, batch 64 x 60 frames, unguided\n%-6s %10s %14s %10s %12s\n", "steps", "seconds",
              "ms per frame", "GFLOP/s", "of sgemm");
  auto x0 = torch::randn({64, 60, kFeatureDim});
  std::vector<int> step_counts = {2, 5, 10};
  if (f.full) step_counts.push_back(100);
  for (int steps : step_counts) {
    SamplerOptions o;
    o.steps = steps;
    const double s =
        steps >= 10 ? median_seconds([&] { sample(G, x0, o); }, 1) : median_seconds([&] { sample(G, x0, o); }, reps);
    const double gflops = forward_flops(net, 64, 60) * steps / s / 1e9;
    std::printf("%-6d %10.3f %14.3f %10.1f %11.0f%%\n", steps, s, 1e3 * s / (64 * 60), gflops,
                100 * gflops / m.sgemm_gflops);
    out[std::to_string(steps)] = {{"s", s}, {"gflops", gflops}};
  }
  return out;
}

// One training step, batch 32 x 60 (L_fm + the config's L_inter, backward, AdamW), by phase, and
// without L_inter when the config has it. -> {train_step_s, train_phases_s, [train_step_no_inter_s]}
nlohmann::json bench_training_step(const Config& config, const ARFlowNetImpl& net, int reps, const Machine& m) {
  const TrainTiming all = time_training_step(config, reps);
  const double gflops = 3 * forward_flops(net, 32, 60) / all.step / 1e9;  // forward + 2x for backward
  std::printf(
      "training step, batch 32 x 60, lambda_inter %g: %.3f s (forward + losses %.3f, backward %.3f, AdamW %.3f), "
      "%.1f GFLOP/s, %.0f%% of sgemm\n",
      config.train.lambda_inter, all.step, all.forward, all.backward, all.optimizer, gflops,
      100 * gflops / m.sgemm_gflops);
  nlohmann::json out = {
      {"train_step_s", all.step},
      {"train_phases_s", {{"forward_losses", all.forward}, {"backward", all.backward}, {"optimizer", all.optimizer}}}};
  if (config.train.lambda_inter > 0) {
    Config without = config;
    without.train.lambda_inter = 0;
    const TrainTiming fm = time_training_step(without, reps);
    std::printf(
        "  without L_inter: %.3f s: the interaction loss (FK of both persons, forward and backward) is %.0f%% of a "
        "step\n",
        fm.step, 100 * std::max(0.0, all.step - fm.step) / all.step);
    out["train_step_no_inter_s"] = fm.step;
  }
  std::printf("\n");
  return out;
}

// The peer (--peer, a PyTorch script), in the same run, against our numbers in `ours`.
// -> its JSON, or null when it was not run.
nlohmann::json bench_peer(const BenchFlags& f, const nlohmann::json& ours) {
  auto peer = run_peer(f.peer, f.quick);
  if (peer.is_null()) {
    std::printf("peer: not run (%s)\n", f.peer.empty() ? "no --peer" : "python3-torch or the file is missing");
    return peer;
  }
  auto ratio = [](double mine, double theirs) { return theirs > 0 ? mine / theirs : 0.0; };
  std::printf("peer (%s, torch %s, %d params): ours / peer\n", f.peer.c_str(), peer.value("torch", "?").c_str(),
              peer.value("params", 0));
  const double off = ours["offline"]["5"]["s"], p_off = peer.value("offline_b64_T60_5steps_s", 0.0);
  std::printf("  offline 64x60, 5 steps: %.3f s vs %.3f s = %.2f\n", off, p_off, ratio(off, p_off));
  for (int64_t h : kStreamMarks) {
    const std::string k = "frame" + std::to_string(h) + "_ms";
    const double cached = ours["stream"]["none"][k], naive = ours["stream"]["naive"][k],
                 p = peer.value("stream_naive_ms_frame" + std::to_string(h), 0.0);
    std::printf(
        "  stream frame %3lld: ours cached %.2f ms, ours naive %.2f ms, peer naive %.2f ms = %.3f (cached), %.2f "
        "(naive)\n",
        (long long)h, cached, naive, p, ratio(cached, p), ratio(naive, p));
  }
  const double tr = ours["train_step_s"], p_tr = peer.value("train_b32_T60_step_s", 0.0);
  std::printf("  training step 32x60: %.3f s vs %.3f s = %.2f\n", tr, p_tr, ratio(tr, p_tr));
  return peer;
}

void write_bench_json(const BenchFlags& f, const nlohmann::json& out) {
  if (f.json.empty()) return;
  write_file_atomic(f.json, out.dump(1) + "\n");
  std::cerr << "arflow: wrote " << f.json << "\n";
}

void run_bench(const BenchFlags& f) {
  torch::NoGradGuard no_grad;
  const int reps = f.quick ? 1 : 3;
  std::printf("arflow bench: %s, %d LibTorch thread(s)\n",
              f.model.empty() ? ("config " + f.config + ", random weights").c_str() : ("run " + f.model).c_str(),
              torch::get_num_threads());
  const Machine m = ceilings(3);
  std::printf("ceilings: sgemm 2048^3 %.1f GFLOP/s, copy 256 MB %.1f GB/s (read + write)\n\n", m.sgemm_gflops,
              m.copy_gbs);
  nlohmann::json out = {
      {"threads", torch::get_num_threads()}, {"sgemm_gflops", m.sgemm_gflops}, {"copy_gbs", m.copy_gbs}};

  const std::string method = f.model.empty() ? "arflow" : read_run_config(f.model).method;
  if (method != "arflow") {
    // A baseline run: the streaming engine and the ARFlow training step do not apply to it.
    std::printf("a %s run: the streaming, sessions and training sections are ARFlow's; generation by steps only\n\n",
                method.c_str());
    bench_generation_by_steps(models_by_steps(f, nullptr), f, reps, out);
    write_bench_json(f, out);
    return;
  }
  const ARFlowRun run = bench_run(f);
  ARFlowNetImpl& net = *run.net;
  net.eval();
  out["config"] = run.config.name;
  out["parameters"] = net.parameter_count();
  const Predictor G = [&net](const torch::Tensor& x, const torch::Tensor& t) { return net.forward(x, t); };
  const auto actor = synthetic_actor(300);
  const auto engines = bench_engines(run);

  const auto floor = bench_stream_floor(engines);
  out["stream"] = bench_stream_latency(engines, actor, 5 * floor["mv_floor_ms_per_step"].get<double>(), f);
  out["stream"].update(floor);
  out["stream"]["naive"] = bench_stream_naive(G, run.config.model.max_frames, reps);
  out["push_batch16"] = bench_push_batch(engines, actor, f);
  if (f.stream_only) return write_bench_json(f, out);
  out["offline"] = bench_offline(G, net, f, reps, m);
  bench_generation_by_steps(models_by_steps(f, &run), f, reps, out);
  out.update(bench_training_step(run.config, net, reps, m));
  const auto peer = bench_peer(f, out);
  if (!peer.is_null()) out["peer"] = peer;
  write_bench_json(f, out);
}

}  // namespace

void register_bench_commands(CLI::App& app, Commands& commands) {
  auto f = std::make_shared<BenchFlags>();
  auto* sub =
      app.add_subcommand("bench",
                         "Latency and throughput: streaming, many sessions, offline sampling, generation by steps for "
                         "ARFlow and the diffusion baseline (Tab. 3), a training step, and the PyTorch peer");
  sub->footer(
      "Use the global --threads to fix LibTorch's intra-op threads (docs/benchmarks.md measures with 1). Record "
      "results in "
      "docs/benchmarks.md.");
  sub->add_option("--config", f->config, "network preset with random weights (tiny, small, paper)")
      ->check(CLI::IsMember({"tiny", "small", "paper"}));
  sub->add_option("--model", f->model,
                  "time a trained run instead (its config and weights); a diffusion-baseline run gets the "
                  "generation-by-steps table only");
  sub->add_option("--peer", f->peer,
                  "the PyTorch peer script (../shared/peers/arflow_ref.py), run when python3-torch is installed");
  sub->add_option("--json", f->json, "also write every number to this JSON file");
  sub->add_flag("--quick", f->quick, "one timed repetition instead of three, fewer frames (a smoke run)");
  sub->add_flag("--stream-only", f->stream_only,
                "only the streaming sections: the floor, per-frame latency and the sessions of push_batch");
  sub->add_flag("--full", f->full, "also time 100-step sampling, offline and by steps (minutes with the paper config)");
  commands.push_back({sub, [f] { run_bench(*f); }});
}

}  // namespace arflow::cli
