#pragma once
// Training: ARFlow's losses (Eq. 5, 6), the one training loop every method runs (warm-up, gradient
// clipping, non-finite handling, EMA, logging, atomic checkpoints, Ctrl-C, exact resume), and the
// methods it trains (ARFlow now; the diffusion baseline and the ST-GCN recognizer next).
// Only src/train and the CLI's train command include this header; using a trained model is
// generate.h, reading a run is checkpoint.h.
#include <memory>
#include <string>
#include <vector>

#include <torch/torch.h>

#include "arflow/config.h"
#include "arflow/distributed.h"
#include "arflow/loader.h"
#include "arflow/skeleton.h"

namespace arflow {

// Eq. 5: mean over real frames (mask [B,T]) and features of |target - prediction|^2. [B,T,D] each.
torch::Tensor flow_matching_loss(const torch::Tensor& prediction, const torch::Tensor& target,
                                 const torch::Tensor& mask);

// The three terms of L_inter, as ReGenNet computes them (docs/model.md): scalars that depend on
// both persons, compared between the truth (actor x_0, reactor x_1) and the prediction (actor x_0,
// reactor x1_hat), each a masked mean of squared differences, 0-dim tensors:
//   body:   per joint j, |J_actor,j - J_reactor,j| with J the FK joints of each person relative to
//           its own pelvis (ReGenNet's rot2xyz adds no translation and subtracts joint 0);
//   orient: the angle of the relative root rotation R_actor^T R_reactor, radians in [0, pi];
//   transl: |t_actor - t_reactor| of the root translations.
struct InteractionTerms {
  torch::Tensor body, orient, transl;
  torch::Tensor total() const { return body + orient + transl; }
};
// Eq. 6: L_inter = body + orient + transl (each weighted 1, as ReGenNet's lambda defaults).
// x_0, x_1, x1_hat: raw (denormalised) features [B,T,336]; mask [B,T]. Differentiable w.r.t.
// x1_hat (and x_0), finite where a distance or an angle is 0 or an angle is pi.
InteractionTerms interaction_loss(const Skeleton& skeleton, const torch::Tensor& x_0, const torch::Tensor& x_1,
                                  const torch::Tensor& x1_hat, const torch::Tensor& mask);

// Our placement term (not in the paper; docs/model.md): the mean squared distance, m^2, between the
// FK joints of the predicted and the true reactor in the clip frame, over the real frames, so that
// a reactor in the wrong place costs what it costs a viewer (L_fm weighs the ~9 features that say
// where the reactor stands like each of the 336). x_1, x1_hat: raw features [B,T,336]; mask [B,T].
torch::Tensor placement_loss(const Skeleton& skeleton, const torch::Tensor& x_1, const torch::Tensor& x1_hat,
                             const torch::Tensor& mask);

// Our velocity term (not in the paper; docs/model.md): the squared difference, (m/frame)^2, between
// the frame-to-frame moves of the FK joints of the predicted and the true person, summed over the
// moves between adjacent real frames and divided by the real frames (as a mean per frame), so that
// a prediction whose frames jitter about the right places costs what a viewer sees (L_fm and
// L_place score each frame on its own). x, x_hat: raw features [B,T,336]; mask [B,T]. 0 for T < 2.
// root_only: the pelvis alone (TrainConfig::vel_joints "root").
torch::Tensor velocity_loss(const Skeleton& skeleton, const torch::Tensor& x, const torch::Tensor& x_hat,
                            const torch::Tensor& mask, bool root_only = false);

// Our acceleration term (not in the paper; docs/model.md): as velocity_loss on the second
// differences, (m/frame^2)^2, of all 55 joints, over three adjacent real frames. Blind to a
// constant or steadily moving offset, it costs only the frame-to-frame shake (jitter) that the
// per-frame terms do not see. x, x_hat: raw features [B,T,336]; mask [B,T]. 0 for T < 3.
torch::Tensor acceleration_loss(const Skeleton& skeleton, const torch::Tensor& x, const torch::Tensor& x_hat,
                                const torch::Tensor& mask);

// Our planted-foot term (not in the paper; MDM's foot-contact loss, docs/model.md): the squared
// horizontal moves, m^2, of the predicted person's four foot joints (physics.h kFootJoints) between
// two real frames where the true person has that joint in contact in both (physics.h
// foot_contacts, its floor the true person's lowest foot height over the real frames), summed over
// the joints and averaged per real frame: a foot the data plants must not slide. x, x_hat: raw
// features [B,T,336]; mask [B,T]. 0 for T < 2.
torch::Tensor planted_foot_loss(const Skeleton& skeleton, const torch::Tensor& x, const torch::Tensor& x_hat,
                                const torch::Tensor& mask);

// |v| over the last dim with a finite gradient at v = 0 (sqrt(|v|^2 + eps^2) - eps; error < eps).
torch::Tensor safe_norm(const torch::Tensor& v, double eps = 1e-8);

// Random numbers that belong to a sample, not to its batch or to the rank that trains it: row i is
// drawn from its own generator seeded by (seeds[i], stream), so that 1 process x batch 16 and
// 2 processes x batch 8 draw the same numbers for the same sample. seeds: [B] int64 (Batch's
// sample_seeds); stream: one per kind of draw in a loss. Returns [B, tail...] float32 on `device`,
// uniform in [0,1) or standard normal.
enum class Draw { Uniform, Normal };
torch::Tensor per_sample_random(const torch::Tensor& seeds, uint64_t stream, at::IntArrayRef tail, Draw draw,
                                const torch::Device& device);

// The learning rate of optimisation step `step` (0-based): a linear warm-up to train.lr over
// train.warmup steps, constant, then from step train.lr_decay_from (when >= 0) a half cosine down to
// train.lr * train.lr_final at step train.steps: lr_final + (1 - lr_final) (1 + cos(pi p)) / 2 of
// lr, p the share of the decay done. Not the paper's (App. G gives no schedule: docs/model.md).
double learning_rate(const TrainConfig& train, int64_t step);

// What one training step of a method gives the loop.
struct LossTerms {
  torch::Tensor total;                                       // 0-dim, differentiable
  std::vector<std::pair<std::string, torch::Tensor>> parts;  // logged by name ("l_fm", ...)
};

// A method the loop trains: the network it makes and the loss of a batch.
class TrainingMethod {
 public:
  virtual ~TrainingMethod() = default;
  virtual std::shared_ptr<torch::nn::Module> make_network() const = 0;
  // batch: raw features on the training device (x_0, x_1: [B,T,336], mask [B,T], labels [B]);
  // stats: the run's feature statistics (the method normalises what its network sees).
  virtual LossTerms loss(torch::nn::Module& net, const Batch& batch, const FeatureStats& stats) const = 0;
  // What the loss is a mean over: real frames (masked means: Eq. 5, 6) or samples (the recognizer's
  // cross-entropy). Data-parallel training weights each rank's loss by its share of it.
  virtual bool loss_is_frame_mean() const { return true; }
};
std::unique_ptr<TrainingMethod> make_arflow_method(const Config& config, const Skeleton& skeleton);
// The ReGenNet-style diffusion baseline (baseline.h): x0-prediction MSE + lambda_inter L_inter.
std::unique_ptr<TrainingMethod> make_regennet_method(const Config& config, const Skeleton& skeleton);
// The ST-GCN recognizer (stgcn.h): cross-entropy of the clip pair's class.
std::unique_ptr<TrainingMethod> make_recognizer_method(const Config& config);

// The recognizer's config presets (method "stgcn"): "tiny" (tests: width 16, 20 steps), "small"
// (width 64, batch 32, lr 1e-3, 600 steps: CPU budgets, docs/evaluation.md), "paper" (ReGenNet's:
// width 256, AdamW lr 1e-4, batch 64), or a JSON file. model.d_model is the width,
// model.num_classes the classes (set from the data). Every preset floors the input variance at
// 0.01 (model.input_variance_floor; ReGenNet's 1e-5 lets a millimetre of jitter in a channel that
// never moves dominate the features: docs/evaluation.md); a JSON file may set 1e-5 for ReGenNet's.
Config recognizer_preset(const std::string& name_or_file);

struct TrainOptions {
  std::string data;  // training .h5
  std::string out;   // run folder
  Config config;
  bool resume = false;
  // Fine-tuning: a run folder whose sampling weights (its EMA's when it has them) and normalisation
  // statistics this fresh run starts from; the architecture must be this config's. The step counts
  // from 0 and the optimizer starts anew. Written to RUN/init_from.json. Empty: a fresh start.
  std::string init_from;
  std::string device = "cpu";
  uint64_t seed = 0;
  bool skip_nonfinite = false;
  bool skip_bad = false;  // skip corrupt sequences of the dataset with a warning
  std::string smplx;      // optional SMPLX_NEUTRAL.npz for the FK of L_inter
  // Data parallel (distributed.h): this process is rank r of world_size; config.train.batch is the
  // global batch (each rank trains batch / world_size of it). Only rank 0 writes the run folder.
  DistributedOptions distributed;
};

// The training loop, for any method: to config.train.steps. RUN/config.json, RUN/model.pt
// (atomically replaced every save_every steps, at the end and on Ctrl-C), RUN/log.jsonl (one record
// every log_every steps), RUN/loss.html (chart). Returns false when a resumed run was already at
// its target (nothing done).
bool train_with(const TrainingMethod& method, const TrainOptions& options);
// Trains the method config.method names (arflow, regennet, stgcn).
bool train(const TrainOptions& options);

}  // namespace arflow
