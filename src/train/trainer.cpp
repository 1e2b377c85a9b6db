// The one training loop (train.h): every method runs it.
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "arflow/checkpoint.h"
#include "arflow/errors.h"
#include "arflow/files.h"
#include "arflow/memory.h"
#include "arflow/motion_file.h"
#include "arflow/progress.h"
#include "arflow/train.h"

namespace arflow {

namespace fs = std::filesystem;

namespace {

void write_loss_chart(const std::string& log_path, const std::string& out_path) {
  std::ifstream log(log_path);
  std::vector<std::pair<double, double>> points;
  std::string line;
  while (std::getline(log, line)) {
    try {
      auto j = nlohmann::json::parse(line);
      points.push_back({j["step"].get<double>(), j["loss"].get<double>()});
    } catch (...) {
    }
  }
  if (points.empty()) return;
  double x_max = 1, y_min = 1e300, y_max = -1e300;
  for (auto& [x, y] : points) {
    x_max = std::max(x_max, x);
    y_min = std::min(y_min, std::log10(std::max(y, 1e-12)));
    y_max = std::max(y_max, std::log10(std::max(y, 1e-12)));
  }
  if (y_max - y_min < 1e-9) y_max = y_min + 1;
  const double W = 720, H = 360, L = 70, R = 20, T = 20, Bm = 50;
  std::ostringstream path;
  for (size_t i = 0; i < points.size(); ++i) {
    const double x = L + (W - L - R) * points[i].first / x_max;
    const double y = T + (H - T - Bm) * (1 - (std::log10(std::max(points[i].second, 1e-12)) - y_min) / (y_max - y_min));
    path << (i ? " L" : "M") << x << "," << y;
  }
  std::ostringstream html;
  html << "<!doctype html><meta charset=utf-8><title>arflow training loss</title>"
       << "<body style='font-family:sans-serif'><h3>Training loss (log scale) — " << log_path << "</h3>"
       << "<svg width=" << W << " height=" << H << " style='border:1px solid #ccc'>"
       << "<path d='" << path.str() << "' fill=none stroke='#2a5bd7' stroke-width=1.5 />"
       << "<text x=" << L << " y=" << H - 15 << ">step 0</text><text x=" << W - R - 90 << " y=" << H - 15
       << ">step " << x_max << "</text><text x=5 y=" << T + 10 << ">" << std::pow(10, y_max)
       << "</text><text x=5 y=" << H - Bm << ">" << std::pow(10, y_min) << "</text></svg></body>";
  write_file_atomic(out_path, html.str());
}


// Buffers (BatchNorm's running statistics) are copied as they are: they are not averaged.
void copy_buffers(torch::nn::Module& from, torch::nn::Module& to) {
  torch::NoGradGuard no_grad;
  auto src = from.buffers(), dst = to.buffers();
  for (size_t i = 0; i < src.size(); ++i) dst[i].copy_(src[i]);
}

void copy_parameters(torch::nn::Module& from, torch::nn::Module& to) {
  torch::NoGradGuard no_grad;
  auto src = from.parameters(), dst = to.parameters();
  for (size_t i = 0; i < src.size(); ++i) dst[i].copy_(src[i]);
  copy_buffers(from, to);
}

// EMA of the weights (App. G): decay warms up as (1 + step) / (10 + step) towards `ema`.
void update_ema(torch::nn::Module& net, torch::nn::Module& ema, double decay_max, int64_t step) {
  torch::NoGradGuard no_grad;
  const double decay = std::min(decay_max, (1.0 + step) / (10.0 + step));
  auto src = net.parameters(), dst = ema.parameters();
  for (size_t i = 0; i < src.size(); ++i) dst[i].mul_(decay).add_(src[i], 1 - decay);
  copy_buffers(net, ema);
}

// The run folder: refuses to start over an existing run, or to resume with another architecture.
void prepare_run_folder(const TrainOptions& o) {
  std::error_code ec;
  fs::create_directories(o.out, ec);
  if (ec) fail(o.out, "cannot create the run folder (" + ec.message() + ")");
  const std::string model_path = o.out + "/model.pt";
  if (o.resume) {
    if (!fs::exists(model_path)) fail(model_path, "--resume: no checkpoint to resume from");
    if (architecture_of(read_run_config(o.out)) != architecture_of(o.config))
      fail(o.out + "/config.json", "--resume with a different model config than the run was started with");
  } else if (fs::exists(model_path)) {
    fail(model_path, "already exists: use --resume to continue this run, or another --out");
  }
  write_file_atomic(o.out + "/config.json", to_json(o.config).dump(2) + "\n");
}

}  // namespace

bool train_with(const TrainingMethod& method, const TrainOptions& o) {
  const Config& config = o.config;
  const torch::Device device = parse_device(o.device);
  use_steady_allocator();  // a resumed run must not be slower than a fresh one
  prepare_run_folder(o);
  const std::string model_path = o.out + "/model.pt", log_path = o.out + "/log.jsonl";

  torch::manual_seed(o.seed);
  const MotionDataset data(read_dataset(o.data, Flavour::Auto, o.skip_bad));
  if (config.model.num_classes > 0 && config.model.num_classes != data.num_classes())
    fail(o.data, "has " + std::to_string(data.num_classes()) + " classes, the config's model.num_classes is " +
                     std::to_string(config.model.num_classes));
  auto net = method.make_network(), ema = method.make_network();
  const bool use_ema = config.train.ema > 0;
  torch::optim::AdamW optimizer(net->parameters(), torch::optim::AdamWOptions(config.train.lr).weight_decay(config.train.weight_decay));
  LoaderOptions lo;
  lo.batch_size = config.train.batch;
  lo.clip_frames = config.train.clip_frames;
  lo.seed = o.seed;
  lo.origin_either = config.train.origin == "either";
  std::vector<NamedModule> modules = {{"model", net.get()}};
  if (use_ema) modules.push_back({"ema", ema.get()});
  FeatureStats stats;
  int64_t step = 0;
  if (o.resume) {
    auto info = load_checkpoint(model_path, config, modules, &optimizer, true);
    step = info.step;
    stats = info.stats;
  } else {
    stats = config.normalise ? training_clip_stats(data, lo)
                             : FeatureStats{torch::zeros({kFeatureDim}), torch::ones({kFeatureDim})};
    copy_parameters(*net, *ema);
  }
  const int64_t total = config.train.steps;
  if (step >= total) {
    std::cerr << "arflow: " << model_path << " is already at step " << step << " of " << total
              << ": nothing to do (raise --steps to train further)\n";
    return false;
  }
  net->to(device);
  ema->to(device);
  net->train();
  const FeatureStats device_stats{stats.mean.to(device), stats.std.to(device)};
  BatchLoader loader(data, lo, step);
  std::ofstream log(log_path, o.resume ? std::ios::app : std::ios::trunc);
  Progress progress("train", total - step, config.train.log_every * 10);
  const auto start = std::chrono::steady_clock::now();
  const int64_t first = step;
  double last_loss = 0;
  auto save = [&] { save_checkpoint(model_path, config, modules, &optimizer, stats, step); };
  while (step < total) {
    if (interrupted()) {  // Ctrl-C: keep the work done so far, then stop
      save();
      std::cerr << "\narflow: interrupted at step " << step << "; saved " << model_path << " (continue with --resume)\n";
      throw Interrupted();
    }
    Batch b = loader.next();
    for (auto* x : {&b.x_0, &b.x_1, &b.mask, &b.labels}) *x = x->to(device);
    LossTerms terms = method.loss(*net, b, device_stats);
    const double lr = config.train.lr * std::min(1.0, double(step + 1) / std::max(1, config.train.warmup));
    for (auto& group : optimizer.param_groups()) static_cast<torch::optim::AdamWOptions&>(group.options()).lr(lr);
    optimizer.zero_grad();
    const double loss_value = terms.total.item<double>();
    bool finite = std::isfinite(loss_value);
    double grad_norm = 0;
    if (finite) {
      terms.total.backward();
      grad_norm = torch::nn::utils::clip_grad_norm_(net->parameters(), config.train.grad_clip);
      finite = std::isfinite(grad_norm);
    }
    if (!finite) {
      if (!o.skip_nonfinite)
        fail(o.out, "non-finite loss or gradient at step " + std::to_string(step + 1) +
                        " (loss " + std::to_string(loss_value) + "); the last checkpoint is kept. "
                        "Lower --lr or pass --skip-nonfinite");
      std::cerr << "arflow: warning: skipping step " << step + 1 << " (non-finite loss or gradient)\n";
      optimizer.zero_grad();
      ++step;
      continue;
    }
    optimizer.step();
    ++step;
    if (use_ema) update_ema(*net, *ema, config.train.ema, step);
    last_loss = loss_value;
    if (step % config.train.log_every == 0 || step == total) {
      const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      nlohmann::json record{{"step", step}, {"loss", loss_value}};
      for (const auto& [name, value] : terms.parts) record[name] = value.item<double>();
      record["lr"] = lr;
      record["grad_norm"] = grad_norm;
      record["steps_per_s"] = (step - first) / std::max(seconds, 1e-9);
      log << record.dump() << "\n" << std::flush;
    }
    char status[96];
    std::snprintf(status, sizeof status, "loss %.4f", loss_value);
    progress.update(step - first, status);
    if (step % config.train.save_every == 0 || step == total) save();
  }
  char status[96];
  std::snprintf(status, sizeof status, "loss %.4f", last_loss);
  progress.finish(status);
  log.close();
  write_loss_chart(log_path, o.out + "/loss.html");
  return true;
}

bool train(const TrainOptions& o) {
  if (o.config.method == "stgcn") return train_with(*make_recognizer_method(o.config), o);
  if (o.config.method == "regennet") return train_with(*make_regennet_method(o.config, load_skeleton(o.smplx)), o);
  return train_with(*make_arflow_method(o.config, load_skeleton(o.smplx)), o);
}

}  // namespace arflow
