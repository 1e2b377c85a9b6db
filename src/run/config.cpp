#include "arflow/config.h"

#include <cmath>
#include <fstream>

#include "arflow/errors.h"
#include "files.h"
#include "json_file.h"

namespace arflow {

nlohmann::json to_json(const Config& c) {
  const auto& m = c.model;
  const auto& t = c.train;
  return {{"name", c.name},
          {"method", c.method},
          {"sigma_min", c.sigma_min},
          {"bridge_noise", c.bridge_noise},
          {"bridge_correlation", c.bridge_correlation},
          {"normalise", c.normalise},
          {"model",
           {{"layers", m.layers},
            {"d_model", m.d_model},
            {"heads", m.heads},
            {"ff", m.ff},
            {"dropout", m.dropout},
            {"max_frames", m.max_frames},
            {"causal", m.causal},
            {"predict_v", m.predict_v},
            {"x0_head", m.x0_head},
            {"num_classes", m.num_classes},
            {"frame_owner_token", m.frame_owner_token},
            {"input_variance_floor", m.input_variance_floor},
            {"sees", m.sees}}},
          {"train",
           {{"lr", t.lr},
            {"warmup", t.warmup},
            {"batch", t.batch},
            {"clip_frames", t.clip_frames},
            {"grad_clip", t.grad_clip},
            {"weight_decay", t.weight_decay},
            {"ema", t.ema},
            {"lambda_inter", t.lambda_inter},
            {"label_dropout", t.label_dropout},
            {"log_every", t.log_every},
            {"save_every", t.save_every},
            {"steps", t.steps},
            {"origin", t.origin},
            {"lambda_place", t.lambda_place},
            {"lambda_vel", t.lambda_vel},
            {"x0_joint_terms", t.x0_joint_terms},
            {"vel_joints", t.vel_joints},
            {"lr_decay_from", t.lr_decay_from},
            {"lr_final", t.lr_final},
            {"lambda_acc", t.lambda_acc},
            {"lambda_plant", t.lambda_plant},
            {"motion_terms_from", t.motion_terms_from}}}};
}

namespace {

// Sizes a hand-edited config.json could make absurd: each in its range, and the network at most
// 1e9 parameters (the paper's is 17.9M), before anything is allocated. UserError otherwise.
void check_sizes(const Config& c, const std::string& where) {
  auto num = [](double v) {  // whole numbers without an exponent
    return v == std::floor(v) && std::fabs(v) < 1e15 ? std::to_string(std::llround(v)) : c10::str(v);
  };
  auto in = [&](const char* field, double v, double lo, double hi) {
    if (!(v >= lo && v <= hi))  // false for NaN
      fail(where, std::string(field) + " must be in [" + num(lo) + ", " + num(hi) + "], got " + num(v));
  };
  const ModelConfig& m = c.model;
  in("model.layers", m.layers, 1, 256);
  in("model.d_model", m.d_model, 1, 16384);
  in("model.heads", m.heads, 1, m.d_model);
  if (m.d_model % m.heads != 0) fail(where, "model.d_model must be divisible by model.heads");
  in("model.ff", m.ff, 1, 131072);
  in("model.max_frames", m.max_frames, 1, 100000);
  in("model.num_classes", m.num_classes, 0, 100000);
  in("model.dropout", m.dropout, 0, 0.99);
  in("model.input_variance_floor", m.input_variance_floor, 1e-12, 1e6);
  const double d = m.d_model, per_layer = 4 * d * d + 2 * d * m.ff;
  const double parameters = m.layers * per_layer + 3.0 * 336 * d + 2 * d * d + (m.num_classes + 1.0) * d;
  if (parameters > 1e9)
    fail(where, "the model would have " + c10::str(std::llround(parameters / 1e6)) + "M parameters (" +
                    c10::str(std::llround(parameters * 4 / 1e9)) + " GB of weights): at most 1000M");
  in("train.batch", c.train.batch, 1, 1 << 20);
  in("train.clip_frames", c.train.clip_frames, 1, m.max_frames);
  in("train.steps", c.train.steps, 0, 1e12);
  in("train.lambda_place", c.train.lambda_place, 0, 1e6);
  in("train.lambda_vel", c.train.lambda_vel, 0, 1e9);
  in("train.lambda_acc", c.train.lambda_acc, 0, 1e9);
  in("train.lambda_plant", c.train.lambda_plant, 0, 1e9);
  in("train.motion_terms_from", c.train.motion_terms_from, 0, 1);
  in("train.lr_decay_from", c.train.lr_decay_from, -1, 1e12);
  in("train.lr_final", c.train.lr_final, 0, 1);
}

// A field's new value, of the type of its default: whole numbers within int for int fields (a
// float like 8.9e111 converted to int is undefined behaviour: found by fuzz_config), numbers for
// floats, booleans, strings. UserError "<where>: <field> must be ..." otherwise.
nlohmann::json checked_value(const nlohmann::json& base, const nlohmann::json& value, const std::string& key,
                             const std::string& where) {
  if (base.is_number_integer()) {
    const bool whole = value.is_number_integer() || (value.is_number_float() && std::isfinite(value.get<double>()) &&
                                                     value.get<double>() == std::floor(value.get<double>()));
    if (!whole) fail(where, key + " must be a whole number, got " + value.dump());
    const double v = value.get<double>();
    if (v < -2147483648.0 || v > 2147483647.0) fail(where, key + " is out of range: " + value.dump());
    return static_cast<int64_t>(v);
  }
  if (base.is_number() && !value.is_number()) fail(where, key + " must be a number, got " + value.dump());
  if (base.is_boolean() && !value.is_boolean()) fail(where, key + " must be true or false, got " + value.dump());
  if (base.is_string() && !value.is_string()) fail(where, key + " must be a string, got " + value.dump());
  if (value.is_number_float() && !std::isfinite(value.get<double>())) fail(where, key + " must be finite");
  return value;
}

}  // namespace

Config config_from_json(const nlohmann::json& j, const std::string& where) {
  // Start from the JSON of the paper preset and overlay what the file gives; unknown keys are errors.
  nlohmann::json merged = to_json(Config{});
  std::function<void(nlohmann::json&, const nlohmann::json&, const std::string&)> overlay =
      [&](nlohmann::json& base, const nlohmann::json& over, const std::string& path) {
        if (!over.is_object()) fail(where, "'" + path + "' must be an object");
        for (auto it = over.begin(); it != over.end(); ++it) {
          const std::string key = path.empty() ? it.key() : path + "." + it.key();
          if (!base.contains(it.key())) fail(where, "unknown config field '" + key + "'");
          if (base[it.key()].is_object())
            overlay(base[it.key()], it.value(), key);
          else
            base[it.key()] = checked_value(base[it.key()], it.value(), key, where);
        }
      };
  overlay(merged, j, "");
  try {
    Config c;
    c.name = merged["name"];
    c.method = merged["method"];
    c.sigma_min = merged["sigma_min"];
    c.bridge_noise = merged["bridge_noise"];
    c.bridge_correlation = merged["bridge_correlation"];
    c.normalise = merged["normalise"];
    auto& m = merged["model"];
    c.model = {
        m["layers"], m["d_model"],   m["heads"],   m["ff"],          m["dropout"],           m["max_frames"],
        m["causal"], m["predict_v"], m["x0_head"], m["num_classes"], m["frame_owner_token"], m["input_variance_floor"],
        m["sees"]};
    auto& t = merged["train"];
    c.train = {t["lr"],
               t["warmup"],
               t["batch"],
               t["clip_frames"],
               t["grad_clip"],
               t["weight_decay"],
               t["ema"],
               t["lambda_inter"],
               t["label_dropout"],
               t["log_every"],
               t["save_every"],
               t["steps"],
               t["origin"],
               t["lambda_place"],
               t["lambda_vel"],
               t["x0_joint_terms"],
               t["vel_joints"],
               t["lr_decay_from"],
               t["lr_final"],
               t["lambda_acc"],
               t["lambda_plant"],
               t["motion_terms_from"]};
    if (c.train.origin != "actor" && c.train.origin != "either") fail(where, "train.origin must be actor or either");
    if (c.model.sees != "pair" && c.model.sees != "actor" && c.model.sees != "reactor")
      fail(where, "model.sees must be pair, actor or reactor");
    if (c.model.sees != "pair" && c.method != "stgcn") fail(where, "model.sees is a recognizer's (method stgcn)");
    if (c.train.vel_joints != "all" && c.train.vel_joints != "root")
      fail(where, "train.vel_joints must be all or root");
    check_sizes(c, where);
    if (c.method != "arflow" && c.method != "regennet" && c.method != "stgcn")
      fail(where, "method must be arflow, regennet or stgcn");
    if (!(c.sigma_min > 0 && c.sigma_min < 1)) fail(where, "sigma_min must be in (0, 1)");
    if (!(c.bridge_noise >= 0 && c.bridge_noise <= 10)) fail(where, "bridge_noise must be in [0, 10]");
    if (!(c.bridge_correlation >= 0 && c.bridge_correlation < 1)) fail(where, "bridge_correlation must be in [0, 1)");
    if (c.bridge_noise > 0 && c.method != "arflow") fail(where, "bridge_noise is ARFlow's path (method arflow)");
    if (c.bridge_noise > 0 && c.model.predict_v)
      fail(where, "bridge_noise needs x1-prediction: the bridge's velocity target is not implemented");
    return c;
  } catch (const nlohmann::json::exception& e) {
    fail(where, std::string("bad config value: ") + e.what());
  }
}

// Presets as overlays on the paper config (App. G: 8 layers, d = 512, 4 heads, ff 1024). `small`
// trains with our placement term (lambda_place 1) and without L_inter: at CPU budgets L_inter makes
// reactors worse, with or without the placement term (docs/records/model_experiments.md, "The canonical frame").
const nlohmann::json& presets() {
  static const nlohmann::json p = nlohmann::json::parse(R"({
    "paper": {},
    "small": {"model": {"layers": 4, "d_model": 192, "heads": 4, "ff": 384},
              "train": {"lr": 4e-4, "warmup": 100, "save_every": 200, "steps": 1500, "origin": "actor",
                        "lambda_inter": 0, "lambda_place": 1}},
    "tiny":  {"model": {"layers": 2, "d_model": 32, "heads": 2, "ff": 64, "max_frames": 300},
              "train": {"lr": 1e-3, "warmup": 5, "batch": 4, "log_every": 5, "save_every": 10, "steps": 20}}
  })");
  return p;
}

Config config_preset(const std::string& name) {
  if (presets().contains(name)) {
    Config c = config_from_json(presets()[name], "preset " + name);
    c.name = name;
    return c;
  }
  if (name.size() > 5 && name.compare(name.size() - 5, 5, ".json") == 0) return read_config_file(name);
  fail_field("config", "unknown config '" + name + "' (tiny, small, paper, or a .json file)");
}

Config read_config_file(const std::string& path) { return config_from_json(read_json_file(path), path); }

nlohmann::json architecture_of(const Config& c) {
  auto j = to_json(c)["model"];
  j.erase("dropout");
  j.erase("input_variance_floor");  // read from config.json at load; no weight depends on it
  if (!c.model.frame_owner_token) j.erase("frame_owner_token");  // as saved before the field existed
  if (c.model.sees == "pair") j.erase("sees");                   // likewise
  j["method"] = c.method;
  j["normalise"] = c.normalise;
  return j;
}

}  // namespace arflow
