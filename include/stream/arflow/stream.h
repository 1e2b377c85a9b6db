#pragma once
// The real-time reaction engine: actor frames come one at a time, and each gets its reaction frame
// at once, without the future. Contract (docs/streaming.md says why and how it is measured):
// - exact: up to the first slide of the context (with a fade: its first crossfade frame) the
//   output equals offline sampling of the same clip (tests: 1e-4), unguided and with RE-GUID;
// - bounded: a session keeps at most `context` frames; when full, the oldest half slides out. The
//   next context (the frames that stay) is kept warm beside the current one from the moment its
//   first frame arrives, a token per frame in the same weight pass, so a slide costs no extra
//   frame time; the output crossfades into it over `fade` frames so the partner does not jump;
// - threads: one StreamEngine (read-only weights) serves sessions on several threads at once; a
//   Reactor is used by one thread at a time (push_batch: by the calling thread).
#include <cstdint>
#include <deque>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <torch/torch.h>

#include "arflow/foot_lock.h"
#include "arflow/generate.h"
#include "arflow/model.h"

namespace arflow {

class TokenPass;  // the fused one-token pass (src/model/token_pass.h)

struct StreamOptions {
  // steps, reverse (given the reaction, generate the action), x0_from_head, skeleton and guidance:
  // none or re-guid, with or without beta. Traditional guidance (it differentiates G over the
  // whole clip) and the foot-slide term (it couples frame h to frame h+1, which has not arrived)
  // are refused.
  GenerateOptions generate;
  int64_t context = 0;  // frames a session keeps (>= 1); 0 = the run's training clip length
  int label = -1;       // action label for label-conditioned models
  uint64_t seed = 0;    // the session's own generator for beta
  int64_t fade = 10;    // frames of crossfade into the next context before a slide (0: none; at most context/2 - 1)
};

// The crossfade weight of frame k of n - 1 mixed frames: smoothstep(k / n), from 0 to 1 with zero
// slope at both ends (the slide's crossfade here, the role switch's in roles.h).
double crossfade_weight(int64_t k, int64_t n);

// How an engine runs G on the new token of each frame.
struct EngineOptions {
  WeightFormat weights = WeightFormat::Fp32;  // int8: the engine's own copy of G, rounded (model.h)
  // The fused one-token pass (CPU; docs/streaming.md); false: LibTorch ops (forward_streams), the
  // reference the fused pass is tested and timed against.
  bool fused = true;
};

// One loaded model, shared by sessions.
class StreamEngine {
 public:
  explicit StreamEngine(ARFlowRun run, const EngineOptions& options = {});
  static std::shared_ptr<StreamEngine> load(const std::string& dir, const std::string& device = "cpu",
                                            const EngineOptions& options = {});
  const ARFlowRun& run() const { return run_; }
  ARFlowNetImpl& net() const { return *run_.net; }
  const EngineOptions& options() const { return options_; }
  // G on one new token per row: x [R,1,336], streams[r] row r's per-layer caches (rows of one
  // stream in order, as forward_streams) -> the heads of the first `with_heads` rows
  // [with_heads,1,336] (-1: all R); the later rows only extend their caches (the fused pass skips
  // what of their last layer and heads nobody reads).
  Prediction step(const torch::Tensor& x, const std::vector<std::vector<KVCache>*>& streams,
                  int64_t with_heads = -1) const;

 private:
  ARFlowRun run_;
  EngineOptions options_;
  std::shared_ptr<const TokenPass> pass_;  // the fused pass, or null
};

class Reactor {
 public:
  // UserError naming the field (errors.h) for options streaming cannot honour; "stream: ..." for an offline model.
  Reactor(std::shared_ptr<const StreamEngine> engine, const StreamOptions& options);
  // frame: [56,3] axis-angle of the known person (the actor; with reverse, the reactor), world
  // coordinates -> [56,3] the partner's frame, CPU float32. UserError for a wrong shape or a
  // non-finite value (the session is unchanged then).
  torch::Tensor push(const torch::Tensor& frame);
  // One frame for each session at once (linear layers on all of them together): frames [S,56,3]
  // -> [S,56,3]. The sessions share one engine and the same steps, direction and guidance, and
  // each is listed once. A reaction that comes out non-finite is an error ("stream: ...") and
  // keeps no token of the frame in any session.
  static torch::Tensor push_batch(const std::vector<Reactor*>& sessions, const torch::Tensor& frames);
  // Whether push_batch takes this session and `other` together: one engine, the same steps,
  // direction and guidance (contexts, fades, seeds and frame counts may differ).
  bool batches_with(const Reactor& other) const;
  // Forgets every frame (the next push starts a new clip, in a new clip frame) and reseeds.
  void reset();
  int64_t frames() const { return pushed_; }                          // pushed since the start / reset
  int64_t context_frames() const { return int64_t(tokens_.size()); }  // held in the caches now
  int64_t context() const { return context_; }
  int64_t fade() const { return fade_; }  // options().fade, at most context/2 - 1
  const StreamOptions& options() const { return options_; }
  // The bytes its key/value caches reach once the context is full and the next one is warm beside
  // it: 2 contexts x steps x layers x 2 (keys, values) x (context + 1 tokens) x d_model floats.
  int64_t cache_bytes() const;

 private:
  struct FrameRows;
  void before_frame(const torch::Tensor& frame);  // frame [1,56,3]: start, slide, start the next context
  void start(const torch::Tensor& frame);         // frame: [4], the clip frame (pair_layout.h)
  void start_next_context();                      // z's keys and values of every step, copied
  void slide();
  bool fading() const;         // the next context runs its own pass and the output crossfades into it
  double fade_weight() const;  // the next context's share of this frame's output (0 outside a fade)
  int64_t drop() const;        // frames a slide drops: context/2
  int64_t pending() const;     // held frames the next context has not seen yet (0, or 1 after an odd slide)
  // The N Euler steps of one frame for `sessions`: x_start [S,1,336] -> the output x [S,1,336]
  // (crossfaded where fading) and each session's state at each step [S,N,336], the token its
  // caches now hold. Each step is one pass of G over every row: each session's frame against its
  // current context, and where a next context is warm, the frame (its own trajectory in a fade;
  // else the current context's state) and any pending held frames against that one. beta's and the
  // bridge's noise: each session draws its own rows at every draw, continuing its noise_
  // (correlate_in_time); the draws [S,1,336] are appended to `drawn` in the order made; a fade's
  // second trajectory sees the same.
  static std::pair<torch::Tensor, torch::Tensor> run_steps(const std::vector<Reactor*>& sessions,
                                                           const torch::Tensor& x_start,
                                                           std::vector<torch::Tensor>& drawn);
  torch::Tensor labels() const;  // [1] or undefined

  std::shared_ptr<const StreamEngine> engine_;
  StreamOptions options_;
  SamplerOptions sampler_;
  int64_t context_ = 0, pushed_ = 0, fade_ = 0;
  torch::Tensor frame_;                         // [4] the clip frame of the first frame pushed
  std::vector<std::vector<KVCache>> caches_;    // [step][layer]
  std::vector<std::vector<KVCache>> incoming_;  // [step][layer] the next context once warm, else empty
  std::deque<torch::Tensor> tokens_;            // per held frame: its state at every step [N,336]
  at::Generator generator_;
  std::vector<torch::Tensor> noise_;  // the last frame's draws of beta and the bridge [1,1,336], in draw order
  torch::Tensor smoothed_;            // [1,336] the last output frame's features (smoothing), or undefined
  FootLockState foot_lock_;           // the foot lock's (foot_lock.h), empty before the first frame
};

// The frame formats of `arflow stream`. A JSON frame is 56x3 numbers, nested [[x,y,z],...] or flat
// [x0,...,x167]; UserError (what is wrong, not where) for anything else, NaN/Inf included.
torch::Tensor parse_json_frame(const std::string& line);  // -> [56,3]
std::string json_frame(const torch::Tensor& frame);       // [56,3] -> "[[x,y,z],...]" (nested)
// 168 float32 values (little-endian on this machine's order) -> [56,3]; UserError if not finite.
torch::Tensor f32_frame(const float* values);

}  // namespace arflow
