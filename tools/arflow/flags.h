#pragma once
// Flag groups that several subcommands share, declared once.
#include <algorithm>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "arflow/checkpoint.h"
#include "arflow/distributed.h"
#include "arflow/errors.h"
#include "arflow/generate.h"
#include "arflow/stream.h"
#include "launcher.h"

namespace arflow::cli {

// The flag of a library field: every option the library names in a UserError (errors.h) is the
// flag of the same name, with dashes ("lambda_foot" -> --lambda-foot).
inline std::string flag_of(const std::string& field) {
  std::string flag = "--" + field;
  std::replace(flag.begin(), flag.end(), '_', '-');
  return flag;
}
// A library error in the command line's words: "--<flag>: <detail>" for a field, else what().
inline std::string cli_message(const UserError& e) {
  return e.field().empty() ? std::string(e.what()) : flag_of(e.field()) + ": " + e.detail();
}

// --smplx NPZ (exact SMPL-X rest joints). `use` says what the skeleton is for.
inline void add_smplx_flag(CLI::App* sub, std::string& path, const std::string& use = "for exact rest joints") {
  sub->add_option("--smplx", path, "SMPLX_NEUTRAL.npz " + use + " (default: arflow's skeleton)");
}
inline void add_device_flag(CLI::App* sub, std::string& device) {
  sub->add_option("--device", device, "cpu or cuda")->check(CLI::IsMember({"cpu", "cuda"}));
}
inline void add_seed_flag(CLI::App* sub, uint64_t& seed,
                          const std::string& fixes = "fixes the random numbers: same seed, same output") {
  sub->add_option("--seed", seed, "random seed: " + fixes);
}
// --roles auto|forward|reverse (what: how this command uses them) and --role-classifier RC.
inline void add_role_flags(CLI::App* sub, std::string& roles, std::string& role_classifier, const std::string& what) {
  sub->add_option("--roles", roles, "role switching (paper App. B.5, docs/roles.md): " + what)
      ->check(CLI::IsMember({"auto", "forward", "reverse"}));
  sub->add_option("--role-classifier", role_classifier,
                  "role classifier run folder (arflow recognizer train --roles), for --roles auto");
}
inline void add_skip_bad_flag(CLI::App* sub, bool& skip_bad, const std::string& what = "the dataset") {
  sub->add_flag("--skip-bad", skip_bad, "skip corrupt sequences of " + what + " with a warning instead of failing");
}

// This process's argv, for the --nproc launcher (main sets it).
inline std::vector<std::string>& command_line() {
  static std::vector<std::string> argv;
  return argv;
}

// Data-parallel training (docs/training.md): --nproc on one machine, or the torchrun environment
// (RANK, WORLD_SIZE, LOCAL_RANK, MASTER_ADDR, MASTER_PORT) / these flags from any launcher.
struct DistributedFlags {
  int nproc = 0, rank = -1, world_size = -1;
  std::string master;
  double timeout_s = 300;
};
inline void add_distributed_flags(CLI::App* sub, DistributedFlags& f) {
  sub->add_option("--nproc", f.nproc,
                  "data parallel on this machine: start N worker processes (Gloo on CPU, NCCL on CUDA), each training "
                  "batch/N of every batch; 0 = one process, or the workers the environment describes")
      ->check(CLI::Range(0, 1024));
  sub->add_option("--rank", f.rank, "this worker's rank, 0..world size - 1 (-1 = RANK from the environment)")
      ->check(CLI::Range(-1, 1 << 20));
  sub->add_option("--world-size", f.world_size,
                  "number of workers in the job (-1 = WORLD_SIZE from the environment, else 1)")
      ->check(CLI::Range(-1, 1 << 20));
  sub->add_option("--master", f.master,
                  "HOST:PORT of rank 0's rendezvous store (default: MASTER_ADDR:MASTER_PORT, else 127.0.0.1:29500)");
  sub->add_option(
      "--dist-timeout", f.timeout_s,
      "seconds every worker may take to arrive, and any collective to complete, before the job stops with an error");
}
// The worker's place in the job; with --nproc, runs the workers instead and ends with their exit code.
inline DistributedOptions distributed_or_launch(const DistributedFlags& f) {
  auto options = distributed_options(f.rank, f.world_size, f.master, f.timeout_s);
  if (f.nproc == 0) return options;
  std::vector<std::string> argv;
  const auto& all = command_line();
  for (size_t i = 0; i < all.size(); ++i) {
    if (all[i] == "--nproc") {
      ++i;
      continue;
    }
    if (all[i].rfind("--nproc=", 0) == 0) continue;
    argv.push_back(all[i]);
  }
  throw ExitWith(launch_workers(f.nproc, argv, options), "");
}

// The config.json of the run that --resume continues in `out`: none for a fresh run (no --resume, or
// no run there yet). UserError for a run of the other kind: a recognizer given to `train`, or a
// generator given to `recognizer train`.
inline std::optional<Config> config_to_resume(const std::string& out, bool resume, bool recognizer) {
  if (!resume || !std::filesystem::is_regular_file(out + "/config.json")) return std::nullopt;
  Config run = read_run_config(out);
  if ((run.method == "stgcn") != recognizer)
    fail(out + "/config.json", recognizer ? "is a generator run (method " + run.method +
                                                "), not a recognizer: continue it with arflow train --resume"
                                          : "is a recognizer run: continue it with arflow recognizer train --resume");
  return run;
}

// How a trained model generates: sample, eval and stream. The values and their defaults are the
// library's SamplingSettings (generate.h); the options tell a default from a given value.
struct SamplingFlags : SamplingSettings {
  std::string weights = "fp32";  // --weights (model.h's WeightFormat)
  CLI::Option *guidance_flag = nullptr, *beta_flag = nullptr, *beta_correlation_flag = nullptr,
              *smoothing_flag = nullptr, *foot_lock_flag = nullptr;
};
inline void add_sampling_flags(CLI::App* sub, SamplingFlags& f) {
  sub->add_option("--weights", f.weights,
                  "G's weights: fp32 as trained, or int8: each linear layer rounded per output row (streaming reads "
                  "the int8 bytes, a quarter of fp32's; offline sampling computes the same rounded model in fp32)")
      ->check(CLI::IsMember({"fp32", "int8"}))
      ->capture_default_str();
  sub->add_option("--steps", f.steps, "Euler steps = network evaluations (the paper uses 5)")
      ->check(CLI::Range(1, 1000));
  f.guidance_flag = sub->add_option("--guidance", f.guidance,
                                    "re-guid: push the predicted partner out of the known person's body, then "
                                    "reproject toward the true start (Alg. 2, the paper's); traditional: the gradient "
                                    "through the network added after each Euler step (Alg. 1, slower); none")
                        ->check(CLI::IsMember({"none", "re-guid", "traditional"}));
  sub->add_option("--lambda-pene", f.lambda_pene, "guidance strength lambda_pene (Eq. 13), 0 or more");
  sub->add_option("--zeta", f.zeta,
                  "safe distance of the penetration loss, in units of 0.1 m: body surfaces closer than zeta x 0.1 m "
                  "are pushed apart (Eq. 10), 0 or more");
  sub->add_option("--zeta-touch", f.zeta_touch,
                  "ours, not the paper's: the safe distance where a forearm or hand of either person is involved, same "
                  "units as --zeta; 0 lets hands rest on the other body (a hug, a handshake) and still pushes them out "
                  "of it; -1 = --zeta's value (the paper's one safe distance)");
  sub->add_option("--w", f.w,
                  "re-guid: weight of the predicted start against the true one (Eq. 14), in [0,1]; 1 = no correction");
  sub->add_option("--lambda-foot", f.lambda_foot,
                  "weight of the foot-slide term in the guidance loss (App. D.4; the paper uses 0.5), 0 or more");
  f.beta_flag = sub->add_option("--beta", f.beta,
                                "stochastic sampling: share of each step's direction that is random (Eq. 16-17), in "
                                "[0,1]; 0 = deterministic. Works with any --guidance");
  f.beta_correlation_flag =
      sub->add_option("--beta-correlation", f.beta_correlation,
                      "ours, not the paper's: correlation of --beta's random direction from one frame to the next, in "
                      "[0,1]; 0 = a fresh direction every frame (white noise, which shakes the generated person); 0.97 "
                      "keeps the diversity and not the shake (docs/model.md)");
  f.smoothing_flag =
      sub->add_option("--smoothing", f.smoothing,
                      "ours, not the paper's: each output frame is S x the previous output frame + (1 - S) x the "
                      "network's, in [0,1) (0 = off): a causal smoothing that takes the generated person's "
                      "frame-to-frame shake, at a delay of S/(1-S) frames on steady motion; it needs no future "
                      "frame, so stream and serve give sample's frames (docs/model.md)")
          ->check(CLI::Range(0.0, 0.999));
  f.foot_lock_flag =
      sub->add_option("--foot-lock", f.foot_lock,
                      "ours, not the paper's: on holds a generated foot where it stands while it touches the floor "
                      "(the known person's) in two frames running, and bends that leg's hip and knee to reach it "
                      "(two-bone IK; the root and the rest of the body stay where the network put them); a hold "
                      "moves a foot at most 0.25 m, and fades over a few frames when the foot lifts. Causal, like "
                      "--smoothing: stream and serve give sample's frames (docs/physics.md)")
          ->transform(
              CLI::CheckedTransformer(std::map<std::string, bool>{{"on", true}, {"off", false}}, CLI::ignore_case))
          ->default_str("off");
  sub->add_option("--guidance-per-step", f.guidance_per_step_scaled,
                  "ours, not the paper's: scaled (the default) gives each Euler step its share of a 5-step "
                  "sampling's correction (the push times step/0.2, w to the power step/0.2, beta times "
                  "sqrt(step/0.2)), so that more --steps do not push harder; whole applies them at every step, as the "
                  "paper's Alg. 2 does (docs/physics.md)")
      ->transform(
          CLI::CheckedTransformer(std::map<std::string, bool>{{"scaled", true}, {"whole", false}}, CLI::ignore_case))
      ->default_str("scaled");
  sub->add_option("--x0-from", f.x0_from,
                  "forward x1-prediction: x0_hat by Eq. 11 (eq11, the paper's) or from the model's x0 head (head)")
      ->check(CLI::IsMember({"eq11", "head"}));
}
// The defaults a model asks for, where --guidance / --beta / --beta-correlation / --smoothing / --foot-lock were
// not given
// (fit_sampling_to_run, generate.h: the run's sampling.json, or none and 0 for the diffusion
// baseline), said in one line on stderr.
void fit_sampling_to_model(GenerateOptions& g, const SamplingFlags& f, const Config& model,
                           const std::string& model_dir);

// The flags of a streamed session, which stream and serve share (stream.h's StreamOptions).
struct SessionFlags {
  std::string model, device = "cpu", smplx;
  SamplingFlags sampling;
  int64_t context = 0, fade = StreamOptions{}.fade;
  int label = -1;
  bool reverse = false;
  uint64_t seed = 0;
};
// The model's streaming engine (--weights) and each session's options `o` from the flags, the run's
// sampling.json filling what they leave (fit_sampling_to_model).
std::shared_ptr<StreamEngine> load_session_engine(const SessionFlags& f, StreamOptions& o);

}  // namespace arflow::cli
