#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "arflow/errors.h"
#include "arflow/files.h"
#include "arflow/flow.h"
#include "arflow/progress.h"
#include "arflow/train.h"

namespace arflow {

namespace fs = std::filesystem;

torch::Device parse_device(const std::string& device) {
  if (device == "cpu") return torch::kCPU;
  if (device == "cuda") {
    if (!torch::cuda::is_available()) fail("--device", "cuda requested but this LibTorch has no usable CUDA device");
    return torch::kCUDA;
  }
  fail("--device", "unknown device '" + device + "' (cpu or cuda)");
}

namespace {

torch::Tensor string_tensor(const std::string& s) {
  return torch::from_blob(const_cast<char*>(s.data()), {static_cast<int64_t>(s.size())}, torch::kUInt8).clone();
}
std::string tensor_string(const torch::Tensor& t) {
  auto c = t.contiguous();
  return std::string(static_cast<const char*>(c.data_ptr()), c.numel());
}

void save_checkpoint(const std::string& path, const Config& config, ARFlowNet& net, ARFlowNet& ema, bool has_ema,
                     torch::optim::Optimizer& optimizer, const FeatureStats& stats, int64_t step) {
  torch::serialize::OutputArchive archive, model, average, optim;
  net->save(model);
  archive.write("model", model);
  if (has_ema) {
    ema->save(average);
    archive.write("ema", average);
  }
  optimizer.save(optim);
  archive.write("optimizer", optim);
  archive.write("step", torch::tensor(step));
  archive.write("rng", torch::globalContext().defaultGenerator(torch::kCPU).get_state());
  archive.write("mean", stats.mean);
  archive.write("std", stats.std);
  archive.write("architecture", string_tensor(architecture_of(config).dump()));
  AtomicOutput out(path);
  archive.save_to(out.temp_path());
  out.commit();
}

// Reads the parts of a checkpoint; net/ema/optimizer may be null. Checks the architecture.
int64_t load_checkpoint(const std::string& path, const Config& config, ARFlowNet* net, ARFlowNet* ema,
                        torch::optim::Optimizer* optimizer, FeatureStats& stats, bool restore_rng, bool* has_ema) {
  require_readable(path);
  torch::serialize::InputArchive archive;
  try {
    archive.load_from(path);
  } catch (const c10::Error& e) {
    fail(path, "not an arflow checkpoint (" + std::string(e.what_without_backtrace()).substr(0, 120) + ")");
  }
  try {
    torch::Tensor arch;
    archive.read("architecture", arch);
    const auto saved = nlohmann::json::parse(tensor_string(arch));
    if (saved != architecture_of(config))
      fail(path, "was trained with a different model config: " + saved.dump() + " vs config.json " +
                     architecture_of(config).dump());
    torch::serialize::InputArchive model, average, optim;
    if (net) {
      archive.read("model", model);
      (*net)->load(model);
    }
    bool ema_present = archive.try_read("ema", average);
    if (has_ema) *has_ema = ema_present;
    if (ema && ema_present) (*ema)->load(average);
    if (optimizer) {
      archive.read("optimizer", optim);
      optimizer->load(optim);
    }
    torch::Tensor step, rng;
    archive.read("step", step);
    archive.read("mean", stats.mean);
    archive.read("std", stats.std);
    if (restore_rng) {
      archive.read("rng", rng);
      at::Generator generator = torch::globalContext().defaultGenerator(torch::kCPU);  // shares the state
      generator.set_state(rng);
    }
    return step.item<int64_t>();
  } catch (const c10::Error& e) {
    fail(path, "corrupt or incompatible checkpoint (" + std::string(e.what_without_backtrace()).substr(0, 160) + ")");
  } catch (const nlohmann::json::exception& e) {
    fail(path, "corrupt checkpoint (architecture record unreadable)");
  }
}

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

}  // namespace

Predictor Run::predictor(const torch::Tensor& labels) const {
  auto net = this->net;
  return [net, labels](const torch::Tensor& x_t, const torch::Tensor& t) mutable { return net->forward(x_t, t, labels); };
}

Run load_run(const std::string& dir, const std::string& device) {
  const std::string config_path = dir + "/config.json";
  require_readable(config_path);
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(read_file_bytes(config_path));
  } catch (const nlohmann::json::exception& e) {
    fail(config_path, std::string("not valid JSON: ") + e.what());
  }
  Run run;
  run.config = config_from_json(j, config_path);
  run.device = parse_device(device);
  run.net = ARFlowNet(run.config.model);
  ARFlowNet ema(run.config.model);
  bool has_ema = false;
  run.step = load_checkpoint(dir + "/model.pt", run.config, &run.net, &ema, nullptr, run.stats, false, &has_ema);
  if (has_ema) run.net = ema;
  run.net->to(run.device);
  run.net->eval();
  return run;
}

void train(const TrainOptions& o) {
  const Config& config = o.config;
  if (config.method != "arflow") fail("--method", "'" + config.method + "' is not available yet (planned: the baseline issue)");
  const torch::Device device = parse_device(o.device);
  std::error_code ec;
  fs::create_directories(o.out, ec);
  if (ec) fail(o.out, "cannot create the run folder (" + ec.message() + ")");
  const std::string config_path = o.out + "/config.json", model_path = o.out + "/model.pt",
                    log_path = o.out + "/log.jsonl";
  if (o.resume) {
    if (!fs::exists(model_path)) fail(model_path, "--resume: no checkpoint to resume from");
    const auto saved = config_from_json(nlohmann::json::parse(read_file_bytes(config_path)), config_path);
    if (architecture_of(saved) != architecture_of(config))
      fail(config_path, "--resume with a different model config than the run was started with");
  } else if (fs::exists(model_path)) {
    fail(model_path, "already exists: use --resume to continue this run, or another --out");
  }
  write_file_atomic(config_path, to_json(config).dump(2) + "\n");

  torch::manual_seed(o.seed);
  const Skeleton skeleton = Skeleton::load(o.smplx);
  const MotionDataset data(read_dataset(o.data, Flavour::Auto, o.skip_bad));
  if (config.model.num_classes > 0 && config.model.num_classes != data.num_classes())
    fail(o.data, "has " + std::to_string(data.num_classes()) + " classes, the config's model.num_classes is " +
                     std::to_string(config.model.num_classes));
  ARFlowNet net(config.model), ema(config.model);
  const bool use_ema = config.train.ema > 0;
  torch::optim::AdamW optimizer(net->parameters(), torch::optim::AdamWOptions(config.train.lr).weight_decay(config.train.weight_decay));
  FeatureStats stats;
  int64_t step = 0;
  if (o.resume) {
    step = load_checkpoint(model_path, config, &net, &ema, &optimizer, stats, true, nullptr);
  } else {
    if (config.normalise) stats = data.feature_stats();
    else stats = {torch::zeros({kFeatureDim}), torch::ones({kFeatureDim})};
    torch::NoGradGuard no_grad;
    auto src = net->parameters(), dst = ema->parameters();
    for (size_t i = 0; i < src.size(); ++i) dst[i].copy_(src[i]);
  }
  net->to(device);
  ema->to(device);
  net->train();
  LoaderOptions lo;
  lo.batch_size = config.train.batch;
  lo.clip_frames = config.train.clip_frames;
  lo.seed = o.seed;
  BatchLoader loader(data, lo, step);
  std::ofstream log(log_path, o.resume ? std::ios::app : std::ios::trunc);
  const int64_t total = config.train.steps;
  Progress progress("train", total - step, config.train.log_every * 10);
  const auto start = std::chrono::steady_clock::now();
  const int64_t first = step;
  double last_loss = 0;
  while (step < total) {
    if (interrupted()) {  // Ctrl-C: keep the work done so far, then stop
      save_checkpoint(model_path, config, net, ema, use_ema, optimizer, stats, step);
      std::cerr << "\narflow: interrupted at step " << step << "; saved " << model_path << " (continue with --resume)\n";
      throw Interrupted();
    }
    Batch b = loader.next();
    auto x_0 = normalise(b.x_0, stats).to(device), x_1 = normalise(b.x_1, stats).to(device);
    auto mask = b.mask.to(device);
    const int64_t B = x_0.size(0);
    auto t = torch::rand({B}, x_0.options());
    auto x_t = interpolate(x_0, x_1, t, config.sigma_min);  // Eq. 4
    torch::Tensor labels;
    if (config.model.num_classes > 0) {
      labels = b.labels.clone();
      labels.masked_fill_(torch::rand({B}) < config.train.label_dropout, -1);
    }
    auto p = net->forward(x_t, t, labels);
    torch::Tensor fm, x1_hat;
    if (config.model.predict_v) {
      fm = flow_matching_loss(p.v, target_velocity(x_0, x_1, config.sigma_min), mask);
      x1_hat = x1_from_velocity(p.v, x_t, t, config.sigma_min);  // Eq. 23
    } else {
      fm = flow_matching_loss(p.x1_hat, x_1, mask);                 // Eq. 5
      if (p.x0_hat.defined()) fm = fm + flow_matching_loss(p.x0_hat, x_0, mask);
      x1_hat = p.x1_hat;
    }
    auto inter = config.train.lambda_inter > 0
                     ? interaction_loss(skeleton, denormalise(x_0, stats), denormalise(x_1, stats),
                                        denormalise(x1_hat, stats), mask)
                     : torch::zeros({}, x_0.options());
    auto loss = fm + config.train.lambda_inter * inter;
    const double lr = config.train.lr * std::min(1.0, double(step + 1) / std::max(1, config.train.warmup));
    for (auto& group : optimizer.param_groups()) static_cast<torch::optim::AdamWOptions&>(group.options()).lr(lr);
    optimizer.zero_grad();
    const double loss_value = loss.item<double>();
    bool finite = std::isfinite(loss_value);
    double grad_norm = 0;
    if (finite) {
      loss.backward();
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
    if (use_ema) {
      torch::NoGradGuard no_grad;
      const double decay = std::min(config.train.ema, (1.0 + step) / (10.0 + step));
      auto src = net->parameters(), dst = ema->parameters();
      for (size_t i = 0; i < src.size(); ++i) dst[i].mul_(decay).add_(src[i], 1 - decay);
    }
    last_loss = loss_value;
    if (step % config.train.log_every == 0 || step == total) {
      const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      log << nlohmann::json{{"step", step}, {"loss", loss_value}, {"l_fm", fm.item<double>()},
                            {"l_inter", inter.item<double>()}, {"lr", lr}, {"grad_norm", grad_norm},
                            {"steps_per_s", (step - first) / std::max(seconds, 1e-9)}}.dump()
          << "\n" << std::flush;
    }
    char status[96];
    std::snprintf(status, sizeof status, "loss %.4f", loss_value);
    progress.update(step - first, status);
    if (step % config.train.save_every == 0 || step == total)
      save_checkpoint(model_path, config, net, ema, use_ema, optimizer, stats, step);
  }
  char status[96];
  std::snprintf(status, sizeof status, "loss %.4f", last_loss);
  progress.finish(status);
  log.close();
  write_loss_chart(log_path, o.out + "/loss.html");
}

}  // namespace arflow
