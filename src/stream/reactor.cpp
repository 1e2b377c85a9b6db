#include <ATen/CPUGeneratorImpl.h>

#include "arflow/errors.h"
#include "arflow/guidance.h"
#include "arflow/pair_layout.h"
#include "arflow/stream.h"
#include "token_pass.h"

namespace arflow {

namespace {
// A copy of G's weights and buffers (the int8 engine rounds its own, not the caller's).
std::shared_ptr<ARFlowNetImpl> copy_of(const ARFlowNetImpl& net) {
  auto copy = std::make_shared<ARFlowNetImpl>(net.config);
  torch::NoGradGuard no_grad;
  auto to = copy->named_parameters(), to_buffers = copy->named_buffers();
  for (const auto& p : net.named_parameters()) to[p.key()].copy_(p.value());
  for (const auto& b : net.named_buffers()) to_buffers[b.key()].copy_(b.value());
  copy->to(net.positions.device());
  return copy;
}
}  // namespace

StreamEngine::StreamEngine(ARFlowRun run, const EngineOptions& options) : run_(std::move(run)), options_(options) {
  if (!run_.config.model.causal)
    fail("stream",
         "this model is offline (non-causal): streaming needs an online model (trained in the online setting)");
  if (options_.weights != WeightFormat::Fp32) {
    run_.net = copy_of(*run_.net);
    use_weight_format(*run_.net, options_.weights);
  }
  run_.net->eval();
  if (options_.fused && run_.device.is_cpu()) pass_ = std::make_shared<const TokenPass>(*run_.net, options_.weights);
}

std::shared_ptr<StreamEngine> StreamEngine::load(const std::string& dir, const std::string& device,
                                                 const EngineOptions& options) {
  return std::make_shared<StreamEngine>(load_arflow_run(dir, device), options);
}

Prediction StreamEngine::step(const torch::Tensor& x, const std::vector<std::vector<KVCache>*>& streams,
                              int64_t with_heads) const {
  if (pass_) return pass_->forward(x, streams, with_heads);
  auto p = run_.net->forward_streams(x, streams);
  if (with_heads >= 0)
    for (auto* head : {&p.x1_hat, &p.x0_hat, &p.v})
      if (head->defined()) *head = head->narrow(0, 0, with_heads);
  return p;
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
    fail_field("label", "this model is label-conditioned: give a label 0.." + std::to_string(classes - 1));
  sampler_ = sampler_options(c, g);
  if (options_.fade < 0)
    fail_field("fade", "must be 0 (a hard slide) or more frames, got " + std::to_string(options_.fade));
  check_smoothing(g.smoothing);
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
  noise_.clear();
  smoothed_ = torch::Tensor();
  foot_lock_ = FootLockState();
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

// Every step's caches with the token z alone (a clip's start), all steps in one pass, with room for
// a whole context.
void Reactor::start(const torch::Tensor& frame) {
  frame_ = frame;
  caches_.assign(sampler_.steps, {});
  const int N = sampler_.steps;
  std::vector<double> times;
  std::vector<std::vector<KVCache>*> streams;
  for (int n = 0; n < N; ++n) {
    times.push_back(step_times(n, sampler_).first);
    streams.push_back(&caches_[n]);
  }
  auto t = torch::tensor(times, torch::TensorOptions().dtype(torch::kFloat32)).to(engine_->run().device);
  auto l = labels();
  if (l.defined()) l = l.expand({N});
  // The clip frame is the given person's: x_0's forward, x_1's in reverse (embed_z).
  auto owners =
      torch::full({N}, sampler_.direction == Direction::Reverse ? 1 : 0, torch::TensorOptions().dtype(torch::kLong));
  engine_->net().start_streams(t, l, torch::empty({N, 0, kFeatureDim}, t.options()), streams, owners);
  for (auto& layers : caches_)
    for (auto& c : layers) c.reserve(context_ + 1);
}

void Reactor::start_next_context() {
  incoming_.assign(caches_.size(), {});
  for (size_t n = 0; n < caches_.size(); ++n)
    for (const auto& c : caches_[n]) incoming_[n].push_back(c.prefix(1, context_ + 1));  // z: position 0
}

void Reactor::slide() {
  if (incoming_.empty()) start_next_context();  // a context of 1 frame: the next one is z alone
  caches_ = std::move(incoming_);
  incoming_.clear();
  for (int64_t i = 0; i < drop(); ++i) tokens_.pop_front();
}

void Reactor::before_frame(const torch::Tensor& frame) {
  if (pushed_ == 0) return start(clip_frame_of(frame));
  if (context_frames() == context_) slide();
  if (incoming_.empty() && context_frames() >= drop()) start_next_context();
}

int64_t Reactor::pending() const {
  if (incoming_.empty()) return 0;
  return context_frames() - drop() - (incoming_[0][0].length() - 1);
}

bool Reactor::fading() const { return fade_ > 0 && !incoming_.empty() && context_frames() >= context_ - fade_; }

double Reactor::fade_weight() const {
  if (!fading()) return 0;
  return crossfade_weight(context_frames() - (context_ - fade_) + 1, fade_ + 1);
}

torch::Tensor Reactor::push(const torch::Tensor& frame) {
  if (frame.dim() != 2 || frame.size(0) != kNumRows || frame.size(1) != 3)
    fail("stream", "a frame is [56,3] axis-angle, got " + c10::str(frame.sizes()));
  return push_batch({this}, frame.unsqueeze(0))[0];
}

int64_t Reactor::cache_bytes() const {
  const auto& m = engine_->run().config.model;
  return int64_t(2) * sampler_.steps * m.layers * 2 * (context_ + 1) * m.d_model * int64_t(sizeof(float));
}

bool Reactor::batches_with(const Reactor& other) const {
  return this == &other ||
         (engine_ == other.engine_ && sampler_.steps == other.sampler_.steps &&
          sampler_.direction == other.sampler_.direction && sampler_.x0_from_head == other.sampler_.x0_from_head &&
          describe(options_.generate.guidance) == describe(other.options_.generate.guidance));
}

torch::Tensor Reactor::push_batch(const std::vector<Reactor*>& sessions, const torch::Tensor& frames_in) {
  const int64_t S = int64_t(sessions.size());
  if (S == 0) fail("stream", "push_batch needs at least one session");
  if (frames_in.dim() != 3 || frames_in.size(0) != S || frames_in.size(1) != kNumRows || frames_in.size(2) != 3)
    fail("stream",
         "push_batch takes [S,56,3] for S = " + std::to_string(S) + " sessions, got " + c10::str(frames_in.sizes()));
  if (!torch::isfinite(frames_in).all().item<bool>()) fail("stream", "a frame has a NaN or infinite value");
  Reactor& first = *sessions[0];
  for (int64_t s = 0; s < S; ++s)
    for (int64_t o = 0; o < s; ++o)
      if (sessions[s] == sessions[o])
        fail("stream", "push_batch lists session " + std::to_string(o) + " again as session " + std::to_string(s) +
                           ": a session takes one frame at a time");
  for (auto* r : sessions)
    if (!r->batches_with(first))
      fail("stream", "push_batch needs sessions of one engine with the same steps, direction and guidance");
  // LibTorch's inference mode: no autograd bookkeeping on a frame's many small ops (RE-GUID's
  // gradient of a few frames is by hand; its autograd path turns the mode off, guidance.cpp). The
  // sessions' caches and tokens are inference tensors; the partner returned is not.
  c10::InferenceMode inference;
  const ARFlowRun& run = first.engine_->run();
  auto frames = frames_in.to(run.device, torch::kFloat32).unsqueeze(1);  // [S,1,56,3]

  std::vector<torch::Tensor> clip_frames;
  for (int64_t s = 0; s < S; ++s) {
    sessions[s]->before_frame(frames[s]);
    clip_frames.push_back(sessions[s]->frame_);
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
  torch::Tensor x, held, partner;
  std::vector<torch::Tensor> smoothed;  // per session its output features [1,1,336]
  std::vector<FootLockState> locked;    // per session its foot lock after this frame
  std::vector<torch::Tensor> drawn;     // beta's and the bridge's noise of this frame [S,1,336], in draw order
  try {
    std::tie(x, held) = run_steps(sessions, x_start, drawn);  // [S,1,336], [S,N,336]
    const auto features = denormalise(x, run.stats);          // [S,1,336]
    for (int64_t s = 0; s < S; ++s) {  // each session continues its own smoothing (smooth_in_time)
      const Reactor& r = *sessions[s];
      smoothed.push_back(smooth_in_time(features.narrow(0, s, 1), r.options_.generate.smoothing, r.smoothed_));
    }
    // [S,1,56,3]; a non-finite reaction (a frame far outside what the model saw) is not kept:
    // its tokens would poison every later frame of the session.
    partner = features_to_person(torch::cat(smoothed).reshape({S, 1, kNumRows, 6}), clip_frame);
    for (int64_t s = 0; s < S; ++s) {  // each session holds its own feet (lock_feet), kept only if the frame is
      const Reactor& r = *sessions[s];
      locked.push_back(r.foot_lock_);
      if (r.options_.generate.foot_lock)
        partner[s].copy_(
            lock_feet(r.options_.generate.skeleton, partner.narrow(0, s, 1), frames.narrow(0, s, 1), locked.back())[0]);
    }
    if (!torch::isfinite(partner).all().item<bool>() || !torch::isfinite(held).all().item<bool>())
      fail("stream",
           "the reaction to this frame is not finite (a frame far outside what the model saw?); "
           "the session is as it was before it");
  } catch (...) {
    for (auto& [cache, n] : used) cache->used = n;
    throw;
  }
  for (int64_t s = 0; s < S; ++s) {
    sessions[s]->tokens_.push_back(held[s].clone());
    ++sessions[s]->pushed_;
    sessions[s]->noise_.clear();  // what the next frame's noise continues
    for (const auto& d : drawn) sessions[s]->noise_.push_back(d.narrow(0, s, 1));
    if (sessions[s]->options_.generate.smoothing > 0) sessions[s]->smoothed_ = smoothed[s].select(1, 0);  // [1,336]
    sessions[s]->foot_lock_ = locked[s];
  }
  c10::InferenceMode outside(false);
  return partner.squeeze(1).to(torch::kCPU, torch::kFloat32, false, true);  // a copy: a normal tensor
}

// The rows of one frame's passes of G. The advancing rows (those with a trajectory of their own)
// are the S sessions' frames against their current contexts, then the F fading sessions' frames
// against their next contexts: x [S+F,1,336] at each step. The extra rows run against a warm next
// context without a trajectory of their own: a session's pending held frames (their states at the
// step, from tokens_), then its frame in the current context's state.
struct Reactor::FrameRows {
  std::vector<int64_t> fading;  // sessions in a fade, in order
  struct Extra {
    int64_t session;
    int64_t held;  // index into tokens_ of a pending frame, or -1: this frame (in the current context's state)
  };
  std::vector<Extra> extra;

  explicit FrameRows(const std::vector<Reactor*>& sessions) {
    for (int64_t s = 0; s < int64_t(sessions.size()); ++s) {
      const Reactor& r = *sessions[s];
      if (r.incoming_.empty()) continue;
      if (r.fading() && r.pending() > 0)  // a fade starts frames after a slide, when nothing is pending
        fail("stream", "internal error: a fade with pending frames");
      for (int64_t i = r.context_frames() - r.pending(); i < r.context_frames(); ++i) extra.push_back({s, i});
      if (r.fading())
        fading.push_back(s);
      else
        extra.push_back({s, -1});
    }
  }

  // Step n's input of G for every row, with each row's caches: x [S+F,1,336] -> [S+F+extra,1,336].
  torch::Tensor inputs(const std::vector<Reactor*>& sessions, int n, const torch::Tensor& x,
                       std::vector<std::vector<KVCache>*>& streams) const {
    const int64_t S = int64_t(sessions.size());
    streams.clear();
    for (int64_t s = 0; s < S; ++s) streams.push_back(&sessions[s]->caches_[n]);
    for (auto s : fading) streams.push_back(&sessions[s]->incoming_[n]);
    if (extra.empty()) return x;
    std::vector<torch::Tensor> rows = {x};
    for (const auto& e : extra) {
      const Reactor& r = *sessions[e.session];
      rows.push_back(e.held < 0 ? x.narrow(0, e.session, 1) : r.tokens_[e.held].narrow(0, n, 1).unsqueeze(0));
      streams.push_back(&sessions[e.session]->incoming_[n]);
    }
    return torch::cat(rows);  // extra rows after the advancing ones; each stream's rows stay in order
  }
};

std::pair<torch::Tensor, torch::Tensor> Reactor::run_steps(const std::vector<Reactor*>& sessions,
                                                           const torch::Tensor& x_start,
                                                           std::vector<torch::Tensor>& drawn) {
  Reactor& first = *sessions[0];
  const ARFlowRun& run = first.engine_->run();
  const int64_t S = int64_t(sessions.size());
  const FrameRows frame_rows(sessions);
  const bool any_fade = !frame_rows.fading.empty();
  const auto fading = torch::tensor(frame_rows.fading, torch::kLong).to(x_start.device());
  auto both = [&](const torch::Tensor& per_session) {  // [S,...] -> [S+F,...]: the fading sessions' rows again
    return any_fade ? torch::cat({per_session, per_session.index_select(0, fading)}) : per_session;
  };
  SamplerOptions o = first.sampler_;
  GuidanceOptions guidance = first.options_.generate.guidance;
  // beta's and the bridge's draws, in the order a frame makes them: each continues its own draw of
  // the session's last frame (noise_), so that both stay correlated from frame to frame.
  auto session_noise = [&](double rho) {
    return [&, rho](const torch::Tensor& like) {
      std::vector<torch::Tensor> per_session;  // each session draws its own row
      auto row_sizes = like.sizes().vec();
      row_sizes[0] = 1;
      const size_t draw = drawn.size();
      for (auto* r : sessions) {
        const auto previous = draw < r->noise_.size() ? r->noise_[draw] : torch::Tensor();
        per_session.push_back(
            correlate_in_time(torch::randn(row_sizes, r->generator_, torch::kFloat32), rho, previous));
      }
      drawn.push_back(torch::cat(per_session));
      return both(drawn.back());
    };
  };
  guidance.noise = session_noise(guidance.beta_correlation);
  o.bridge_noise = session_noise(o.bridge_correlation);
  const auto x_starts = both(x_start);  // [S+F,1,336]
  if (guidance.active())
    o.hook = make_guidance(guidance, first.options_.generate.skeleton, run.stats, o, x_starts).hook;

  std::vector<std::vector<KVCache>*> streams;
  std::vector<torch::Tensor> states;  // x at each step [S+F,1,336]
  auto x = x_starts;
  const int64_t advancing = x.size(0);
  for (int n = 0; n < o.steps; ++n) {
    // the extra rows only extend their caches
    auto p = first.engine_->step(frame_rows.inputs(sessions, n, x, streams), streams, advancing);
    StepState st;
    st.step = n;
    std::tie(st.t, st.t_next) = step_times(n, o);
    st.x_t = x;
    st.x_start = x_starts;
    states.push_back(x);
    x = advance(p, st, o);
  }
  auto held = torch::stack(states, 1).squeeze(2);  // [S+F,N,336]
  if (!any_fade) return {x, held};
  std::vector<double> weights;
  for (auto s : frame_rows.fading) weights.push_back(sessions[s]->fade_weight());
  const auto w = torch::tensor(weights, x.options()).view({-1, 1, 1});
  auto out = x.narrow(0, 0, S).clone();
  auto next = x.narrow(0, S, int64_t(weights.size()));
  out.index_copy_(0, fading, (1 - w) * out.index_select(0, fading) + w * next);
  auto held_s = held.narrow(0, 0, S).clone();
  held_s.index_copy_(0, fading, held.narrow(0, S, int64_t(weights.size())));  // the states the next contexts hold
  return {out, held_s};
}

}  // namespace arflow
