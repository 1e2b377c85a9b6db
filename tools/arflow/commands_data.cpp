// Subcommands for datasets: synth (write the synthetic benchmark), data (inspect a dataset file).
#include <cstdio>
#include <iostream>
#include <map>

#include <nlohmann/json.hpp>

#include "arflow/dataset.h"
#include "arflow/errors.h"
#include "arflow/npy.h"
#include "commands.h"
#include "flags.h"
#include "synth.h"

namespace arflow::cli {

namespace {

void run_data_info(const std::string& path, const std::string& flavour, bool skip_bad, bool as_json,
                   const std::string& key, const std::string& out_path) {
  auto data = read_dataset(path, parse_flavour(flavour), skip_bad);
  if (!key.empty()) {
    if (out_path.empty()) fail("data", "--key needs --out PAIR.npy");
    const auto& s = find_sequence(data, key);
    write_npy(out_path, s.motion);
    std::cerr << "arflow: wrote " << out_path << " (" << key << ", class " << data.classes[s.label] << ")\n";
    return;
  }
  std::map<int, int> per_class;
  int64_t frames_min = INT64_MAX, frames_max = 0, frames_sum = 0;
  for (const auto& s : data.sequences) {
    per_class[s.label]++;
    const int64_t T = s.motion.size(0);
    frames_min = std::min(frames_min, T);
    frames_max = std::max(frames_max, T);
    frames_sum += T;
  }
  nlohmann::json out = {
      {"file", path},
      {"flavour", flavour_name(data.flavour)},
      {"sequences", data.sequences.size()},
      {"classes", data.classes},
      {"frames", {{"min", frames_min}, {"max", frames_max}, {"mean", double(frames_sum) / data.sequences.size()}}}};
  for (const auto& [label, count] : per_class) out["per_class"][data.classes[label]] = count;
  if (as_json) {
    std::cout << out.dump(1) << "\n";
    return;
  }
  std::printf("%s: %s flavour, %zu sequences, %zu classes, frames %lld..%lld (mean %.1f)\n", path.c_str(),
              flavour_name(data.flavour), data.sequences.size(), data.classes.size(), (long long)frames_min,
              (long long)frames_max, double(frames_sum) / data.sequences.size());
  for (const auto& [label, count] : per_class) std::printf("  %-14s %d\n", data.classes[label].c_str(), count);
}

}  // namespace

void register_data_commands(CLI::App& app, Commands& commands) {
  {
    auto* sub = app.add_subcommand("synth",
                                   "Write the synthetic two-person interaction benchmark: DIR/synth_train.h5 and "
                                   "DIR/synth_test.h5 (ReGenNet layout; see docs/synthetic_benchmark.md)");
    auto out = std::make_shared<std::string>();
    auto train = std::make_shared<int64_t>(4000);
    auto test = std::make_shared<int64_t>(1000);
    auto options = std::make_shared<SynthOptions>();
    sub->add_option("--out", *out, "output folder (created if missing)")->required();
    sub->add_option("--train", *train, "training sequences (classes balanced)")->check(CLI::PositiveNumber);
    sub->add_option("--test", *test, "test sequences (disjoint seeds)")->check(CLI::PositiveNumber);
    sub->add_option("--frames", options->frames, "frames per sequence (60 as NTU120-AS, 150 as Chi3D-AS)")
        ->check(CLI::Range(2, 100000));
    sub->add_option("--fps", options->fps, "frame rate")->check(CLI::PositiveNumber);
    sub->add_option("--seed", options->seed, "random seed: the same seed writes the same files");
    auto roles = std::make_shared<bool>(false);
    sub->add_flag("--role-switching", *roles,
                  "write DIR/roles_train.h5 and DIR/roles_test.h5 instead: 3 or 4 segments of --frames frames each in "
                  "which the acting person alternates, with the per-frame role annotation (attributes first_actor, "
                  "segment_frames; docs/synthetic_benchmark.md)");
    commands.push_back({sub, [=] {
                          const std::string name = *roles ? "roles" : "synth";
                          if (*roles)
                            write_role_switching_dataset(*out, *train, *test, *options);
                          else
                            write_synth_dataset(*out, *train, *test, *options);
                          std::cerr << "arflow: wrote " << *out << "/" << name << "_train.h5 (" << *train << ") and "
                                    << *out << "/" << name << "_test.h5 (" << *test << ")\n";
                        }});
  }
  {
    auto* sub =
        app.add_subcommand("data", "Check a dataset file (.h5, ReGenNet layout) and print its sequences per class");
    auto path = std::make_shared<std::string>();
    auto flavour = std::make_shared<std::string>("auto");
    auto skip_bad = std::make_shared<bool>(false);
    auto json = std::make_shared<bool>(false);
    sub->add_option("--data", *path, "dataset file: NTU120-AS, Chi3D-AS or synth .h5")->required();
    sub->add_option("--flavour", *flavour,
                    "how labels are read from keys (as ReGenNet's feeders): auto, ntu (A001..A026 after the last 'A'), "
                    "chi3d (_<0..7> after the last '_'), synth (N<i>A<c> + 'classes' attribute)")
        ->check(CLI::IsMember({"auto", "ntu", "chi3d", "synth"}));
    add_skip_bad_flag(sub, *skip_bad);
    sub->add_flag("--json", *json, "print JSON");
    auto key = std::make_shared<std::string>();
    auto out = std::make_shared<std::string>();
    sub->add_option("--key", *key, "write this sequence to --out as a pair .npy [T,56,6]");
    sub->add_option("--out", *out, "output .npy for --key");
    commands.push_back({sub, [=] { run_data_info(*path, *flavour, *skip_bad, *json, *key, *out); }});
  }
}

}  // namespace arflow::cli
