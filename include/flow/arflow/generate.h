#pragma once
// Using a trained model apart from training it: the one small interface every generation method
// implements (ARFlow now; the diffusion baseline of the evaluation issue next), loading one from a
// run folder, and generating the partner of a known person.
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <torch/torch.h>

#include "arflow/config.h"
#include "arflow/guidance.h"
#include "arflow/model.h"
#include "arflow/pair_layout.h"
#include "arflow/sampler.h"

namespace arflow {

struct GenerateOptions {
  int steps = 5;         // network evaluations (sampler.h)
  bool reverse = false;  // given the reaction, generate the action
  bool x0_from_head = false;
  GuidanceOptions guidance;  // RE-GUID / traditional guidance / stochastic sampling (guidance.h)
  double smoothing = 0;      // ours: the causal exponential smoothing of the generated person (smooth_in_time); 0 = off
  bool foot_lock = false;    // ours: hold planted feet by leg IK after smoothing (lock_feet, foot_lock.h)
  Skeleton skeleton = Skeleton::default_adult();  // the FK of guidance's losses
  StepHook hook;                                  // any other edit of a step, run after guidance's (sampler.h)
  // Wraps G before sampling (traditional guidance differentiates through G: its wrapper turns
  // gradients on itself, since the sampler calls G without them). Optional.
  std::function<Predictor(const Predictor&)> wrap_predictor;
};

// How a trained model generates, as values (the command line's sampling flags and the Python
// module's keyword arguments hold these defaults: the paper's, App. G; beta = 0.001 is Tab. C.1's
// chosen row). guidance: "re-guid", "traditional" or "none" (parse_guidance); x0_from: "eq11" or
// "head".
struct SamplingSettings {
  int steps = 5;
  std::string guidance = "re-guid", x0_from = "eq11";
  double lambda_pene = 2, zeta = 0.5, zeta_touch = 0, w = 0.7, lambda_foot = 0, beta = 0.001, beta_correlation = 0;
  bool guidance_per_step_scaled = true;  // GuidanceOptions::scale_by_step
  double smoothing = 0;                  // GenerateOptions::smoothing
  bool foot_lock = false;                // GenerateOptions::foot_lock
};
struct GenerateOptions;
// How a run of `config` samples with `g`: the step count, direction and x0 source from g, the
// prediction type, sigma_min and the bridge from the run (offline generate and the stream engine
// both start from this; guidance's hook is theirs to add).
SamplerOptions sampler_options(const Config& config, const GenerateOptions& g);
// The options for generate_partner; UserError naming the field for a value out of range.
GenerateOptions generate_options(const SamplingSettings& s, bool reverse);

// Ours, not the paper's (docs/model.md, "Smoothing in time"): the generated person's features
// smoothed causally along time, y_i = s y_{i-1} + (1 - s) x_i, from y_0 = x_0, or from the
// previous output frame `previous` (a stream's, which continues it). Each output frame reads only
// the frames up to its own, so a stream gives offline sampling's output frame by frame. Rotations
// are smoothed as their 6D features (features_to_person makes them rotations again), the root
// translation in metres, in the clip frame. On steady motion the output trails by s / (1 - s)
// frames; frame-to-frame noise of variance v leaves (1 - s) / (1 + s) v.
// features: [B,T,F], s in [0,1), previous: [B,F] or undefined -> [B,T,F].
torch::Tensor smooth_in_time(const torch::Tensor& features, double s, const torch::Tensor& previous = {});
// UserError "smoothing: must be in [0, 1) ..." for a value smooth_in_time does not take.
void check_smoothing(double s);

// describe(guidance) and, where they are on, " smoothing=S" and " foot-lock" (for tables).
std::string describe_sampling(const GenerateOptions& options);
// The options without smoothing or foot lock, the fixes after sampling (what the trivial baselines
// of an evaluation are generated with).
GenerateOptions unprocessed(GenerateOptions options);

// A trained generator of one person of a pair given the other.
class PartnerModel {
 public:
  virtual ~PartnerModel() = default;
  virtual const Config& config() const = 0;
  virtual int64_t step() const = 0;  // training steps it has had
  // known: [B,T,336] features of the given person in its clip frame (pair_layout.h: its first frame
  // at translation 0 facing +z), not normalised; labels: [B] int64 or undefined.
  // -> [B,T,336] features of the generated partner, in the same frame.
  virtual torch::Tensor generate(const torch::Tensor& known, const torch::Tensor& labels,
                                 const GenerateOptions& options) const = 0;
  // "arflow small (x1-prediction, online)"
  virtual std::string describe() const = 0;
};

// Loads RUN/config.json + RUN/model.pt (the EMA weights when the run has them) for the method the
// config names. UserError "<dir>/...: ..." for a missing/corrupt run or an unknown method. weights:
// int8 rounds an ARFlow run's weights (use_weight_format, model.h; UserError for a baseline run).
std::unique_ptr<PartnerModel> load_model(const std::string& dir, const std::string& device = "cpu",
                                         WeightFormat weights = WeightFormat::Fp32);

// Writes the sampling weights of run `dir` to `out` as a run folder of its own: config.json and
// model.pt holding the EMA weights (or the weights, for a run without EMA) as its only module, with
// the statistics and step, and no optimizer state: what sample, eval, stream and render need, in a
// quarter of a training checkpoint (models/ ships such folders). Several runs (checkpoints of one
// training run, e.g. its step_N folders): the mean of their sampling weights (checkpoint averaging),
// the latest step and the last one's sampling.json. UserError for a bad run or folder, runs of
// other architectures or of other normalisation statistics.
void pack_run(const std::vector<std::string>& dirs, const std::string& out);

// A run folder's own sampling defaults, RUN/sampling.json, e.g. {"beta": 0.05, "comment": "..."}:
// the values its model card was measured with (models/README.md). Keys: beta, beta_correlation,
// smoothing, foot_lock (true/false), guidance (a parse_guidance name), comment; all unset when the file is absent;
// UserError naming the file for a bad one. The command line and the Python module use them where the user gave none.
struct ModelSamplingDefaults {
  std::optional<double> beta, beta_correlation, smoothing;
  std::optional<bool> foot_lock;
  std::optional<std::string> guidance;
};
ModelSamplingDefaults read_model_sampling_defaults(const std::string& dir);

// Which of guidance, beta, beta_correlation, smoothing and foot_lock the caller set itself (a flag, a keyword
// argument).
struct GivenSampling {
  bool guidance = false, beta = false, beta_correlation = false, smoothing = false, foot_lock = false;
};
// What fit_sampling_to_run changed: from the run's sampling.json (each (field, value) taken, e.g.
// ("beta", "0.05")), or, for a diffusion-baseline run, guidance none and beta 0.
struct SamplingFit {
  enum class Source { None, RunFile, Baseline } source = Source::None;
  std::vector<std::pair<std::string, std::string>> taken;
};
// The options of run `dir` (its config `run`) that the caller did not give, from the run's
// sampling.json; without one, a diffusion-baseline run samples without guidance or beta, which it
// does not support, unless either was given (then the model refuses it with its own message).
// UserError naming sampling.json for a value out of range.
SamplingFit fit_sampling_to_run(GenerateOptions& g, const GivenSampling& given, const Config& run,
                                const std::string& dir);

// The partner of a known person: person: [T,56,3] axis-angle (the actor; with reverse, the
// reactor). The clip frame is the known person's first frame (translation and heading), so nothing
// of the unknown person is read; the partner is mapped back into the input's world frame. label: for label-conditioned
// models. Returns [K,T,56,3] axis-angle of the K = count generated partners, batched. Warns once on stderr when T is
// longer than the clips the model was trained on (those positions were never trained), and when a model trained with
// the actor's origin (train.origin = "actor") is run in reverse.
torch::Tensor generate_partner(const PartnerModel& model, const torch::Tensor& person, int count,
                               const GenerateOptions& options, int label = -1);

// The partners of B known persons at once, each clip in its own clip frame (its first frame): persons: [B,T,56,3]
// axis-angle, labels: [B] or undefined -> [B,T,56,3]. No checks or warnings (generate_partner adds them).
torch::Tensor generate_partners(const PartnerModel& model, const torch::Tensor& persons, const GenerateOptions& options,
                                const torch::Tensor& labels = {});

// ARFlow's network and statistics as a PartnerModel (for tests and tools holding a network).
struct ARFlowNetImpl;

// The parts of a trained ARFlow run, for code that runs G itself (the streaming engine): the
// EMA weights when the run has them, in eval mode on `device`.
struct ARFlowRun {
  Config config;
  std::shared_ptr<ARFlowNetImpl> net;
  FeatureStats stats;
  int64_t step = 0;
  torch::Device device = torch::kCPU;
};
// UserError as load_model; also for a run of another method.
ARFlowRun load_arflow_run(const std::string& dir, const std::string& device = "cpu");

std::unique_ptr<PartnerModel> make_arflow_model(const Config& config, std::shared_ptr<ARFlowNetImpl> net,
                                                const FeatureStats& stats, int64_t step, torch::Device device);

}  // namespace arflow
