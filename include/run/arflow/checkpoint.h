#pragma once
// Run folders and checkpoints, for any torch::nn::Module: RUN/config.json (the Config), RUN/model.pt
// (named modules, optimizer, step, RNG, feature statistics and the architecture record it was
// written with). Training writes them (train.h); every trained method loads them from here.
#include <string>
#include <vector>

#include <torch/torch.h>

#include "arflow/config.h"
#include "arflow/pair_layout.h"

namespace arflow {

struct NamedModule {
  std::string name;           // "model", "ema", ...
  torch::nn::Module* module;  // written from / read into
  bool required = true;       // loading: a missing optional module is reported, not an error
};

// Writes the checkpoint atomically (a crash leaves the previous one). optimizer may be null.
void save_checkpoint(const std::string& path, const Config& config, const std::vector<NamedModule>& modules,
                     torch::optim::Optimizer* optimizer, const FeatureStats& stats, int64_t step);

struct CheckpointInfo {
  int64_t step = 0;
  FeatureStats stats;
  std::vector<std::string> loaded;  // names of the modules found and loaded
};
// Reads a checkpoint into the modules (and optimizer, if not null; the global CPU RNG when
// restore_rng). UserError "<path>: ..." for a missing, corrupt or other-architecture file.
CheckpointInfo load_checkpoint(const std::string& path, const Config& config, const std::vector<NamedModule>& modules,
                               torch::optim::Optimizer* optimizer, bool restore_rng);

// RUN/config.json, checked (UserError naming the file).
Config read_run_config(const std::string& dir);

torch::Device parse_device(const std::string& device);  // "cpu" | "cuda" (UserError if unusable)

}  // namespace arflow
