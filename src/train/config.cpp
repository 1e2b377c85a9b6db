#include "arflow/config.h"

#include <fstream>

#include "arflow/errors.h"
#include "arflow/files.h"

namespace arflow {

nlohmann::json to_json(const Config& c) {
  const auto& m = c.model;
  const auto& t = c.train;
  return {{"name", c.name},
          {"method", c.method},
          {"sigma_min", c.sigma_min},
          {"normalise", c.normalise},
          {"model", {{"layers", m.layers}, {"d_model", m.d_model}, {"heads", m.heads}, {"ff", m.ff},
                     {"dropout", m.dropout}, {"max_frames", m.max_frames}, {"causal", m.causal},
                     {"predict_v", m.predict_v}, {"x0_head", m.x0_head}, {"num_classes", m.num_classes}}},
          {"train", {{"lr", t.lr}, {"warmup", t.warmup}, {"batch", t.batch}, {"clip_frames", t.clip_frames},
                     {"grad_clip", t.grad_clip}, {"weight_decay", t.weight_decay}, {"ema", t.ema},
                     {"lambda_inter", t.lambda_inter}, {"label_dropout", t.label_dropout},
                     {"log_every", t.log_every}, {"save_every", t.save_every}, {"steps", t.steps}, {"origin", t.origin}}}};
}

Config config_from_json(const nlohmann::json& j, const std::string& where) {
  // Start from the JSON of the paper preset and overlay what the file gives; unknown keys are errors.
  nlohmann::json merged = to_json(Config{});
  std::function<void(nlohmann::json&, const nlohmann::json&, const std::string&)> overlay =
      [&](nlohmann::json& base, const nlohmann::json& over, const std::string& path) {
        if (!over.is_object()) fail(where, "'" + path + "' must be an object");
        for (auto it = over.begin(); it != over.end(); ++it) {
          const std::string key = path.empty() ? it.key() : path + "." + it.key();
          if (!base.contains(it.key())) fail(where, "unknown config field '" + key + "'");
          if (base[it.key()].is_object()) overlay(base[it.key()], it.value(), key);
          else base[it.key()] = it.value();
        }
      };
  overlay(merged, j, "");
  try {
    Config c;
    c.name = merged["name"];
    c.method = merged["method"];
    c.sigma_min = merged["sigma_min"];
    c.normalise = merged["normalise"];
    auto& m = merged["model"];
    c.model = {m["layers"], m["d_model"], m["heads"], m["ff"], m["dropout"], m["max_frames"],
               m["causal"], m["predict_v"], m["x0_head"], m["num_classes"]};
    auto& t = merged["train"];
    c.train = {t["lr"], t["warmup"], t["batch"], t["clip_frames"], t["grad_clip"], t["weight_decay"], t["ema"],
               t["lambda_inter"], t["label_dropout"], t["log_every"], t["save_every"], t["steps"], t["origin"]};
    if (c.train.origin != "actor" && c.train.origin != "either") fail(where, "train.origin must be actor or either");
    if (c.model.d_model % c.model.heads != 0) fail(where, "model.d_model must be divisible by model.heads");
    if (c.model.layers < 1 || c.model.d_model < 1 || c.model.ff < 1) fail(where, "model sizes must be positive");
    if (c.method != "arflow" && c.method != "regennet") fail(where, "method must be arflow or regennet");
    if (!(c.sigma_min > 0 && c.sigma_min < 1)) fail(where, "sigma_min must be in (0, 1)");
    return c;
  } catch (const nlohmann::json::exception& e) {
    fail(where, std::string("bad config value: ") + e.what());
  }
}

// Presets as overlays on the paper config (App. G: 8 layers, d = 512, 4 heads, ff 1024). `small`
// trains without L_inter: at CPU budgets it pulls the near-constant 6D features off the rotation
// manifold and forward sampling diverges (docs/model.md, "L_inter and the constant features").
const nlohmann::json& presets() {
  static const nlohmann::json p = nlohmann::json::parse(R"({
    "paper": {},
    "small": {"model": {"layers": 4, "d_model": 192, "heads": 4, "ff": 384},
              "train": {"lr": 4e-4, "warmup": 100, "save_every": 200, "steps": 1500, "origin": "either",
                        "lambda_inter": 0}},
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
  fail("--config", "unknown config '" + name + "' (tiny, small, paper, or a .json file)");
}

Config read_config_file(const std::string& path) {
  require_readable(path);
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(read_file_bytes(path));
  } catch (const nlohmann::json::exception& e) {
    fail(path, std::string("not valid JSON: ") + e.what());
  }
  return config_from_json(j, path);
}

nlohmann::json architecture_of(const Config& c) {
  auto j = to_json(c)["model"];
  j.erase("dropout");
  j["method"] = c.method;
  j["normalise"] = c.normalise;
  return j;
}

}  // namespace arflow
