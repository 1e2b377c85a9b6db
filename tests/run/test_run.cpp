// src/run: the run's config.json (its fields, types and defaults).
#include <nlohmann/json.hpp>

#include "arflow/config.h"
#include "arflow/errors.h"
#include "test_helpers.h"

using namespace arflow;

TEST(Config, FieldsMustHaveTheirDefaultsType) {
  for (const char* bad :
       {R"({"model": {"heads": 8.9e111}})", R"({"model": {"layers": "8"}})", R"({"model": {"layers": 2.5}})",
        R"({"model": {"causal": 1}})", R"({"train": {"lr": "fast"}})", R"({"train": {"origin": 3}})",
        R"({"model": {"layers": 4294967297}})", R"({"train": {"vel_joints": "hands"}})",
        R"({"train": {"vel_joints": 1}})"}) {
    EXPECT_THROW(config_from_json(nlohmann::json::parse(bad), "c.json"), UserError) << bad;
  }
  // Whole numbers written as floats, and ints where floats are expected, are fine.
  auto c = config_from_json(nlohmann::json::parse(R"({"model": {"layers": 2.0}, "train": {"ema": 0, "steps": 1e3}})"),
                            "c.json");
  EXPECT_EQ(c.model.layers, 2);
  EXPECT_EQ(c.train.ema, 0.0);
  EXPECT_EQ(c.train.steps, 1000);
}

TEST(Config, TheBridgeIsOffByDefaultRoundTripsAndRefusesWhatItCannotRun) {
  EXPECT_EQ(config_preset("small").bridge_noise, 0.0);  // a run folder without the keys: the paper's path
  auto c = config_from_json(nlohmann::json::parse(R"({"bridge_noise": 0.7, "bridge_correlation": 0.9})"), "c.json");
  EXPECT_EQ(c.bridge_noise, 0.7);
  EXPECT_EQ(config_from_json(to_json(c), "again").bridge_correlation, 0.9);
  EXPECT_EQ(architecture_of(c), architecture_of(Config{}));  // no weight depends on it: a fine-tune may add it
  for (const char* bad :
       {R"({"bridge_noise": -0.1})", R"({"bridge_noise": 11})", R"({"bridge_correlation": 1})",
        R"({"bridge_noise": 1, "model": {"predict_v": true}})", R"({"bridge_noise": 1, "method": "regennet"})"}) {
    EXPECT_THROW(config_from_json(nlohmann::json::parse(bad), "c.json"), UserError) << bad;
  }
}
