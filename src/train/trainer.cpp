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

#include "arflow/log.h"
#include "arflow/checkpoint.h"
#include "arflow/distributed.h"
#include "arflow/errors.h"
#include "arflow/motion_file.h"
#include "arflow/train.h"
#include "allocator.h"
#include "files.h"
#include "progress.h"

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
       << "<text x=" << L << " y=" << H - 15 << ">step 0</text><text x=" << W - R - 90 << " y=" << H - 15 << ">step "
       << x_max << "</text><text x=5 y=" << T + 10 << ">" << std::pow(10, y_max) << "</text><text x=5 y=" << H - Bm
       << ">" << std::pow(10, y_min) << "</text></svg></body>";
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
    log_info("removed " + std::to_string(stale) + " temporary file" + (stale > 1 ? "s" : "") +
             " a killed run left in " + o.out);
  if (o.resume && !o.init_from.empty())
    fail_field("init_from",
               "a resumed run goes on from its own checkpoint: resume it or start from another run, not both");
  if (o.resume) {
    if (!fs::exists(model_path)) fail_field("resume", "no checkpoint to resume from: " + model_path);
    if (architecture_of(read_run_config(o.out)) != architecture_of(o.config))
      fail_field("resume", o.out + "/config.json: a different model config than the run was started with");
  } else if (fs::exists(model_path)) {
    fail(model_path, "already exists: resume to continue this run, or give another out folder");
  }
  write_file_atomic(o.out + "/config.json", to_json(o.config).dump(2) + "\n");
  if (!o.init_from.empty() && architecture_of(read_run_config(o.init_from)) != architecture_of(o.config))
    fail(o.init_from + "/config.json", "has another architecture than this run's config: it cannot start it");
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

// One run's networks, optimizer and place in training, shared by the phases of train_with.
struct Run {
  Run(const TrainingMethod& m, const TrainOptions& options, torch::Device d) : method(m), o(options), device(d) {}
  const TrainingMethod& method;
  const TrainOptions& o;
  torch::Device device;
  std::unique_ptr<Communicator> comm;  // data parallel, or null
  bool root = true;                    // rank 0 (or the only process): writes the run folder
  std::shared_ptr<torch::nn::Module> net, ema;
  std::unique_ptr<torch::optim::AdamW> optimizer;
  std::vector<NamedModule> modules;  // what a checkpoint holds: model, and ema when it is kept
  FeatureStats stats{torch::zeros({kFeatureDim}), torch::ones({kFeatureDim})};
  int64_t step = 0;

  std::string model_path() const { return o.out + "/model.pt"; }
  void save() const {
    if (root) save_checkpoint(model_path(), o.config, modules, optimizer.get(), stats, step);
  }
  [[noreturn]] void stop_interrupted() const {  // Ctrl-C: keep the work done so far, then stop
    save();
    if (root)
      log_info("interrupted at step " + std::to_string(step) + "; saved " + model_path() + " (resume to continue)");
    throw Interrupted();
  }
};

// The networks and the optimizer of a fresh run (net, ema, optimizer, modules).
void make_networks(Run& r) {
  const auto& train = r.o.config.train;
  r.net = r.method.make_network();
  r.ema = r.method.make_network();
  r.optimizer = std::make_unique<torch::optim::AdamW>(
      r.net->parameters(), torch::optim::AdamWOptions(train.lr).weight_decay(train.weight_decay));
  r.modules = {{"model", r.net.get()}};
  if (train.ema > 0) r.modules.push_back({"ema", r.ema.get()});
}

// --init-from: the sampling weights of run init_from (its EMA's when it has them) into r.net, its
// statistics returned, and RUN/init_from.json saying where they came from.
FeatureStats load_initial_weights(Run& r) {
  const std::string& dir = r.o.init_from;
  auto ema = r.method.make_network();
  auto info = load_checkpoint(dir + "/model.pt", read_run_config(dir),
                              {{"model", r.net.get()}, {"ema", ema.get(), false}}, nullptr, false);
  if (info.loaded.size() == 2) copy_parameters(*ema, *r.net);
  write_file_atomic(r.o.out + "/init_from.json",
                    nlohmann::json{{"run", dir}, {"step", info.step}, {"weights", info.loaded.back()}}.dump(2) + "\n");
  log_info("starting from the " + info.loaded.back() + " weights of " + dir + " (step " + std::to_string(info.step) +
           ")");
  return info.stats;
}

// The checkpoint's state when resuming (every rank from rank 0's file: a copy for ranks that may
// not see its run folder), else a fresh start: the training clips' statistics, and the same
// initial weights on every rank.
void restore_or_initialise(Run& r, const MotionDataset& data, const LoaderOptions& lo) {
  if (r.o.resume) {
    std::string from = r.model_path();
    if (r.comm && !r.root)
      from = (fs::temp_directory_path() / ("arflow-resume-" + std::to_string(getpid()) + ".pt")).string();
    if (r.comm) broadcast_file(*r.comm, r.model_path(), from);
    auto info = load_checkpoint(from, r.o.config, r.modules, r.optimizer.get(), true);
    if (from != r.model_path()) fs::remove(from);
    r.step = info.step;
    r.stats = info.stats;
    return;
  }
  if (!r.o.init_from.empty() && r.root)
    r.stats = load_initial_weights(r);
  else if (r.o.config.normalise && r.root)
    r.stats = training_clip_stats(data, lo);
  if (r.comm) {
    r.comm->broadcast(r.stats.mean);
    r.comm->broadcast(r.stats.std);
    broadcast_module(*r.comm, *r.net);  // identical initial weights on every rank
  }
  copy_parameters(*r.net, *r.ema);
}

// What one step did, for the log and the progress bar.
struct StepOutcome {
  double loss = 0, lr = 0, grad_norm = 0;
  std::vector<std::pair<std::string, double>> parts;  // the method's named loss terms
  bool finite = true;                                 // false: a skipped step (--skip-nonfinite)
  bool stop = false;                                  // data parallel: some rank saw Ctrl-C
};

// Seconds in the collectives since the last log record.
struct CollectiveSeconds {
  double wait = 0, transfer = 0;
  int64_t steps = 0;
};

// The data-parallel part of a step: one collective for the gradients, the logged values and the
// stop flags together (each rank's values scaled by its share of the global batch).
void sum_over_ranks(Run& r, GradientSum& gradient_sum, double share, StepOutcome& s, CollectiveSeconds& collective) {
  const int64_t n = static_cast<int64_t>(s.parts.size());
  auto extras = torch::zeros({n + 3}, torch::kFloat64);
  extras[0] = s.finite ? s.loss * share : 0.0;
  for (int64_t i = 0; i < n; ++i) extras[1 + i] = std::isfinite(s.parts[i].second) ? s.parts[i].second * share : 0.0;
  extras[n + 1] = s.finite ? 0 : 1;
  extras[n + 2] = interrupted() ? 1 : 0;
  gradient_sum.run(*r.comm, extras);
  collective.wait += gradient_sum.last_wait_seconds();
  collective.transfer += gradient_sum.last_transfer_seconds();
  ++collective.steps;
  if (extras[n + 1].item<double>() == 0) s.loss = extras[0].item<double>();
  for (int64_t i = 0; i < n; ++i) s.parts[i].second = extras[1 + i].item<double>();
  s.finite = extras[n + 1].item<double>() == 0;
  s.stop = extras[n + 2].item<double>() > 0;
}

// One optimisation step on the loader's next batch: the loss, backward, the sum over ranks, gradient
// clipping, AdamW, the EMA. A non-finite step fails (the last checkpoint is kept) or, with
// --skip-nonfinite, is skipped. Advances r.step either way. buffers: the network's (BatchNorm
// statistics), rank 0's for all after each step, as DDP's.
StepOutcome train_step(Run& r, BatchLoader& loader, const FeatureStats& device_stats, GradientSum* gradient_sum,
                       const std::vector<torch::Tensor>& buffers, CollectiveSeconds& collective) {
  const auto& train = r.o.config.train;
  Batch b = loader.next();
  for (auto* x : {&b.x_0, &b.x_1, &b.mask, &b.labels, &b.owners}) *x = x->to(r.device);
  LossTerms terms = r.method.loss(*r.net, b, device_stats);
  StepOutcome s;
  s.lr = learning_rate(train, r.step);
  for (auto& group : r.optimizer->param_groups()) static_cast<torch::optim::AdamWOptions&>(group.options()).lr(s.lr);
  r.optimizer->zero_grad();
  s.loss = terms.total.item<double>();
  for (const auto& part : terms.parts) s.parts.push_back({part.first, part.second.item<double>()});
  s.finite = std::isfinite(s.loss);
  // A rank's share of the global batch: the sum of the ranks' scaled means is the global mean.
  const double share = r.method.loss_is_frame_mean() ? b.frame_share : b.sample_share;
  if (s.finite) (r.comm ? terms.total * share : terms.total).backward();
  if (r.comm) sum_over_ranks(r, *gradient_sum, share, s, collective);
  if (s.finite) {
    s.grad_norm = torch::nn::utils::clip_grad_norm_(r.net->parameters(), train.grad_clip);
    s.finite = std::isfinite(s.grad_norm);
  }
  if (!s.finite) {
    if (!r.o.skip_nonfinite)
      fail(r.o.out, "non-finite loss or gradient at step " + std::to_string(r.step + 1) + " (loss " +
                        std::to_string(s.loss) +
                        "); the last checkpoint is kept. "
                        "Lower lr or set skip_nonfinite");
    if (r.root) log_warning("skipping step " + std::to_string(r.step + 1) + " (non-finite loss or gradient)");
    r.optimizer->zero_grad();
    ++r.step;
    return s;
  }
  r.optimizer->step();
  ++r.step;
  if (r.comm && !buffers.empty())
    for (auto buffer : buffers) r.comm->broadcast(buffer);
  if (train.ema > 0) update_ema(*r.net, *r.ema, train.ema, r.step);
  return s;
}

// A step's record in RUN/log.jsonl (UserError when it cannot be written: a full disk). first: the
// step this session started from; seconds: since then. Resets `collective`.
void log_step(std::ofstream& log, const std::string& log_path, const Run& r, const StepOutcome& s, int64_t first,
              double seconds, CollectiveSeconds& collective) {
  nlohmann::json record{{"step", r.step}, {"loss", s.loss}};
  for (const auto& [name, value] : s.parts) record[name] = value;
  record["lr"] = s.lr;
  record["grad_norm"] = s.grad_norm;
  record["steps_per_s"] = (r.step - first) / std::max(seconds, 1e-9);
  if (r.comm) {
    record["processes"] = r.comm->world_size();
    record["allreduce_s"] =
        collective.transfer / std::max<int64_t>(collective.steps, 1);  // per step: the gradient buckets
    record["sync_wait_s"] =
        collective.wait / std::max<int64_t>(collective.steps, 1);  // per step: waiting for the slowest rank
  }
  collective = {};
  errno = 0;
  log << record.dump() << "\n" << std::flush;
  if (!log) fail(log_path, std::string("cannot write (") + std::strerror(errno ? errno : EIO) + ")");  // a full disk
}

// The loader's options for this run (data parallel: this rank's shard of every batch).
LoaderOptions loader_options(const Run& r) {
  LoaderOptions lo;
  lo.batch_size = r.o.config.train.batch;
  lo.clip_frames = r.o.config.train.clip_frames;
  lo.seed = r.o.seed;
  lo.origin_either = r.o.config.train.origin == "either";
  return lo;
}

}  // namespace

double learning_rate(const TrainConfig& train, int64_t step) {
  const double warm = std::min(1.0, double(step + 1) / std::max(1, train.warmup));
  if (train.lr_decay_from < 0 || step < train.lr_decay_from) return train.lr * warm;
  const double span = std::max(1, train.steps - train.lr_decay_from);
  const double done = std::min(1.0, double(step - train.lr_decay_from) / span);
  return train.lr * warm * (train.lr_final + (1 - train.lr_final) * 0.5 * (1 + std::cos(M_PI * done)));
}

bool train_with(const TrainingMethod& method, const TrainOptions& o) {
  const Config& config = o.config;
  Run r(method, o, parse_device(o.device));
  use_steady_allocator();  // a resumed run must not be slower than a fresh one
  if (o.distributed.active()) r.comm = std::make_unique<Communicator>(o.distributed, r.device);
  r.root = !r.comm || r.comm->rank() == 0;
  on_root_for_all(r.comm.get(), [&] { prepare_run_folder(o); });
  const std::string log_path = o.out + "/log.jsonl";

  torch::manual_seed(o.seed);
  const MotionDataset data(read_dataset(o.data, Flavour::Auto, o.skip_bad));
  if (config.model.num_classes > 0 && config.model.num_classes != data.num_classes())
    fail(o.data, "has " + std::to_string(data.num_classes()) + " classes, the config's model.num_classes is " +
                     std::to_string(config.model.num_classes));
  make_networks(r);
  LoaderOptions lo = loader_options(r);
  restore_or_initialise(r, data, lo);
  // Dropout: each rank its own stream (rank 0 keeps the one a single process would have).
  if (r.comm && !r.root)
    torch::manual_seed(mix_seeds(o.seed ^ static_cast<uint64_t>(r.step), static_cast<uint64_t>(r.comm->rank())));
  const int64_t total = config.train.steps;
  if (r.step >= total) {
    if (r.root)
      log_info(r.model_path() + " is already at step " + std::to_string(r.step) + " of " + std::to_string(total) +
               ": nothing to do (raise steps to train further)");
    return false;
  }
  if (r.comm) {
    lo.shard = r.comm->rank();
    lo.shards = r.comm->world_size();
  }
  r.net->to(r.device);
  r.ema->to(r.device);
  r.net->train();
  const FeatureStats device_stats{r.stats.mean.to(r.device), r.stats.std.to(r.device)};
  BatchLoader loader(data, lo, r.step);  // refuses a batch that does not split over the ranks
  std::unique_ptr<GradientSum> gradient_sum;
  if (r.comm) {
    gradient_sum = std::make_unique<GradientSum>(r.net->parameters());
    if (r.root)
      log_info("data parallel over " + std::to_string(r.comm->world_size()) + " processes (" + r.comm->backend() +
               "): global batch " + std::to_string(lo.batch_size) + " = " + std::to_string(r.comm->world_size()) +
               " x " + std::to_string(lo.batch_size / r.comm->world_size()) + ", gradients summed in " +
               std::to_string(gradient_sum->buckets()) + " bucket(s)");
  }
  const std::vector<torch::Tensor> buffers = r.net->buffers();  // BatchNorm statistics: rank 0's, as DDP's
  std::ofstream log;
  if (r.root && o.resume) drop_log_records_after(log_path, r.step);  // redone after a kill: logged once
  if (r.root) log.open(log_path, o.resume ? std::ios::app : std::ios::trunc);
  std::unique_ptr<Progress> progress;
  if (r.root) progress = std::make_unique<Progress>("train", total - r.step, config.train.log_every * 10);
  const auto start = std::chrono::steady_clock::now();
  const int64_t first = r.step;
  double last_loss = 0;
  CollectiveSeconds collective;
  while (r.step < total) {
    if (!r.comm && interrupted()) r.stop_interrupted();
    const StepOutcome s = train_step(r, loader, device_stats, gradient_sum.get(), buffers, collective);
    if (s.finite) last_loss = s.loss;
    if (s.finite && r.root && (r.step % config.train.log_every == 0 || r.step == total))
      log_step(log, log_path, r, s, first,
               std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), collective);
    char status[96];
    std::snprintf(status, sizeof status, s.finite ? "loss %.4f" : "skipped", s.loss);
    if (progress) progress->update(r.step - first, status);
    // Skipped steps count: the checkpoint is written on schedule and at the end either way.
    if (r.step % config.train.save_every == 0 || r.step == total) r.save();
    if (s.stop) r.stop_interrupted();
  }
  if (!r.root) return true;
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
