#pragma once
// Model and training configuration: presets tiny / small / paper, or a JSON file. Saved with every
// run (RUN/config.json) and checked when a model is loaded.
#include <string>

#include <nlohmann/json.hpp>

namespace arflow {

struct ModelConfig {
  int layers = 8;
  int d_model = 512;
  int heads = 4;
  int ff = 1024;
  double dropout = 0.1;
  int max_frames = 1000;
  bool causal = true;      // online (directional mask) vs offline
  bool predict_v = false;  // v-prediction (one head) instead of x1 (+ x0) prediction
  bool x0_head = true;     // second head for reverse generation (x1-prediction only)
  int num_classes = 0;     // > 0: the action label joins the token z ("constrained")
  // A learned embedding of the clip frame's owner (x_0's person or x_1's) joins the token z, so
  // that an `origin: either` model knows which person stands at the origin (docs/model.md).
  bool frame_owner_token = false;
  // Recognizer (method stgcn) only: the least variance its input BatchNorm divides by (its eps).
  // 1e-5 is BatchNorm's and ReGenNet's; the recognizer presets use 0.01 (docs/evaluation.md).
  double input_variance_floor = 1e-5;
  // Recognizer only: which persons it reads. "pair" (both; ReGenNet's), or "actor" / "reactor"
  // alone, the other person's features replaced by zeros: the accuracy of a generated person
  // alone (docs/evaluation.md, "Acc alone").
  std::string sees = "pair";
};

struct TrainConfig {
  double lr = 1e-4;
  int warmup = 500;
  int batch = 32;
  int clip_frames = 60;
  double grad_clip = 1.0;
  double weight_decay = 0.01;
  double ema = 0.999;          // 0 = no EMA
  double lambda_inter = 1.0;   // Eq. 6 weight
  double label_dropout = 0.1;  // classifier-free: label replaced by "none" with this probability
  int log_every = 10;
  int save_every = 500;
  // The paper trains 500K steps (App. G) on a GPU; our paper preset stops at 100K, the budget a
  // CPU user or a one-GPU day can reach (docs/model.md). Ask for 500K with --steps 500000.
  int steps = 100000;
  // Clip origin: "actor" (the actor's first-frame root translation, as ReGenNet and the paper) or
  // "either" (the actor's or the reactor's, chosen at random per clip, so that reverse generation
  // from a lone reactor, placed at its own start, is in distribution).
  std::string origin = "actor";
  double lambda_place = 0.0;  // weight of our placement term (train.h placement_loss; not the paper's)
  double lambda_vel = 0.0;    // weight of our joint velocity term (train.h velocity_loss; not the paper's)
  // The placement and velocity terms on the x0 head's predicted actor too (reverse generation reads
  // that head), against the true actor; only where the model has the head.
  bool x0_joint_terms = false;
  // The joints the velocity term sees: "all" 55, or "root" (the pelvis alone, where the generated
  // person's jitter starts: docs/model.md).
  std::string vel_joints = "all";
  // The learning-rate schedule after warm-up (train.h learning_rate): constant at `lr` up to step
  // lr_decay_from, then a half cosine down to lr * lr_final at step `steps`. -1: constant to the end.
  int lr_decay_from = -1;
  double lr_final = 0.0;
  double lambda_acc = 0.0;    // weight of our joint acceleration term (train.h acceleration_loss; not the paper's)
  double lambda_plant = 0.0;  // weight of our planted-foot term (train.h planted_foot_loss; not the paper's)
  // L_acc and L_plant score only the ARFlow samples whose input shows at least this much of the
  // predicted person: t >= motion_terms_from for x1_hat (1 - t for x0_hat). 0: every sample. Near
  // t = 0, x1_hat is a mean over the reactions the actor allows, whose feet and shake no one sees.
  double motion_terms_from = 0.0;
};

struct Config {
  std::string name = "paper";
  std::string method = "arflow";
  ModelConfig model;
  TrainConfig train;
  double sigma_min = 1e-4;
  // The bridge path (ours, issue #49 item 2; flow.h bridge_interpolate): the flow from the actor
  // to the reactor carries gamma sqrt(t (1 - t)) of noise in normalised feature units, correlated
  // from frame to frame by bridge_correlation, in training and in sampling alike, so that the
  // network learns a spread of reactions per actor. 0: the paper's straight path (Eq. 4).
  double bridge_noise = 0, bridge_correlation = 0;
  bool normalise = true;  // per-feature mean/std from the training split, stored in the checkpoint
};

// "tiny" (tests), "small" (make demo), "paper" (App. G), or a path to a JSON file (any subset of
// the fields of to_json(), on top of "paper"). UserError for an unknown name or a bad file.
Config config_preset(const std::string& name_or_file);
nlohmann::json to_json(const Config& c);
Config config_from_json(const nlohmann::json& j, const std::string& where);
// A config JSON file (a run's config.json, or --config FILE.json); UserError naming the file.
Config read_config_file(const std::string& path);
// The fields a checkpoint's weights depend on; a model refuses to load when they differ.
nlohmann::json architecture_of(const Config& c);

}  // namespace arflow
