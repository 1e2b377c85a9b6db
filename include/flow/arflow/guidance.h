#pragma once
// Guidance of ARFlow's sampling toward physically plausible partners (paper Sec. 3.2, Alg. 1-2,
// Eq. 13-17, App. D.4): RE-GUID, the traditional gradient guidance it is compared with, and
// stochastic sampling. Each is a sampler StepHook (plus, for traditional guidance, a wrapper of G
// that differentiates through it), built for one generation call by make_guidance.
//
// Spaces: the sampler runs on normalised features; the loss gradient is taken in the raw feature
// space (6D rotations and metres, the space of the paper and of ReGenNet, which normalise
// nothing) and the step applied there: x_raw' = x_raw - lambda grad L(x_raw), which on normalised
// features is x' = x - lambda grad L / std.
#include <functional>
#include <string>

#include <torch/torch.h>

#include "arflow/pair_layout.h"
#include "arflow/sampler.h"
#include "arflow/skeleton.h"

namespace arflow {

enum class GuidanceKind { None, ReGuid, Traditional };

struct GuidanceOptions {
  GuidanceKind kind = GuidanceKind::None;
  double lambda_pene = 2;  // guidance strength (Eq. 13; Alg. 1 line 9)
  double zeta = 0.5;       // safe distance of L_pene, in units of kPenetrationUnit = 0.1 m (Eq. 10)
  // Ours: the safe distance where a forearm or hand of either person is involved (physics.h
  // penetration_loss), so that a hug's hands stay on the back; -1 = zeta, the paper's.
  double zeta_touch = 0;
  double w = 0.7;          // RE-GUID's weight of the predicted start x0_hat against the true x_0 (Eq. 14)
  double lambda_foot = 0;  // weight of the foot-slide loss in L_ref-guid = L_pene + lambda_foot L_foot (App. D.4)
  double beta = 0;         // stochastic sampling (Eq. 16-17) with any kind; 0 = deterministic
  // Ours (the paper leaves d_random undefined): the correlation of beta's noise from one frame to
  // the next, in [0,1]. 0 = a fresh direction every frame (white in time, which shakes the generated
  // person: docs/model.md); rho > 0 = an AR(1) process along time (correlate_in_time).
  double beta_correlation = 0;
  // The Gaussian source of beta's random direction: a CPU float tensor of standard normals shaped
  // like its argument, already correlated along time as beta_correlation asks. Unset: torch's
  // global generator, through correlate_in_time (the streaming engine gives each session its own
  // seeded generator and keeps each session's last frame of noise).
  NoiseSource noise;
  // Ours (issue #49): each step applies its share of a 5-step sampling's correction
  // (step_correction), so that 5, 10 and 100 steps push, pull and mix by one total. false: every
  // step applies lambda_pene, w and beta whole, as Alg. 2 does, and more steps compound them.
  bool scale_by_step = true;
  bool active() const { return kind != GuidanceKind::None || beta > 0; }
};

// The correction one step of size dt = |t_next - t| applies (ours; docs/physics.md, "Guidance at
// any step count"). Alg. 2 applies Eq. 13's push, Eq. 14's pull toward the true start and Eq. 16's
// random share whole at every step, so their total grows with the step count. Scaled, a step of
// s = dt / 0.2 (its share of one step of the paper's 5) pushes by lambda s (the pushes add),
// keeps w^s of the predicted start (the pulls multiply: after 1 / dt steps w^5, as after 5), and
// mixes by beta sqrt(s), at most 1 (independent random shares add in variance). At 5 steps s = 1:
// the paper's values. options.scale_by_step false: the values whole.
struct StepCorrection {
  double lambda_pene, w, beta;
};
StepCorrection step_correction(const GuidanceOptions& options, double dt);

// "none" | "re-guid" | "traditional"; UserError otherwise.
GuidanceKind parse_guidance(const std::string& name);
// "none", or e.g. "re-guid lambda_pene=2 zeta=0.5 w=0.7 lambda_foot=0 beta=0.001" (for tables).
std::string describe(const GuidanceOptions& options);
// UserError "<flag>: ..." for a negative lambda or zeta, or w, beta or beta_correlation outside [0, 1].
void check_guidance(const GuidanceOptions& options);

// The loss guidance descends: L_ref-guid = L_pene + lambda_foot L_foot of the generated person
// against the known one (physics.h), as a function of the generated person's raw features.
class GuidanceLoss {
 public:
  // known_raw: [B,T,336] raw features of the known person (same clip origin as the generated one).
  GuidanceLoss(const Skeleton& skeleton, const torch::Tensor& known_raw, double zeta, double lambda_foot,
               double zeta_touch = -1);
  // generated_raw: [B,T,336] -> scalar, differentiable through FK.
  torch::Tensor operator()(const torch::Tensor& generated_raw) const;
  // Its gradient d L / d generated_raw [B,T,336], computed (FK backward included) only on the
  // frames within reach of zeta (penetration_frames; all frames when lambda_foot > 0, whose term
  // couples neighbours): the others are exactly 0. Up to kMostFramesInLoops CPU frames without the
  // foot term (a stream step): by hand in loops (penetration_loss_gradient, feature_joints_vjp),
  // the same numbers as autograd's to float rounding.
  torch::Tensor gradient(const torch::Tensor& generated_raw) const;
  // joints of raw features [B,T,336] -> [B,T,55,3]
  torch::Tensor joints(const torch::Tensor& raw) const;

 private:
  Skeleton skeleton_;
  torch::Tensor known_joints_;  // [B,T,55,3]
  torch::Tensor floor_;         // [B,T,4] the known person's causal foot floor
  double zeta_, lambda_foot_, zeta_touch_;
};

// Eq. 13 (RE-GUID's guidance at the predicted endpoint), on normalised features x_hat [B,T,336]:
// the raw endpoint moves by -lambda grad L (no gradient through G: only through FK) -> [B,T,336].
torch::Tensor guided_endpoint(const torch::Tensor& x_hat, const GuidanceLoss& loss, const FeatureStats& stats,
                              double lambda);

// d_random of Eq. 16, which the paper leaves undefined: a Gaussian direction per frame, scaled to
// the length of d in that frame, so that beta is the share of the step that is random whatever
// the step's size. Drawn on the CPU from `noise` (GuidanceOptions::noise), or else from torch's
// global generator (seeded: --seed), then moved. d: [B,T,D] -> [B,T,D]
// rho: beta_correlation, applied to the global generator's draws (a given `noise` is already
// correlated).
torch::Tensor random_direction(const torch::Tensor& d, const NoiseSource& noise = nullptr, double rho = 0);

// beta's noise made smooth in time (ours): standard normals xi [B,T,D] -> e [B,T,D] with
// e_i = rho e_{i-1} + sqrt(1 - rho^2) xi_i, so every entry stays standard normal and the correlation
// of frames k apart is rho^k. e_0 = xi_0, or, given `previous` [B,1,D] (the last frame of an
// earlier call: a stream, one frame at a time), rho previous + sqrt(1 - rho^2) xi_0. rho = 0
// returns xi.
torch::Tensor correlate_in_time(const torch::Tensor& xi, double rho, const torch::Tensor& previous = {});

// Standard normals shaped like `like` [B,T,D], correlated along time with rho (correlate_in_time),
// on like's device and dtype: from `source` when set (a CPU float draw, already correlated: a
// stream session's own), else from torch's global generator. Eq. 16's d_random and the bridge's
// step noise both draw here.
torch::Tensor correlated_normal(const torch::Tensor& like, const NoiseSource& source, double rho);

// What a guided generation adds to the sampler.
struct GuidanceParts {
  StepHook hook;
  std::function<Predictor(const Predictor&)> wrap_predictor;  // traditional guidance only
};

// The hook (and wrapper) of one generation from the known endpoint x_start (normalised [B,T,336];
// x_0 forward, x_1 reverse), for a sampler with `sampler`'s prediction, direction and sigma_min:
//   re-guid: generated endpoint by Eq. 13, the known side's prediction by Eq. 14, then Eq. 12;
//   traditional: Eq. 12 (= Eq. 9), then x_next -= lambda grad_{x_t} L(generated endpoint of G(x_t))
//     through G (Alg. 1);
//   beta > 0 (either, or none): Eq. 16-17 instead of Eq. 12.
// Reverse generation swaps the roles: the generated endpoint is x0_hat, the known one x1_hat.
GuidanceParts make_guidance(const GuidanceOptions& options, const Skeleton& skeleton, const FeatureStats& stats,
                            const SamplerOptions& sampler, const torch::Tensor& x_start);

}  // namespace arflow
