// The one training loop (train.h): every method runs it.
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <unistd.h>
#include <iostream>
#include <sstream>

#include "arflow/checkpoint.h"
#include "arflow/distributed.h"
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

// log.jsonl without the records past `step`: those of steps a killed run made after its last
// checkpoint, which the resumed run makes again.
void drop_log_records_after(const std::string& log_path, int64_t step) {
  std::ifstream in(log_path);
  std::string line, kept;
  bool dropped = false;
  while (std::getline(in, line)) {
    try {
      if (nlohmann::json::parse(line).at("step").get<int64_t>() > step) {
        dropped = true;
        continue;
      }
    } catch (const nlohmann::json::exception&) {  // a line cut by the kill
      dropped = true;
      continue;
    }
    kept += line + "\n";
  }
  if (dropped) write_file_atomic(log_path, kept);
}

// The run folder: refuses to start over an existing run, or to resume with another architecture.
void prepare_run_folder(const TrainOptions& o) {
  std::error_code ec;
  fs::create_directories(o.out, ec);
  if (ec) fail(o.out, "cannot create the run folder (" + ec.message() + ")");
  const std::string model_path = o.out + "/model.pt";
  if (const int stale = remove_stale_temporaries(o.out))  // a killed run's half-written checkpoint
    std::cerr << "arflow: removed " << stale << " temporary file" << (stale > 1 ? "s" : "") << " a killed run left in " << o.out << "\n";
  if (o.resume) {
    if (!fs::exists(model_path)) fail(model_path, "--resume: no checkpoint to resume from");
    if (architecture_of(read_run_config(o.out)) != architecture_of(o.config))
      fail(o.out + "/config.json", "--resume with a different model config than the run was started with");
  } else if (fs::exists(model_path)) {
    fail(model_path, "already exists: use --resume to continue this run, or another --out");
  }
  write_file_atomic(o.out + "/config.json", to_json(o.config).dump(2) + "\n");
}

// Data parallel: runs `prepare` on rank 0 alone and tells every rank whether it worked (a refused
// run stops every rank, with rank 0's message alone).
void on_root_for_all(Communicator* comm, const std::function<void()>& prepare) {
  if (!comm) return prepare();
  auto failed = torch::zeros({1}, torch::kFloat64);
  std::exception_ptr error;
  if (comm->rank() == 0) {
    try {
      prepare();
    } catch (...) {
      error = std::current_exception();
      failed.fill_(1);
    }
  }
  comm->broadcast(failed);
  if (error) std::rethrow_exception(error);
  if (failed.item<double>() > 0) throw ExitWith(2, "");
}

}  // namespace

bool train_with(const TrainingMethod& method, const TrainOptions& o) {
  const Config& config = o.config;
  const torch::Device device = parse_device(o.device);
  use_steady_allocator();  // a resumed run must not be slower than a fresh one
  std::unique_ptr<Communicator> comm;
  if (o.distributed.active()) comm = std::make_unique<Communicator>(o.distributed, device);
  const bool root = !comm || comm->rank() == 0;
  on_root_for_all(comm.get(), [&] { prepare_run_folder(o); });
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
  FeatureStats stats{torch::zeros({kFeatureDim}), torch::ones({kFeatureDim})};
  int64_t step = 0;
  if (o.resume) {
    // Every rank starts from rank 0's checkpoint (a copy for ranks that may not see its run folder).
    std::string from = model_path;
    if (comm && !root) from = (fs::temp_directory_path() / ("arflow-resume-" + std::to_string(getpid()) + ".pt")).string();
    if (comm) broadcast_file(*comm, model_path, from);
    auto info = load_checkpoint(from, config, modules, &optimizer, true);
    if (from != model_path) fs::remove(from);
    step = info.step;
    stats = info.stats;
  } else {
    if (config.normalise && root) stats = training_clip_stats(data, lo);
    if (comm) {
      comm->broadcast(stats.mean);
      comm->broadcast(stats.std);
      broadcast_module(*comm, *net);  // identical initial weights on every rank
    }
    copy_parameters(*net, *ema);
  }
  // Dropout: each rank its own stream (rank 0 keeps the one a single process would have).
  if (comm && !root) torch::manual_seed(mix_seeds(o.seed ^ static_cast<uint64_t>(step), static_cast<uint64_t>(comm->rank())));
  const int64_t total = config.train.steps;
  if (step >= total) {
    if (root)
      std::cerr << "arflow: " << model_path << " is already at step " << step << " of " << total
                << ": nothing to do (raise --steps to train further)\n";
    return false;
  }
  if (comm) {
    lo.shard = comm->rank();
    lo.shards = comm->world_size();
  }
  net->to(device);
  ema->to(device);
  net->train();
  const FeatureStats device_stats{stats.mean.to(device), stats.std.to(device)};
  BatchLoader loader(data, lo, step);  // refuses a batch that does not split over the ranks
  std::unique_ptr<GradientSum> gradient_sum;
  if (comm) {
    gradient_sum = std::make_unique<GradientSum>(net->parameters());
    if (root)
      std::cerr << "arflow: data parallel over " << comm->world_size() << " processes (" << comm->backend()
                << "): global batch " << lo.batch_size << " = " << comm->world_size() << " x " << lo.batch_size / comm->world_size()
                << ", gradients summed in " << gradient_sum->buckets() << " bucket(s)\n";
  }
  std::vector<torch::Tensor> buffers = net->buffers();  // BatchNorm statistics: rank 0's, as DDP's
  std::ofstream log;
  if (root && o.resume) drop_log_records_after(log_path, step);  // redone after a kill: logged once
  if (root) log.open(log_path, o.resume ? std::ios::app : std::ios::trunc);
  std::unique_ptr<Progress> progress;
  if (root) progress = std::make_unique<Progress>("train", total - step, config.train.log_every * 10);
  const auto start = std::chrono::steady_clock::now();
  const int64_t first = step;
  double last_loss = 0, wait_seconds = 0, reduce_seconds = 0;  // in the collectives since the last log record
  int64_t reduce_steps = 0;
  auto save = [&] {
    if (root) save_checkpoint(model_path, config, modules, &optimizer, stats, step);
  };
  auto stop_interrupted = [&] {  // Ctrl-C: keep the work done so far, then stop
    save();
    if (root) std::cerr << "\narflow: interrupted at step " << step << "; saved " << model_path << " (continue with --resume)\n";
    throw Interrupted();
  };
  while (step < total) {
    if (!comm && interrupted()) stop_interrupted();
    Batch b = loader.next();
    for (auto* x : {&b.x_0, &b.x_1, &b.mask, &b.labels}) *x = x->to(device);
    LossTerms terms = method.loss(*net, b, device_stats);
    const double lr = config.train.lr * std::min(1.0, double(step + 1) / std::max(1, config.train.warmup));
    for (auto& group : optimizer.param_groups()) static_cast<torch::optim::AdamWOptions&>(group.options()).lr(lr);
    optimizer.zero_grad();
    double loss_value = terms.total.item<double>();
    std::vector<double> parts;
    for (const auto& part : terms.parts) parts.push_back(part.second.item<double>());
    bool finite = std::isfinite(loss_value), stop = false;
    // A rank's share of the global batch: the sum of the ranks' scaled means is the global mean.
    const double share = method.loss_is_frame_mean() ? b.frame_share : b.sample_share;
    if (finite) (comm ? terms.total * share : terms.total).backward();
    if (comm) {  // one collective step: gradients, the logged values and the stop flags together
      const int64_t n = static_cast<int64_t>(parts.size());
      auto extras = torch::zeros({n + 3}, torch::kFloat64);
      extras[0] = finite ? loss_value * share : 0.0;
      for (int64_t i = 0; i < n; ++i) extras[1 + i] = std::isfinite(parts[i]) ? parts[i] * share : 0.0;
      extras[n + 1] = finite ? 0 : 1;
      extras[n + 2] = interrupted() ? 1 : 0;
      gradient_sum->run(*comm, extras);
      wait_seconds += gradient_sum->last_wait_seconds();
      reduce_seconds += gradient_sum->last_transfer_seconds();
      ++reduce_steps;
      if (extras[n + 1].item<double>() == 0) loss_value = extras[0].item<double>();
      for (int64_t i = 0; i < n; ++i) parts[i] = extras[1 + i].item<double>();
      finite = extras[n + 1].item<double>() == 0;
      stop = extras[n + 2].item<double>() > 0;
    }
    double grad_norm = 0;
    if (finite) {
      grad_norm = torch::nn::utils::clip_grad_norm_(net->parameters(), config.train.grad_clip);
      finite = std::isfinite(grad_norm);
    }
    if (!finite) {
      if (!o.skip_nonfinite)
        fail(o.out, "non-finite loss or gradient at step " + std::to_string(step + 1) +
                        " (loss " + std::to_string(loss_value) + "); the last checkpoint is kept. "
                        "Lower --lr or pass --skip-nonfinite");
      if (root) std::cerr << "arflow: warning: skipping step " << step + 1 << " (non-finite loss or gradient)\n";
      optimizer.zero_grad();
      ++step;
    } else {
      optimizer.step();
      ++step;
      if (comm && !buffers.empty())
        for (auto& buffer : buffers) comm->broadcast(buffer);
      if (use_ema) update_ema(*net, *ema, config.train.ema, step);
      last_loss = loss_value;
    }
    if (finite && root && (step % config.train.log_every == 0 || step == total)) {
      const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      nlohmann::json record{{"step", step}, {"loss", loss_value}};
      for (size_t i = 0; i < parts.size(); ++i) record[terms.parts[i].first] = parts[i];
      record["lr"] = lr;
      record["grad_norm"] = grad_norm;
      record["steps_per_s"] = (step - first) / std::max(seconds, 1e-9);
      if (comm) {
        record["processes"] = comm->world_size();
        record["allreduce_s"] = reduce_seconds / std::max<int64_t>(reduce_steps, 1);  // per step: the gradient buckets
        record["sync_wait_s"] = wait_seconds / std::max<int64_t>(reduce_steps, 1);  // per step: waiting for the slowest rank
      }
      wait_seconds = reduce_seconds = 0;
      reduce_steps = 0;
      errno = 0;
      log << record.dump() << "\n" << std::flush;
      if (!log) fail(log_path, std::string("cannot write (") + std::strerror(errno ? errno : EIO) + ")");  // a full disk
    }
    char status[96];
    std::snprintf(status, sizeof status, finite ? "loss %.4f" : "skipped", loss_value);
    if (progress) progress->update(step - first, status);
    // Skipped steps count: the checkpoint is written on schedule and at the end either way.
    if (step % config.train.save_every == 0 || step == total) save();
    if (stop) stop_interrupted();
  }
  if (!root) return true;
  char status[96];
  std::snprintf(status, sizeof status, "loss %.4f", last_loss);
  progress->finish(status);
  log.close();
  write_loss_chart(log_path, o.out + "/loss.html");
  return true;
}

bool train(const TrainOptions& o) {
  try {
    if (o.config.method == "stgcn") return train_with(*make_recognizer_method(o.config), o);
    if (o.config.method == "regennet") return train_with(*make_regennet_method(o.config, load_skeleton(o.smplx)), o);
    return train_with(*make_arflow_method(o.config, load_skeleton(o.smplx)), o);
  } catch (const UserError&) {  // a launched worker's error is rank 0's (the same files) and the launcher's to report
    if (o.distributed.launched && o.distributed.rank != 0) throw ExitWith(2, "");
    throw;
  } catch (const Interrupted&) {
    if (o.distributed.launched && o.distributed.rank != 0) throw ExitWith(130, "");
    throw;
  }
}

}  // namespace arflow
