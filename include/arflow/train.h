#pragma once
// Training ARFlow: losses (Eq. 5, 6), the trainer with atomic checkpoints and exact resume, and
// loading a trained run for sampling.
#include <string>

#include <torch/torch.h>

#include "arflow/config.h"
#include "arflow/dataset.h"
#include "arflow/model.h"
#include "arflow/skeleton.h"

namespace arflow {

// Features <-> normalised features: x: [...,336]; stats mean/std: [336].
torch::Tensor normalise(const torch::Tensor& x, const FeatureStats& s);
torch::Tensor denormalise(const torch::Tensor& x, const FeatureStats& s);

// Eq. 5: mean over real frames (mask [B,T]) and features of |target - prediction|^2. [B,T,D] each.
torch::Tensor flow_matching_loss(const torch::Tensor& prediction, const torch::Tensor& target, const torch::Tensor& mask);

// Eq. 6: (1/H) sum_h ( |theta(x1,x0) - theta(x1_hat,x0)|^2 + |q(x1,x0) - q(x1_hat,x0)|^2
//                      + |gamma(x1,x0) - gamma(x1_hat,x0)|^2 ), averaged over the batch, where
// theta = reactor joints (FK) relative to the actor's pelvis, q = actor root rotation^T reactor root
// rotation, gamma = reactor translation - actor translation; each squared norm is taken as a mean
// over its elements (our normalisation, as ReGenNet's masked L2). Inputs are raw (denormalised) features
// [B,T,336]; mask [B,T]. Differentiable w.r.t. x1_hat.
torch::Tensor interaction_loss(const Skeleton& skeleton, const torch::Tensor& x_0, const torch::Tensor& x_1,
                               const torch::Tensor& x1_hat, const torch::Tensor& mask);

struct TrainOptions {
  std::string data;          // training .h5
  std::string out;           // run folder
  Config config;
  bool resume = false;
  std::string device = "cpu";
  uint64_t seed = 0;
  bool skip_nonfinite = false;
  bool skip_bad = false;     // skip corrupt sequences of the dataset with a warning
  std::string smplx;         // optional SMPLX_NEUTRAL.npz for the FK of L_inter
};

// Trains to config.train.steps. RUN/config.json, RUN/model.pt (atomically replaced every save_every
// steps and at the end), RUN/log.jsonl (one record every log_every steps), RUN/loss.html (chart).
void train(const TrainOptions& options);

// A trained run ready to sample: the EMA weights when the run has them, in eval mode.
struct Run {
  Config config;
  ARFlowNet net{nullptr};
  FeatureStats stats;
  int64_t step = 0;
  torch::Device device = torch::kCPU;
  // Predictor on normalised features; labels [B] (or undefined) for label-conditioned models.
  Predictor predictor(const torch::Tensor& labels = {}) const;
};
// UserError "<dir>/model.pt: ..." for a missing/corrupt checkpoint or a config mismatch.
Run load_run(const std::string& dir, const std::string& device = "cpu");

torch::Device parse_device(const std::string& device);

}  // namespace arflow

namespace arflow {
// Generates the partner of a known person with a trained run (x1-form Euler sampling, Eq. 9; v-form
// Eq. 8; reverse: from the reaction back to the action).
//   person: [T,56,3] axis-angle (the actor; with reverse, the reactor)
//   origin: [3] the actor's first-frame root translation (the feature offset the model was trained
//           with; for reverse from a lone reactor, pass the reactor's first-frame translation)
// Returns [K,T,56,3] axis-angle of the generated partner. Batched over the K samples.
torch::Tensor generate_partner(const Run& run, const torch::Tensor& person, const torch::Tensor& origin, int count,
                               int steps, bool reverse, int label = -1);
}  // namespace arflow
