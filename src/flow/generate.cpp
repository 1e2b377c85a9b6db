#include "arflow/log.h"
#include "arflow/generate.h"

#include <filesystem>
#include <iostream>
#include <sstream>
#include <type_traits>

#include "arflow/checkpoint.h"
#include "arflow/errors.h"
#include "arflow/foot_lock.h"
#include "arflow/model.h"
#include "baseline.h"
#include "diffusion.h"
#include "files.h"
#include "json_file.h"

namespace arflow {

SamplerOptions sampler_options(const Config& config, const GenerateOptions& g) {
  SamplerOptions o;
  o.steps = g.steps;
  o.prediction = config.model.predict_v ? PredictionType::V : PredictionType::X1;
  o.direction = g.reverse ? Direction::Reverse : Direction::Forward;
  o.sigma_min = config.sigma_min;
  o.bridge = config.bridge_noise;
  o.bridge_correlation = config.bridge_correlation;
  o.x0_from_head = g.x0_from_head;
  return o;
}

namespace {

class ARFlowModel : public PartnerModel {
 public:
  ARFlowModel(Config config, ARFlowNet net, FeatureStats stats, int64_t step, torch::Device device)
      : config_(std::move(config)), net_(std::move(net)), stats_(std::move(stats)), step_(step), device_(device) {
    net_->to(device_);
    net_->eval();
  }
  const Config& config() const override { return config_; }
  int64_t step() const override { return step_; }
  std::string describe() const override {
    return "arflow " + config_.name + " (" + (config_.model.predict_v ? "v" : "x1") + "-prediction, " +
           (config_.model.causal ? "online" : "offline") + ")";
  }

  torch::Tensor generate(const torch::Tensor& known, const torch::Tensor& labels,
                         const GenerateOptions& g) const override {
    check_guidance(g.guidance);
    torch::NoGradGuard no_grad;
    auto net = net_;
    torch::Tensor l = labels.defined() ? labels.to(device_) : labels;
    // The clip frame is the given person's: x_0's forward, x_1's in reverse (embed_z).
    const int64_t owner = g.reverse ? 1 : 0;
    Predictor G = [net, l, owner](const torch::Tensor& x_t, const torch::Tensor& t) mutable {
      return net->forward(x_t, t, l, {}, torch::full({x_t.size(0)}, owner, torch::TensorOptions().dtype(torch::kLong)));
    };
    if (g.wrap_predictor) G = g.wrap_predictor(G);
    SamplerOptions o = sampler_options(config_, g);
    auto x_start = normalise(known.to(device_), stats_);
    o.hook = g.hook;
    if (g.guidance.active()) {
      auto parts = make_guidance(g.guidance, g.skeleton, stats_, o, x_start);
      if (parts.wrap_predictor) G = parts.wrap_predictor(G);
      o.hook = [guide = parts.hook, user = g.hook](StepState& s) {
        guide(s);
        if (user) user(s);
      };
    }
    auto x = sample(G, x_start, o);
    return denormalise(x, stats_).to(known.device());
  }

 private:
  Config config_;
  ARFlowNet net_;
  FeatureStats stats_;
  int64_t step_;
  torch::Device device_;
};

}  // namespace

std::unique_ptr<PartnerModel> make_arflow_model(const Config& config, std::shared_ptr<ARFlowNetImpl> net,
                                                const FeatureStats& stats, int64_t step, torch::Device device) {
  return std::make_unique<ARFlowModel>(config, ARFlowNet(std::move(net)), stats, step, device);
}

namespace {
// A run's weights into a fresh network of its config: the EMA weights when the run has them.
template <class Net>
std::pair<Net, CheckpointInfo> load_weights(const std::string& dir, const Config& config) {
  Net net(config.model), ema(config.model);
  auto info = load_checkpoint(dir + "/model.pt", config, {{"model", net.ptr().get()}, {"ema", ema.ptr().get(), false}},
                              nullptr, false);
  return {info.loaded.size() == 2 ? ema : net, info};
}

// The floating-point tensors of a network: its parameters and buffers (not integer counters).
std::vector<torch::Tensor> float_tensors(torch::nn::Module& net) {
  std::vector<torch::Tensor> out;
  for (auto& p : net.parameters()) out.push_back(p);
  for (auto& b : net.buffers())
    if (b.is_floating_point()) out.push_back(b);
  return out;
}

// The sampling weights of runs `dirs` as a run folder of its own (pack_run): one run's, or the mean
// of several runs' of `config`'s architecture and normalisation, element by element; the step is
// the latest of theirs. UserError naming the run whose normalisation differs from the first's.
template <class Net>
void pack_weights(const std::vector<std::string>& dirs, const std::string& out, const Config& config) {
  auto [net, info] = load_weights<Net>(dirs[0], config);
  torch::NoGradGuard no_grad;
  auto mean = float_tensors(*net.ptr());
  for (size_t i = 1; i < dirs.size(); ++i) {
    auto [other, other_info] = load_weights<Net>(dirs[i], config);
    if (!torch::equal(other_info.stats.mean, info.stats.mean) || !torch::equal(other_info.stats.std, info.stats.std))
      fail(dirs[i], "has other normalisation statistics than " + dirs[0] +
                        " (another training set): only checkpoints of one run can be averaged");
    const auto add = float_tensors(*other.ptr());
    for (size_t k = 0; k < mean.size(); ++k) mean[k].add_(add[k]);
    info.step = std::max(info.step, other_info.step);
  }
  for (auto& t : mean) t.div_(double(dirs.size()));
  save_checkpoint(out + "/model.pt", config, {{"model", net.ptr().get()}}, nullptr, info.stats, info.step);
}

Config generator_config(const std::string& dir) {
  Config config = read_run_config(dir);
  if (config.method == "stgcn")
    fail(dir + "/config.json",
         "is a recognizer run (arflow recognizer train), not a generator: give it as the recognizer");
  return config;
}
}  // namespace

ARFlowRun load_arflow_run(const std::string& dir, const std::string& device) {
  ARFlowRun run;
  run.config = generator_config(dir);
  if (run.config.method != "arflow")
    fail(dir + "/config.json", "is a '" + run.config.method + "' run: this needs an ARFlow run");
  auto [net, info] = load_weights<ARFlowNet>(dir, run.config);
  run.net = net.ptr();
  run.stats = info.stats;
  run.step = info.step;
  run.device = parse_device(device);
  run.net->to(run.device);
  run.net->eval();
  return run;
}

void pack_run(const std::vector<std::string>& dirs, const std::string& out) {
  if (dirs.empty()) fail_field("model", "give at least one run to pack");
  const Config config = generator_config(dirs[0]);
  for (const auto& dir : dirs) {
    if (std::filesystem::absolute(dir).lexically_normal() == std::filesystem::absolute(out).lexically_normal())
      fail(out, "the packed run must go to another folder than the run");
    if (architecture_of(generator_config(dir)) != architecture_of(config))
      fail(dir + "/config.json", "has another architecture than " + dirs[0] + ": they cannot be averaged");
  }
  std::error_code ec;
  std::filesystem::create_directories(out, ec);
  if (ec) fail(out, "cannot create the folder: " + ec.message());
  if (config.method == "regennet")
    pack_weights<RegenNet>(dirs, out, config);
  else
    pack_weights<ARFlowNet>(dirs, out, config);
  write_file_atomic(out + "/config.json", to_json(config).dump(2) + "\n");
  // The sampling defaults of a model folder (the CLI reads them) travel with its weights.
  const std::string& last = dirs.back();
  if (std::filesystem::is_regular_file(last + "/sampling.json"))
    write_file_atomic(out + "/sampling.json", read_file_bytes(last + "/sampling.json"));
}

void check_smoothing(double s) {
  if (!(s >= 0 && s < 1)) fail_field("smoothing", "must be in [0, 1) (0 = off), got " + std::to_string(s));
}

torch::Tensor smooth_in_time(const torch::Tensor& features, double s, const torch::Tensor& previous) {
  check_smoothing(s);
  if (s == 0 || features.size(1) == 0) return features;
  std::vector<torch::Tensor> frames;
  frames.reserve(features.size(1));
  torch::Tensor y = previous;  // [B,F]
  for (int64_t i = 0; i < features.size(1); ++i) {
    const auto x = features.select(1, i);
    y = y.defined() ? s * y + (1 - s) * x : x;
    frames.push_back(y);
  }
  return torch::stack(frames, 1);
}

std::string describe_sampling(const GenerateOptions& options) {
  std::ostringstream out;
  out << describe(options.guidance);
  if (options.smoothing > 0) out << " smoothing=" << options.smoothing;
  if (options.foot_lock) out << " foot-lock";
  return out.str();
}

GenerateOptions unprocessed(GenerateOptions options) {
  options.smoothing = 0;
  options.foot_lock = false;
  return options;
}

GenerateOptions generate_options(const SamplingSettings& s, bool reverse) {
  if (s.steps < 1 || s.steps > 1000) fail_field("steps", "must be in [1, 1000]");
  if (s.x0_from != "eq11" && s.x0_from != "head") fail_field("x0_from", "is eq11 or head, not '" + s.x0_from + "'");
  GenerateOptions g;
  g.steps = s.steps;
  g.reverse = reverse;
  g.x0_from_head = s.x0_from == "head";
  g.guidance.kind = parse_guidance(s.guidance);
  g.guidance.lambda_pene = s.lambda_pene;
  g.guidance.zeta = s.zeta;
  g.guidance.zeta_touch = s.zeta_touch;
  g.guidance.w = s.w;
  g.guidance.lambda_foot = s.lambda_foot;
  g.guidance.beta = s.beta;
  g.guidance.beta_correlation = s.beta_correlation;
  g.guidance.scale_by_step = s.guidance_per_step_scaled;
  check_smoothing(s.smoothing);
  g.smoothing = s.smoothing;
  g.foot_lock = s.foot_lock;
  check_guidance(g.guidance);
  return g;
}

ModelSamplingDefaults read_model_sampling_defaults(const std::string& dir) {
  const std::string path = dir + "/sampling.json";
  ModelSamplingDefaults d;
  if (!std::filesystem::is_regular_file(path)) return d;
  const auto j = read_json_file(path);
  if (!j.is_object()) fail(path, "must be a JSON object, e.g. {\"beta\": 0.05}");
  for (const auto& [key, value] : j.items()) {
    if (key == "beta" && value.is_number())
      d.beta = value.get<double>();
    else if (key == "beta_correlation" && value.is_number())
      d.beta_correlation = value.get<double>();
    else if (key == "smoothing" && value.is_number())
      d.smoothing = value.get<double>();
    else if (key == "foot_lock" && value.is_boolean())
      d.foot_lock = value.get<bool>();
    else if (key == "guidance" && value.is_string())
      d.guidance = value.get<std::string>();
    else if (key == "beta" || key == "beta_correlation" || key == "smoothing" || key == "foot_lock" ||
             key == "guidance")
      fail(path,
           "'" + key +
               "' has the wrong type (beta, beta_correlation, smoothing: a number, foot_lock: true or false, guidance: "
               "a string)");
    else if (key != "comment")
      fail(path, "unknown key '" + key + "' (known: beta, beta_correlation, smoothing, foot_lock, guidance, comment)");
  }
  if (d.guidance) {
    try {
      parse_guidance(*d.guidance);
    } catch (const UserError& e) {
      fail(path, e.what());
    }
  }
  return d;
}

SamplingFit fit_sampling_to_run(GenerateOptions& g, const GivenSampling& given, const Config& run,
                                const std::string& dir) {
  const auto own = read_model_sampling_defaults(dir);
  SamplingFit fit;
  if (own.guidance && !given.guidance) {
    g.guidance.kind = parse_guidance(*own.guidance);  // read_model_sampling_defaults checked the name
    fit.taken.push_back({"guidance", *own.guidance});
  }
  // value: optional<double> or optional<bool> (said in the flag's words, on / off)
  auto take = [&](const auto& value, bool was_given, auto& to, const std::string& field) {
    if (!value || was_given) return;
    to = *value;
    std::ostringstream text;
    if constexpr (std::is_same_v<std::decay_t<decltype(*value)>, bool>)
      text << (*value ? "on" : "off");
    else
      text << *value;
    fit.taken.push_back({field, text.str()});
  };
  take(own.beta, given.beta, g.guidance.beta, "beta");
  take(own.beta_correlation, given.beta_correlation, g.guidance.beta_correlation, "beta_correlation");
  take(own.smoothing, given.smoothing, g.smoothing, "smoothing");
  take(own.foot_lock, given.foot_lock, g.foot_lock, "foot_lock");
  if (!fit.taken.empty()) {
    try {
      check_guidance(g.guidance);
      check_smoothing(g.smoothing);
    } catch (const UserError& e) {
      fail(dir + "/sampling.json", e.what());
    }
    fit.source = SamplingFit::Source::RunFile;
    return fit;
  }
  if (run.method != "regennet" || !g.guidance.active() || given.guidance || given.beta) return fit;
  g.guidance.kind = GuidanceKind::None;
  g.guidance.beta = 0;
  fit.source = SamplingFit::Source::Baseline;
  return fit;
}

std::unique_ptr<PartnerModel> load_model(const std::string& dir, const std::string& device, WeightFormat weights) {
  const Config config = generator_config(dir);
  if (config.method == "regennet") {
    if (weights != WeightFormat::Fp32)
      fail_field("weights", "int8 weights are for ARFlow runs; " + dir + " is a diffusion-baseline run");
    auto [net, info] = load_weights<RegenNet>(dir, config);
    return make_regennet_model(config, net, info.stats, info.step, parse_device(device));
  }
  auto run = load_arflow_run(dir, device);
  use_weight_format(*run.net, weights);
  return make_arflow_model(run.config, run.net, run.stats, run.step, run.device);
}

torch::Tensor generate_partner(const PartnerModel& model, const torch::Tensor& person, int count,
                               const GenerateOptions& options, int label) {
  if (count < 1) fail_field("count", "must be at least 1");
  const Config& c = model.config();
  const int64_t T = person.size(0);
  if (T > c.model.max_frames)
    fail("sample", "the motion has " + std::to_string(T) + " frames, the model takes at most " +
                       std::to_string(c.model.max_frames));
  static bool warned_length = false, warned_origin = false, warned_head = false, warned_forward = false;
  if (T > c.train.clip_frames && !warned_length) {
    warned_length = true;
    log_warning("the motion has " + std::to_string(T) + " frames; the model was trained on clips of " +
                std::to_string(c.train.clip_frames) + " frames, so frames past " + std::to_string(c.train.clip_frames) +
                " use positions it never saw in training");
  }
  if (options.reverse && c.train.origin == "actor" && !warned_origin) {
    warned_origin = true;
    log_warning(
        "this model was trained with clips placed at the actor's start (train.origin \"actor\"); reverse "
        "generation places the clip at the given reactor's start, which it never saw: train with "
        "train.origin \"either\" for reverse generation");
  }
  const bool joint_terms = c.train.lambda_place > 0 || c.train.lambda_vel > 0;
  if (options.reverse && !c.model.predict_v && joint_terms && !c.train.x0_joint_terms && !warned_head) {
    warned_head = true;
    log_warning(
        "reverse generation reads this model's x0 head, which was trained without the placement term "
        "(train.x0_joint_terms false): its actors stand worse than its reactors; train.x0_joint_terms true trains "
        "that head with the term, at a cost to forward sampling (docs/results.md)");
  }
  if (!options.reverse && c.train.origin == "either" && c.train.x0_joint_terms && !warned_forward) {
    warned_forward = true;
    log_warning(
        "this origin-either model was trained with train.x0_joint_terms true, which makes its forward sampler "
        "drift away from the reactor's place with every Euler step (docs/results.md, \"The frame owner\"); for "
        "forward generation train with x0_joint_terms false");
  }
  torch::Tensor labels;
  if (c.model.num_classes > 0) labels = torch::full({count}, label, torch::kLong);
  auto persons = person.to(torch::kFloat32).unsqueeze(0).expand({count, T, kNumRows, 3}).contiguous();
  return generate_partners(model, persons, options, labels);
}

torch::Tensor generate_partners(const PartnerModel& model, const torch::Tensor& persons, const GenerateOptions& options,
                                const torch::Tensor& labels) {
  const int64_t B = persons.size(0), T = persons.size(1);
  auto frame = clip_frame_of(persons);  // [B,4]
  auto known = person_to_features(persons, frame).reshape({B, T, kFeatureDim});
  auto generated =
      smooth_in_time(model.generate(known, labels, options), options.smoothing).reshape({B, T, kNumRows, 6});
  auto partners = features_to_person(generated, frame);  // [B,T,56,3]
  if (!options.foot_lock) return partners;
  FootLockState fresh;
  return lock_feet(options.skeleton, partners, persons, fresh);
}

}  // namespace arflow
