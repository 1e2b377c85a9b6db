// Subcommands that work on motion files: info, fk, export; and the not-yet-available ones.
#include <cstdio>
#include <iostream>

#include <nlohmann/json.hpp>
#include <torch/torch.h>

#include "arflow/errors.h"
#include "arflow/npy.h"
#include "arflow/npz.h"
#include "arflow/pair_layout.h"
#include "arflow/render.h"
#include "arflow/skeleton.h"
#include "commands.h"

namespace arflow::cli {

namespace {

using torch::indexing::Slice;

const char* kind_name(MotionKind kind) {
  switch (kind) {
    case MotionKind::Pair: return "pair";
    case MotionKind::PairSamples: return "pair samples";
    case MotionKind::Person: return "one person";
  }
  return "?";
}

// The persons of a checked motion as axis-angle tensors [...,T,56,3], with their names.
std::vector<std::pair<std::string, torch::Tensor>> persons_of(const CheckedMotion& m) {
  if (m.kind == MotionKind::Person) return {{"person", m.data}};
  return {{"actor", m.data.narrow(-1, 0, 3)}, {"reactor", m.data.narrow(-1, 3, 3)}};
}

void run_info(const std::string& path, double fps, bool as_json, const std::string& smplx) {
  auto motion = read_motion_file(path);
  auto skeleton = Skeleton::load(smplx);
  const auto& d = motion.data;
  const int64_t frames = motion.kind == MotionKind::PairSamples ? d.size(1) : d.size(0);
  nlohmann::json out = {{"file", path},
                        {"kind", kind_name(motion.kind)},
                        {"shape", d.sizes().vec()},
                        {"frames", frames},
                        {"seconds", frames / fps}};
  for (const auto& [name, person] : persons_of(motion)) {
    auto joints = person_joints(skeleton, person);                    // [...,T,55,3]
    auto pelvis = joints.select(-2, 0);                           // [...,T,3]
    auto speed = (joints.narrow(-3, 1, frames - 1) - joints.narrow(-3, 0, frames - 1)).norm(2, -1) * fps;
    out[name] = {{"lowest_joint_m", joints.select(-1, 1).min().item<double>()},
                 {"pelvis_height_m", {pelvis.select(-1, 1).min().item<double>(),
                                      pelvis.select(-1, 1).max().item<double>()}},
                 {"root_path_m", frames > 1 ? (pelvis.narrow(-2, 1, frames - 1) - pelvis.narrow(-2, 0, frames - 1))
                                                  .norm(2, -1).sum(-1).mean().item<double>() : 0.0},
                 {"max_joint_speed_m_s", frames > 1 ? speed.max().item<double>() : 0.0}};
  }
  if (as_json) {
    std::cout << out.dump(1) << "\n";
    return;
  }
  std::printf("%s: %s, shape %s, %lld frames (%.2f s at %g fps)\n", path.c_str(), kind_name(motion.kind),
              c10::str(d.sizes()).c_str(), (long long)frames, frames / fps, fps);
  for (const auto& [name, person] : persons_of(motion)) {
    const auto& p = out[name];
    std::printf("  %-8s lowest joint %.3f m, pelvis height %.3f..%.3f m, root path %.2f m, max joint speed %.2f m/s\n",
                name.c_str(), p["lowest_joint_m"].get<double>(), p["pelvis_height_m"][0].get<double>(),
                p["pelvis_height_m"][1].get<double>(), p["root_path_m"].get<double>(),
                p["max_joint_speed_m_s"].get<double>());
  }
}

void run_fk(const std::string& path, const std::string& out_path, const std::string& smplx) {
  auto motion = read_motion_file(path);
  auto skeleton = Skeleton::load(smplx);
  std::vector<torch::Tensor> joints;
  for (const auto& [name, person] : persons_of(motion)) joints.push_back(person_joints(skeleton, person));
  // pairs: [...,T,2,55,3] (actor, reactor); one person: [T,55,3]
  auto result = joints.size() == 1 ? joints[0] : torch::stack(joints, -3);
  write_npy(out_path, result.contiguous());
  std::cerr << "arflow: wrote " << out_path << " " << c10::str(result.sizes()) << "\n";
}

// SMPL-X parameter arrays of one person [T,56,3], as smplx.SMPLX.forward takes them.
NamedArrays smplx_arrays(const torch::Tensor& person, const std::string& prefix) {
  auto rows = [&](int first, int count) {
    return person.index({Slice(), Slice(first, first + count)}).reshape({person.size(0), 3 * count}).contiguous();
  };
  return {{prefix + "global_orient", rows(0, 1)},    {prefix + "body_pose", rows(1, 21)},
          {prefix + "jaw_pose", rows(22, 1)},        {prefix + "leye_pose", rows(23, 1)},
          {prefix + "reye_pose", rows(24, 1)},       {prefix + "left_hand_pose", rows(25, 15)},
          {prefix + "right_hand_pose", rows(40, 15)}, {prefix + "transl", rows(55, 1)}};
}

void run_export(const std::string& path, const std::string& format, const std::string& out_path,
                const std::string& person_choice, int sample) {
  if (format == "bvh") fail("export", "--format bvh is not available yet (planned: issue #5); use --format npz");
  auto motion = read_motion_file(path);
  auto data = motion.data;
  if (motion.kind == MotionKind::PairSamples) {
    if (sample >= data.size(0))
      fail(path, "has " + std::to_string(data.size(0)) + " samples, --sample " + std::to_string(sample) + " does not exist");
    data = data[sample];
  } else if (sample != 0) {
    fail(path, "holds one motion, --sample " + std::to_string(sample) + " does not exist");
  }
  NamedArrays arrays;
  if (motion.kind == MotionKind::Person) {
    arrays = smplx_arrays(data, "");
  } else {
    for (std::string who : {"actor", "reactor"}) {
      if (person_choice != "both" && person_choice != who) continue;
      auto person = data.narrow(-1, who == "actor" ? 0 : 3, 3);
      auto named = smplx_arrays(person, person_choice == "both" ? who + "_" : "");
      arrays.insert(arrays.end(), named.begin(), named.end());
    }
  }
  write_npz(out_path, arrays);
  std::cerr << "arflow: wrote " << out_path << " (" << arrays.size() << " arrays)\n";
}

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

void run_render(const std::string& path, const std::string& out_path, int panels, int sample, const std::string& smplx) {
  if (ends_with(out_path, ".html") || ends_with(out_path, ".gif"))
    fail(out_path, "HTML and GIF rendering are not available yet (planned: issue #5); use a .png contact sheet");
  if (!ends_with(out_path, ".png")) fail(out_path, "--out must end in .png (.html and .gif: planned)");
  auto motion = read_motion_file(path);
  if (motion.kind == MotionKind::Person) fail(path, "render draws pairs [T,56,6] or [K,T,56,6]");
  auto data = motion.data;
  if (motion.kind == MotionKind::PairSamples) {
    if (sample >= data.size(0)) fail(path, "has " + std::to_string(data.size(0)) + " samples, --sample " + std::to_string(sample) + " does not exist");
    data = data[sample];
  }
  contact_sheet(data, Skeleton::load(smplx), panels).write_png(out_path);
  std::cerr << "arflow: wrote " << out_path << "\n";
}

}  // namespace

void register_motion_commands(CLI::App& app, Commands& commands) {
  {
    auto* sub = app.add_subcommand("render", "Draw a pair motion: a PNG contact sheet (side view over top view, actor blue, reactor green); HTML/GIF planned");
    auto path = std::make_shared<std::string>();
    auto out = std::make_shared<std::string>();
    auto panels = std::make_shared<int>(6);
    auto sample = std::make_shared<int>(0);
    auto smplx = std::make_shared<std::string>();
    sub->add_option("--motion", *path, "pair [T,56,6] or samples [K,T,56,6]")->required();
    sub->add_option("--out", *out, "output .png")->required();
    sub->add_option("--panels", *panels, "frames shown, evenly spaced from first to last")->check(CLI::Range(1, 64));
    sub->add_option("--sample", *sample, "which sample of a [K,T,56,6] file (0-based)")->check(CLI::NonNegativeNumber);
    sub->add_option("--smplx", *smplx, "SMPLX_NEUTRAL.npz for exact rest joints (default: arflow's skeleton)");
    commands.push_back({sub, [=] { run_render(*path, *out, *panels, *sample, *smplx); }});
  }
  {
    auto* sub = app.add_subcommand("info", "Check a motion .npy file and print its shape and simple statistics");
    auto path = std::make_shared<std::string>();
    auto fps = std::make_shared<double>(30.0);
    auto json = std::make_shared<bool>(false);
    auto smplx = std::make_shared<std::string>();
    sub->add_option("--motion", *path, "motion file: pair [T,56,6], samples [K,T,56,6] or one person [T,56,3]")->required();
    sub->add_option("--fps", *fps, "frame rate of the motion (for seconds and speeds)")->check(CLI::PositiveNumber);
    sub->add_flag("--json", *json, "print JSON instead of text");
    sub->add_option("--smplx", *smplx, "SMPLX_NEUTRAL.npz for exact rest joints (default: arflow's skeleton)");
    commands.push_back({sub, [=] { run_info(*path, *fps, *json, *smplx); }});
  }
  {
    auto* sub = app.add_subcommand("fk", "Forward kinematics: write world joint positions of a motion file");
    auto path = std::make_shared<std::string>();
    auto out = std::make_shared<std::string>();
    auto smplx = std::make_shared<std::string>();
    sub->add_option("--motion", *path, "motion file: pair [T,56,6], samples [K,T,56,6] or one person [T,56,3]")->required();
    sub->add_option("--out", *out, "output .npy: [T,2,55,3] for a pair (actor, reactor), [K,T,2,55,3] for samples, [T,55,3] for one person; metres")->required();
    sub->add_option("--smplx", *smplx, "SMPLX_NEUTRAL.npz for exact rest joints (default: arflow's skeleton)");
    commands.push_back({sub, [=] { run_fk(*path, *out, *smplx); }});
  }
  {
    auto* sub = app.add_subcommand("export", "Export a motion to SMPL-X parameter arrays (.npz) or BVH");
    auto path = std::make_shared<std::string>();
    auto format = std::make_shared<std::string>("npz");
    auto out = std::make_shared<std::string>();
    auto person = std::make_shared<std::string>("both");
    auto sample = std::make_shared<int>(0);
    sub->add_option("--motion", *path, "motion file: pair [T,56,6], samples [K,T,56,6] or one person [T,56,3]")->required();
    sub->add_option("--format", *format, "npz: arrays global_orient [T,3], body_pose [T,63], jaw/leye/reye_pose [T,3], left/right_hand_pose [T,45], transl [T,3] (what smplx.SMPLX takes); bvh: planned")
        ->check(CLI::IsMember({"npz", "bvh"}));
    sub->add_option("--out", *out, "output path")->required();
    sub->add_option("--person", *person, "actor, reactor, or both (npz: arrays prefixed actor_/reactor_)")
        ->check(CLI::IsMember({"actor", "reactor", "both"}));
    sub->add_option("--sample", *sample, "which sample of a [K,T,56,6] file (0-based)")->check(CLI::NonNegativeNumber);
    commands.push_back({sub, [=] { run_export(*path, *format, *out, *person, *sample); }});
  }
}

void register_planned_commands(CLI::App& app, Commands& commands) {
  struct Planned {
    const char* name;
    const char* description;
    const char* issue;
  };
  const Planned planned[] = {
      {"recognizer", "Train the ST-GCN action recognizer used by eval", "the evaluation issue"},
      {"stream", "Real-time reactions: actor frames on stdin, reaction frames on stdout", "the streaming issue"},
      {"bench", "Latency and throughput benchmarks", "the benchmark issue"},
  };
  for (const auto& p : planned) {
    auto* sub = app.add_subcommand(p.name, std::string(p.description) + " [not available yet]");
    sub->allow_extras();
    std::string name = p.name, issue = p.issue;
    commands.push_back({sub, [name, issue] {
                          fail("", "'arflow " + name + "' is not available yet in this version (planned: " + issue + ")");
                        }});
  }
}

}  // namespace arflow::cli
