// arflow stream: actor frames on stdin as they arrive, one reaction frame on stdout per actor
// frame, flushed at once (stream.h).
#include <algorithm>
#include <chrono>
#include <deque>
#include <cstdio>
#include <iostream>

#include "arflow/errors.h"
#include "arflow/motion_file.h"
#include "arflow/checkpoint.h"
#include "arflow/stream.h"
#include "commands.h"
#include "flags.h"
#include "role_classifier.h"
#include "role_switching.h"

namespace arflow::cli {

namespace {

struct StreamFlags : SessionFlags {
  std::string format = "jsonl", roles, role_classifier;
};

// Reads the next frame: true with `frame` set, true with `error` set (a bad frame, skipped), or
// false at the end of the input.
class FrameReader {
 public:
  explicit FrameReader(bool f32) : f32_(f32) {}
  bool next(torch::Tensor& frame, std::string& error) {
    error.clear();
    if (f32_) {
      float values[kNumRows * 3];
      const size_t got = std::fread(values, 1, sizeof values, stdin);
      if (got == 0) return false;
      if (got < sizeof values) {
        error = "incomplete: " + std::to_string(got) + " of " + std::to_string(sizeof values) +
                " bytes before the end of the input";
        return true;
      }
      return parse([&] { return f32_frame(values); }, frame, error);
    }
    std::string line;
    while (std::getline(std::cin, line))
      if (line.find_first_not_of(" \t\r") != std::string::npos)
        return parse([&] { return parse_json_frame(line); }, frame, error);
    return false;  // blank lines are not frames
  }

 private:
  template <typename Parse>
  static bool parse(Parse p, torch::Tensor& frame, std::string& error) {
    try {
      frame = p();
    } catch (const UserError& e) {
      error = cli_message(e);
    }
    return true;
  }
  bool f32_;
};

void write_frame(const torch::Tensor& frame, bool f32) {
  if (f32) {
    auto f = frame.contiguous();
    std::fwrite(f.data_ptr<float>(), sizeof(float), size_t(f.numel()), stdout);
  } else {
    std::fputs((json_frame(frame) + "\n").c_str(), stdout);
  }
  std::fflush(stdout);
}

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, size_t(q * double(v.size() - 1) + 0.5))];
}

// What answers each frame: one session in the flags' direction, or with --roles the role switcher,
// whose direction follows the role classifier live (auto) or a fixed --roles forward / reverse.
class Responder {
 public:
  Responder(const StreamFlags& f, const std::shared_ptr<StreamEngine>& engine, const StreamOptions& o) {
    if (f.roles.empty()) {
      reactor_ = std::make_unique<Reactor>(engine, o);
      return;
    }
    fixed_ = f.roles == "reverse" ? 1 : 0;
    if (f.roles == "auto") {
      classifier_ = std::make_unique<RoleClassifier>(RoleClassifier::load(f.role_classifier, f.device));
      hold_ = std::make_unique<RoleHold>(classifier_->hold());
    }
    switcher_ = std::make_unique<RoleSwitcher>(engine, o);
  }
  torch::Tensor push(const torch::Tensor& frame) {  // frame [56,3] -> [56,3]
    if (reactor_) return reactor_->push(frame);
    int64_t direction = fixed_;
    if (classifier_) {
      recent_.push_back(frame);
      if (int64_t(recent_.size()) > classifier_->window()) recent_.pop_front();
      direction = hold_->push(
          classifier_->raw_role_now(torch::stack(std::vector<torch::Tensor>(recent_.begin(), recent_.end()))));
    }
    return switcher_->push(frame, direction);
  }
  int64_t context() const { return reactor_ ? reactor_->context() : switcher_->session().context(); }
  int64_t fade() const { return reactor_ ? reactor_->fade() : switcher_->session().fade(); }
  std::string roles_summary() const {
    return switcher_ ? ", " + std::to_string(switcher_->switches()) + " role switches" : "";
  }

 private:
  std::unique_ptr<Reactor> reactor_;
  std::unique_ptr<RoleSwitcher> switcher_;
  std::unique_ptr<RoleClassifier> classifier_;
  std::unique_ptr<RoleHold> hold_;
  std::deque<torch::Tensor> recent_;  // the classifier's window of the latest frames
  int64_t fixed_ = 0;
};

void run_stream(const StreamFlags& f) {
  if (!f.roles.empty())
    check_role_request(f.roles, !f.role_classifier.empty(), f.reverse, read_run_config(f.model), false);
  else if (!f.role_classifier.empty())
    fail("--role-classifier", "needs --roles auto");
  StreamOptions o;
  auto engine = load_session_engine(f, o);
  Responder reactor(f, engine, o);
  const int64_t trained = engine->run().config.train.clip_frames;
  if (reactor.context() > trained)
    std::cerr << "arflow: warning: --context " << reactor.context()
              << " is longer than the clips the model was trained on (" << trained << " frames): frames past "
              << trained << " use positions it never saw in training\n";
  const std::string what = !f.roles.empty() ? "the partner of a person whose role " +
                                                  std::string(f.roles == "auto" ? "the role classifier follows"
                                                                                : "is fixed (--roles " + f.roles + ")")
                           : f.reverse ? "actions to reaction"
                                       : "reactions to actor";
  std::cerr << "arflow: streaming " << what << " frames (" << o.generate.steps << " Euler steps, "
            << describe_sampling(o.generate) << ", context " << reactor.context() << " frames, crossfade "
            << reactor.fade() << " frames before each slide, " << f.format << "); end the input to stop\n";
  const bool f32 = f.format == "f32";
  FrameReader reader(f32);
  std::vector<double> latency_ms;
  int64_t number = 0, skipped = 0;
  torch::Tensor frame;
  std::string error;
  while (!interrupted() && reader.next(frame, error)) {
    ++number;
    if (error.empty()) {
      const auto t0 = std::chrono::steady_clock::now();
      try {
        auto out = reactor.push(frame);
        latency_ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
        write_frame(out, f32);
        continue;
      } catch (const UserError& e) {
        error = cli_message(e);
      }
    }
    ++skipped;
    std::cerr << "arflow: error: frame " << number << ": " << error << " (skipped)\n";
  }
  std::fprintf(stderr,
               "arflow: %lld frames in, %lld reactions out, %lld skipped%s; latency per frame p50 %.2f ms, p99 %.2f "
               "ms, max %.2f ms\n",
               (long long)number, (long long)latency_ms.size(), (long long)skipped, reactor.roles_summary().c_str(),
               percentile(latency_ms, 0.5), percentile(latency_ms, 0.99),
               latency_ms.empty() ? 0.0 : *std::max_element(latency_ms.begin(), latency_ms.end()));
  if (interrupted()) throw Interrupted();
}

}  // namespace

std::shared_ptr<StreamEngine> load_session_engine(const SessionFlags& f, StreamOptions& o) {
  o.generate = generate_options(f.sampling, f.reverse);
  o.generate.skeleton = load_skeleton(f.smplx);
  o.context = f.context;
  o.fade = f.fade;
  o.label = f.label;
  o.seed = f.seed;
  EngineOptions engine_options;
  engine_options.weights = parse_weight_format(f.sampling.weights);
  auto engine = StreamEngine::load(f.model, f.device, engine_options);
  fit_sampling_to_model(o.generate, f.sampling, engine->run().config, f.model);
  return engine;
}

void register_stream_commands(CLI::App& app, Commands& commands) {
  auto f = std::make_shared<StreamFlags>();
  auto* sub = app.add_subcommand("stream",
                                 "Real-time reactions: actor frames on stdin as they arrive, one reaction frame on "
                                 "stdout per frame, flushed at once");
  sub->footer(
      "Input: one frame per line (jsonl: 56x3 axis-angle numbers, nested [[x,y,z],...] or flat [x0,...,x167], the 56th "
      "row "
      "the root translation in metres) or raw float32 frames of 168 values (f32, this machine's byte order). Output: "
      "the "
      "partner's frame in the same format. A bad frame gets one 'arflow: error: frame N: ...' line on stderr and no "
      "output "
      "line; the stream goes on. End of input ends the stream; latency p50/p99 is printed on stderr.");
  sub->add_option("--model", f->model, "run folder written by arflow train (an online model)")->required();
  sub->add_option("--format", f->format, "frame format on stdin and stdout: jsonl or f32")
      ->check(CLI::IsMember({"jsonl", "f32"}));
  add_sampling_flags(sub, f->sampling);
  sub->add_option(
         "--context", f->context,
         "frames of history the engine keeps (0 = the training clip length); when full, the oldest half slides out")
      ->check(CLI::NonNegativeNumber);
  sub->add_option(
         "--fade", f->fade,
         "frames before each slide over which the output crossfades from the old context to the next one, so the "
         "partner does not jump (those frames run a second row through the same weight pass; at most context/2 - 1; "
         "0 = a hard slide)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  sub->add_option("--label", f->label, "action label (0-based) for label-conditioned models");
  sub->add_flag("--reverse", f->reverse, "the input is the reactor: generate the actor's frames");
  add_role_flags(sub, f->roles, f->role_classifier,
                 "auto = the role classifier decides live, from each frame's window, whether the person acts "
                 "(generate the reaction) or reacts (generate the action), and the partner crossfades over 10 frames "
                 "at each switch; forward / reverse fix the direction");
  add_device_flag(sub, f->device);
  add_seed_flag(sub, f->seed, "fixes the random numbers of --beta");
  add_smplx_flag(sub, f->smplx, "for the FK of guidance");
  commands.push_back({sub, [f] { run_stream(*f); }});
}

}  // namespace arflow::cli
