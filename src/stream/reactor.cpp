#include <ATen/CPUGeneratorImpl.h>

#include "arflow/errors.h"
#include "arflow/guidance.h"
#include "arflow/pair_layout.h"
#include "arflow/stream.h"

namespace arflow {

StreamEngine::StreamEngine(ARFlowRun run) : run_(std::move(run)) {
  if (!run_.config.model.causal)
    fail("stream", "this model is offline (non-causal): streaming needs an online model (train --setting online)");
  run_.net->eval();
}

std::shared_ptr<StreamEngine> StreamEngine::load(const std::string& dir, const std::string& device) {
  return std::make_shared<StreamEngine>(load_arflow_run(dir, device));
}

Reactor::Reactor(std::shared_ptr<const StreamEngine> engine, const StreamOptions& options)
    : engine_(std::move(engine)), options_(options) {
  const auto& g = options_.generate;
  check_guidance(g.guidance);
  if (g.guidance.kind == GuidanceKind::Traditional)
    fail_field(
        "guidance",
        "traditional guidance differentiates G over the whole clip, which a stream does not have: use re-guid or none");
  if (g.guidance.lambda_foot > 0)
    fail_field("lambda_foot",
               "the foot-slide term couples each frame to the next, which has not arrived when streaming: use 0");
  const Config& c = engine_->run().config;
  context_ = options_.context > 0 ? options_.context : c.train.clip_frames;
  if (options_.context < 0 || context_ > c.model.max_frames)
    fail_field("context", "must be 1.." + std::to_string(c.model.max_frames) +
                              " frames (the model's max_frames), got " + std::to_string(options_.context));
  const int classes = c.model.num_classes;
  if (classes > 0 && (options_.label < 0 || options_.label >= classes))
    fail_field("label", "this model is label-conditioned: give --label 0.." + std::to_string(classes - 1));
  sampler_.steps = g.steps;
  sampler_.prediction = c.model.predict_v ? PredictionType::V : PredictionType::X1;
  sampler_.direction = g.reverse ? Direction::Reverse : Direction::Forward;
  sampler_.sigma_min = c.sigma_min;
  sampler_.x0_from_head = g.x0_from_head;
  if (options_.fade < 0)
    fail_field("fade", "must be 0 (a hard slide) or more frames, got " + std::to_string(options_.fade));
  fade_ = std::min<int64_t>(options_.fade, drop() - 1);  // so that after a slide the next fade starts on a later frame
  reset();
}

void Reactor::reset() {
  pushed_ = 0;
  tokens_.clear();
  caches_.assign(sampler_.steps, {});
  incoming_.clear();
  frame_ = torch::Tensor();
  generator_ = at::make_generator<at::CPUGeneratorImpl>(options_.seed);
  beta_noise_.clear();
}

torch::Tensor Reactor::labels() const {
  if (engine_->run().config.model.num_classes == 0) return {};
  return torch::full({1}, options_.label, torch::TensorOptions().dtype(torch::kLong).device(engine_->run().device));
}

double crossfade_weight(int64_t k, int64_t n) {
  const double u = double(k) / double(n);
  return u * u * (3 - 2 * u);  // smoothstep: 0 and 1 with zero slope at both ends
}

int64_t Reactor::drop() const { return std::max<int64_t>(context_ / 2, 1); }

// Every step's caches from z and the states at that step of the held frames from `first` on, all
// steps in one pass.
void Reactor::encode(std::vector<std::vector<KVCache>>& caches, int64_t first) {
  caches.assign(sampler_.steps, {});
  const auto dev = engine_->run().device;
  const int N = sampler_.steps;
  std::vector<double> times;
  std::vector<std::vector<KVCache>*> streams;
  for (int n = 0; n < N; ++n) {
    times.push_back(step_times(n, sampler_).first);
    streams.push_back(&caches[n]);
  }
  auto t = torch::tensor(times, torch::TensorOptions().dtype(torch::kFloat32)).to(dev);
  auto l = labels();
  if (l.defined()) l = l.expand({N});
  torch::Tensor x = torch::empty({N, 0, kFeatureDim}, t.options());
  if (first < int64_t(tokens_.size()))
    x = torch::stack(std::vector<torch::Tensor>(tokens_.begin() + first, tokens_.end()), 1);  // [N,held-first,336]
  engine_->net().start_streams(t, l, x, streams);
}

void Reactor::start(const torch::Tensor& frame) {
  frame_ = frame;
  encode(caches_, 0);
}

void Reactor::slide() {
  if (fade_ > 0) {  // the next context was started fade_ frames ago (begin_fade)
    caches_ = std::move(incoming_);
    incoming_.clear();
  } else {
    encode(caches_, drop());
  }
  for (int64_t i = 0; i < drop(); ++i) tokens_.pop_front();
}

void Reactor::begin_fade() { encode(incoming_, drop()); }

void Reactor::before_frame(const torch::Tensor& frame) {
  if (pushed_ == 0) return start(clip_frame_of(frame));
  if (context_frames() == context_) slide();
  if (fade_ > 0 && context_frames() == context_ - fade_) begin_fade();
}

double Reactor::fade_weight() const {
  if (incoming_.empty()) return 0;
  return crossfade_weight(context_frames() - (context_ - fade_) + 1, fade_ + 1);
}

torch::Tensor Reactor::push(const torch::Tensor& frame) {
  if (frame.dim() != 2 || frame.size(0) != kNumRows || frame.size(1) != 3)
    fail("stream", "a frame is [56,3] axis-angle, got " + c10::str(frame.sizes()));
  return push_batch({this}, frame.unsqueeze(0))[0];
}

torch::Tensor Reactor::push_batch(const std::vector<Reactor*>& sessions, const torch::Tensor& frames_in) {
  const int64_t S = int64_t(sessions.size());
  if (S == 0) fail("stream", "push_batch needs at least one session");
  if (frames_in.dim() != 3 || frames_in.size(0) != S || frames_in.size(1) != kNumRows || frames_in.size(2) != 3)
    fail("stream",
         "push_batch takes [S,56,3] for S = " + std::to_string(S) + " sessions, got " + c10::str(frames_in.sizes()));
  if (!torch::isfinite(frames_in).all().item<bool>()) fail("stream", "a frame has a NaN or infinite value");
  Reactor& first = *sessions[0];
  if (S > 1) {  // one session is always compatible with itself
    const std::string how = describe(first.options_.generate.guidance);
    for (auto* r : sessions)
      if (r->engine_ != first.engine_ || r->sampler_.steps != first.sampler_.steps ||
          r->sampler_.direction != first.sampler_.direction ||
          r->sampler_.x0_from_head != first.sampler_.x0_from_head || describe(r->options_.generate.guidance) != how)
        fail("stream", "push_batch needs sessions of one engine with the same steps, direction and guidance");
  }
  torch::NoGradGuard no_grad;
  const ARFlowRun& run = first.engine_->run();
  auto frames = frames_in.to(run.device, torch::kFloat32).unsqueeze(1);  // [S,1,56,3]

  std::vector<torch::Tensor> clip_frames;
  std::vector<int64_t> fading;  // the sessions whose next context runs beside the current one
  for (int64_t s = 0; s < S; ++s) {
    Reactor& r = *sessions[s];
    r.before_frame(frames[s]);
    clip_frames.push_back(r.frame_);
    if (!r.incoming_.empty()) fading.push_back(s);
  }
  auto clip_frame = torch::stack(clip_frames);  // [S,4]
  auto x_start =
      normalise(person_to_features(frames, clip_frame).reshape({S, 1, kFeatureDim}), run.stats);  // [S,1,336]
  // A failed pass leaves no token of this frame in any cache (the frame is not held either).
  std::vector<std::pair<KVCache*, int64_t>> used;
  for (auto* r : sessions)
    for (auto* contexts : {&r->caches_, &r->incoming_})
      for (auto& layers : *contexts)
        for (auto& c : layers) used.emplace_back(&c, c.used);
  torch::Tensor x, held;
  std::vector<torch::Tensor> drawn;  // beta's noise of this frame [S,1,336] per step, drawn once for both passes
  try {
    std::tie(x, held) = run_steps(sessions, x_start, false, drawn);  // [S,1,336], [S,N,336]
    if (!fading.empty()) {  // the crossfade from the current context's output to the next one's
      const auto rows = torch::tensor(fading, torch::kLong);
      std::vector<Reactor*> subset;
      std::vector<double> weights;
      for (auto s : fading) {
        subset.push_back(sessions[s]);
        weights.push_back(sessions[s]->fade_weight());
      }
      const auto on_device = rows.to(x.device());
      auto [x_next, held_next] = run_steps(subset, x_start.index_select(0, on_device), true, drawn, rows);
      const auto w = torch::tensor(weights, x.options()).view({-1, 1, 1});
      x.index_copy_(0, on_device, (1 - w) * x.index_select(0, on_device) + w * x_next);
      held.index_copy_(0, on_device, held_next);  // the states the next context's caches hold
    }
  } catch (...) {
    for (auto& [cache, n] : used) cache->used = n;
    throw;
  }
  for (int64_t s = 0; s < S; ++s) {
    sessions[s]->tokens_.push_back(held[s].clone());
    ++sessions[s]->pushed_;
    sessions[s]->beta_noise_.clear();  // what the next frame's noise continues
    for (const auto& d : drawn) sessions[s]->beta_noise_.push_back(d.narrow(0, s, 1));
  }
  auto partner = features_to_person(denormalise(x, run.stats).reshape({S, 1, kNumRows, 6}), clip_frame);  // [S,1,56,3]
  return partner.squeeze(1).cpu();
}

std::pair<torch::Tensor, torch::Tensor> Reactor::run_steps(const std::vector<Reactor*>& sessions,
                                                           const torch::Tensor& x_start, bool incoming,
                                                           std::vector<torch::Tensor>& drawn,
                                                           const torch::Tensor& rows) {
  Reactor& first = *sessions[0];
  const ARFlowRun& run = first.engine_->run();
  SamplerOptions o = first.sampler_;
  GuidanceOptions guidance = first.options_.generate.guidance;
  size_t replayed = 0;
  guidance.noise = [&](const torch::Tensor& like) {
    if (rows.defined()) {  // the second pass: the first pass's draws, its rows of these sessions
      if (replayed >= drawn.size())
        fail("stream", "internal error: the crossfade's pass drew more noise than the first");
      return drawn[replayed++].index_select(0, rows);
    }
    std::vector<torch::Tensor> per_session;  // each session draws its own rows
    auto row_sizes = like.sizes().vec();
    row_sizes[0] = 1;
    const size_t draw = drawn.size();
    for (auto* r : sessions) {
      const auto previous = draw < r->beta_noise_.size() ? r->beta_noise_[draw] : torch::Tensor();
      per_session.push_back(correlate_in_time(torch::randn(row_sizes, r->generator_, torch::kFloat32),
                                              guidance.beta_correlation, previous));
    }
    drawn.push_back(torch::cat(per_session));
    return drawn.back();
  };
  if (guidance.active()) o.hook = make_guidance(guidance, first.options_.generate.skeleton, run.stats, o, x_start).hook;

  std::vector<std::vector<KVCache>*> streams(sessions.size());
  std::vector<torch::Tensor> states;  // x at each step [S,1,336]
  auto x = x_start;
  for (int n = 0; n < o.steps; ++n) {
    for (size_t s = 0; s < sessions.size(); ++s)
      streams[s] = &(incoming ? sessions[s]->incoming_ : sessions[s]->caches_)[n];
    StepState st;
    st.step = n;
    std::tie(st.t, st.t_next) = step_times(n, o);
    st.x_t = x;
    st.x_start = x_start;
    states.push_back(x);
    x = advance(first.engine_->net().forward_streams(x, streams), st, o);
  }
  return {x, torch::stack(states, 1).squeeze(2)};
}

}  // namespace arflow
