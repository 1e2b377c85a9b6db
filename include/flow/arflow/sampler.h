#pragma once
// The one sampler of ARFlow (paper Eq. 8/9, 12, Alg. 1-2), for both directions and both
// parameterisations, with a hook between G's prediction and the interpolation to the next time:
// that is where RE-GUID moves x1_hat (Eq. 13) and reprojects x0_hat (Eq. 14), where stochastic
// sampling perturbs them (Eq. 16-17), and where any other guidance edits a step.
//
// "N steps" means N evaluations of G on the N+1 grid points t_0 = 0 < t_1 < ... < t_N = 1 (the
// paper's Alg. 1-2 loop is written for n = 1..N-1 over N grid points; we read N as the number of
// network evaluations because the paper's Tab. 3 latencies scale with it: docs/model.md).
#include <functional>

#include <torch/torch.h>

#include "arflow/flow.h"

namespace arflow {

enum class Direction { Forward, Reverse };  // x_0 (actor) -> x_1 (reactor), or back

// One step as the hook sees it. The hook may replace x1_hat and x0_hat; the sampler then moves to
// t_next on the straight path through them (Eq. 12): x_next = t_next x1_hat + (1-(1-s) t_next) x0_hat.
struct StepState {
  int step = 0;              // n = 0 .. N-1
  double t = 0, t_next = 0;  // grid times (Reverse: t > t_next)
  torch::Tensor x_t;         // [B,T,D] the state at t
  torch::Tensor x_start;     // [B,T,D] the known endpoint the run started from (x_0, or x_1 reversed)
  torch::Tensor x1_hat;      // [B,T,D] predicted reaction endpoint
  torch::Tensor x0_hat;      // [B,T,D] predicted action endpoint
  // Left undefined, the sampler moves by Eq. 12 through x1_hat and x0_hat; a hook that sets it
  // (stochastic sampling, Eq. 17; traditional guidance, Alg. 1) chooses the next state itself.
  torch::Tensor x_next;  // [B,T,D]
};
// Runs with gradients enabled (the sampler itself runs without): a hook can differentiate a loss
// of x1_hat through FK, never through G (G's prediction is computed outside the hook).
using StepHook = std::function<void(StepState&)>;

// A Gaussian source: a CPU float tensor of standard normals shaped like its argument, already
// correlated along time as its user asks (a stream session's own generator and last frame).
using NoiseSource = std::function<torch::Tensor(const torch::Tensor& like)>;

struct SamplerOptions {
  int steps = 5;
  PredictionType prediction = PredictionType::X1;
  Direction direction = Direction::Forward;
  double sigma_min = 1e-4;
  // Forward x1-prediction: x0_hat from Eq. 11 (the paper's, default) or from G's x0 head.
  bool x0_from_head = false;
  StepHook hook;  // optional
  // The bridge path (ours, flow.h bridge_interpolate: the run's bridge_noise and bridge_correlation):
  // each step adds bridge_step_std times standard normals correlated along time; 0: the paper's
  // straight path. The noise: a CPU float tensor shaped like its argument, already correlated
  // (the streaming engine's per-session draw); unset, torch's global generator through
  // correlate_in_time.
  double bridge = 0, bridge_correlation = 0;
  NoiseSource bridge_noise;
};

// The two endpoints implied by G's prediction at (x_t, t), [B,T,D] each:
//   x1-prediction forward: x1_hat, and x0_hat by Eq. 11 (or the x0 head);
//   x1-prediction reverse: the x0 head, and x1_hat by the mirror of Eq. 11 (t > 0);
//   v-prediction: x1_hat by Eq. 23, x0_hat = x_t - t v.
std::pair<torch::Tensor, torch::Tensor> predicted_endpoints(const Prediction& p, const torch::Tensor& x_t,
                                                            const torch::Tensor& t, const SamplerOptions& o);

// Step n's grid times (t, t_next): t_n, t_{n+1} forward; t_{N-n}, t_{N-n-1} reverse.
std::pair<double, double> step_times(int n, const SamplerOptions& o);

// One step from G's prediction p at s.x_t, s (step, t, t_next, x_t, x_start) filled by the caller:
// sets s.x1_hat and s.x0_hat, runs the hook (with gradients enabled) and returns the next state
// [B,T,D] (the hook's x_next, or Eq. 12), plus the bridge's posterior noise where the run has a
// bridge. The offline sampler and the streaming engine share it.
torch::Tensor advance(const Prediction& p, StepState& s, const SamplerOptions& o);

// The bridge's share of a step (bridge_step_std x correlated standard normals) shaped like `like`
// [B,T,D], zeros where the run has no bridge or the step ends on the generated endpoint.
torch::Tensor bridge_noise(const torch::Tensor& like, const StepState& s, const SamplerOptions& o);

// Generation from the known endpoint x_start: [B,T,D] (x_0 forward, x_1 reverse) with N Euler
// steps in reprojection form (Eq. 12, which equals Eq. 9 for x1- and Eq. 8 for v-prediction).
// Returns the other endpoint [B,T,D]. No gradient reaches G.
torch::Tensor sample(const Predictor& G, const torch::Tensor& x_start, const SamplerOptions& options);

}  // namespace arflow
