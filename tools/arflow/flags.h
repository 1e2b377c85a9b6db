#pragma once
// Flag groups that several subcommands share, declared once.
#include <string>

#include <CLI/CLI.hpp>

#include "arflow/generate.h"

namespace arflow::cli {

// --smplx NPZ (exact SMPL-X rest joints). `use` says what the skeleton is for.
inline void add_smplx_flag(CLI::App* sub, std::string& path, const std::string& use = "for exact rest joints") {
  sub->add_option("--smplx", path, "SMPLX_NEUTRAL.npz " + use + " (default: arflow's skeleton)");
}
inline void add_device_flag(CLI::App* sub, std::string& device) {
  sub->add_option("--device", device, "cpu or cuda")->check(CLI::IsMember({"cpu", "cuda"}));
}
inline void add_seed_flag(CLI::App* sub, uint64_t& seed, const std::string& fixes = "fixes the random numbers: same seed, same output") {
  sub->add_option("--seed", seed, "random seed: " + fixes);
}
inline void add_skip_bad_flag(CLI::App* sub, bool& skip_bad, const std::string& what = "the dataset") {
  sub->add_flag("--skip-bad", skip_bad, "skip corrupt sequences of " + what + " with a warning instead of failing");
}

// How a trained model generates: sample, eval (and stream, later).
struct SamplingFlags {
  int steps = 5;
  std::string guidance = "none", x0_from = "eq11";
  double beta = 0;
};
inline void add_sampling_flags(CLI::App* sub, SamplingFlags& f) {
  sub->add_option("--steps", f.steps, "Euler steps = network evaluations (the paper uses 5)")->check(CLI::Range(1, 1000));
  sub->add_option("--guidance", f.guidance, "none; re-guid and traditional: planned (the physical-plausibility issue)")
      ->check(CLI::IsMember({"none", "re-guid", "traditional"}));
  sub->add_option("--beta", f.beta, "stochastic sampling strength (Eq. 16; planned, must be 0 for now)");
  sub->add_option("--x0-from", f.x0_from, "forward x1-prediction: x0_hat by Eq. 11 (eq11, the paper's) or from the model's x0 head (head)")
      ->check(CLI::IsMember({"eq11", "head"}));
}
// UserError for what is not available yet; the options for generate_partner.
GenerateOptions generate_options(const SamplingFlags& f, bool reverse);

}  // namespace arflow::cli
