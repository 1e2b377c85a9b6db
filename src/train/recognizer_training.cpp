// The recognizer's training: its config presets and its training method "stgcn" (train.h).
#include "arflow/errors.h"
#include "arflow/train.h"
#include "files.h"
#include "json_file.h"
#include "stgcn.h"

namespace arflow {

namespace {
nlohmann::json recognizer_overlay(const std::string& name) {
  static const nlohmann::json presets = nlohmann::json::parse(R"({
    "paper": {"model": {"d_model": 256}, "train": {"steps": 20000, "save_every": 1000, "log_every": 50}},
    "small": {"model": {"d_model": 64}, "train": {"lr": 1e-3, "batch": 32, "steps": 600, "save_every": 100, "log_every": 20}},
    "tiny":  {"model": {"d_model": 16, "max_frames": 300},
              "train": {"lr": 1e-3, "batch": 8, "steps": 20, "save_every": 10, "log_every": 5}}
  })");
  // ReGenNet's recognizer training: AdamW lr 1e-4 (weight decay 0.01), batch 64, no schedule, no
  // clipping (a bound no gradient reaches), no EMA, raw features (its data_bn normalises). Ours
  // differs in one number: data_bn's variance floor (eps), 0.01 instead of 1e-5.
  nlohmann::json base = nlohmann::json::parse(R"({
    "method": "stgcn", "normalise": false,
    "model": {"layers": 10, "heads": 1, "ff": 1, "dropout": 0, "causal": false, "predict_v": false, "x0_head": false,
              "input_variance_floor": 0.01},
    "train": {"lr": 1e-4, "warmup": 1, "batch": 64, "grad_clip": 1e9, "weight_decay": 0.01, "ema": 0,
              "lambda_inter": 0, "label_dropout": 0}
  })");
  base.merge_patch(presets.at(name));
  return base;
}
}  // namespace

Config recognizer_preset(const std::string& name) {
  for (const char* preset : {"tiny", "small", "paper"})
    if (name == preset) {
      Config c = config_from_json(recognizer_overlay(name), "recognizer preset " + name);
      c.name = name;
      return c;
    }
  if (!ends_with(name, ".json"))
    fail_field("config", "unknown recognizer config '" + name + "' (tiny, small, paper, or a .json file)");
  auto merged = recognizer_overlay("paper");
  merged.merge_patch(read_json_file(name));
  Config c = config_from_json(merged, name);
  if (c.method != "stgcn") fail(name, "a recognizer config must have method stgcn");
  return c;
}

// ---------------------------------------------------------------- training

namespace {
class RecognizerMethod : public TrainingMethod {
 public:
  explicit RecognizerMethod(Config config) : config_(std::move(config)) {}
  std::shared_ptr<torch::nn::Module> make_network() const override { return make_stgcn(config_.model).ptr(); }
  // Cross-entropy of the class of each clip pair (x_0 the actor, x_1 the reactor, raw features).
  LossTerms loss(torch::nn::Module& module, const Batch& b, const FeatureStats&) const override {
    auto out = static_cast<STGCNImpl&>(module).forward(b.x_0, b.x_1);
    auto ce = torch::nn::functional::cross_entropy(out.logits, b.labels);
    auto accuracy = (out.logits.argmax(1) == b.labels).to(torch::kFloat32).mean();
    return {ce, {{"cross_entropy", ce}, {"batch_accuracy", accuracy}}};
  }
  bool loss_is_frame_mean() const override { return false; }  // a mean over clip pairs

 private:
  Config config_;
};
}  // namespace

std::unique_ptr<TrainingMethod> make_recognizer_method(const Config& config) {
  return std::make_unique<RecognizerMethod>(config);
}

}  // namespace arflow
