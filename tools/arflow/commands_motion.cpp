// Subcommands that work on motion files: info, fk, render, export; and the not-yet-available ones.
#include <cstdio>
#include <iostream>

#include <nlohmann/json.hpp>
#include <torch/torch.h>

#include "arflow/bvh.h"
#include "arflow/errors.h"
#include "arflow/motion_file.h"
#include "arflow/npy.h"
#include "arflow/npz.h"
#include "arflow/pair_layout.h"
#include "arflow/render.h"
#include "arflow/retarget.h"
#include "arflow/skeleton.h"
#include "commands.h"
#include "files.h"
#include "flags.h"

namespace arflow::cli {

namespace {

const char* kind_name(MotionKind kind) {
  switch (kind) {
    case MotionKind::Pair:
      return "pair";
    case MotionKind::PairSamples:
      return "pair samples";
    case MotionKind::Person:
      return "one person";
  }
  return "?";
}

// The persons of a checked motion as axis-angle tensors [...,T,56,3], with their names.
std::vector<std::pair<std::string, torch::Tensor>> persons_of(const CheckedMotion& m) {
  if (m.kind == MotionKind::Person) return {{"person", m.data}};
  return {{"actor", m.data.narrow(-1, 0, 3)}, {"reactor", m.data.narrow(-1, 3, 3)}};
}

struct RetargetFlags {
  std::string in, out, map, smplx;
  double fps = 30;
};

void run_retarget(const RetargetFlags& f) {
  const auto skeleton = load_skeleton(f.smplx);
  RetargetOptions options;
  options.fps = f.fps;
  if (!f.map.empty()) options.map = read_retarget_map(f.map);
  const BvhClip clip = parse_bvh_clip(read_file_bytes(f.in), f.in);
  for (const auto& w : clip.warnings) std::cerr << "arflow: warning: " << w << "\n";
  const auto result = retarget_bvh(clip, skeleton, options, f.in);
  write_npy(f.out, result.person);
  std::cerr << "arflow: " << f.in << ": " << result.report.describe() << "\n";
  std::cerr << "arflow: wrote " << f.out << " " << c10::str(result.person.sizes()) << "\n";
}

void run_info(const std::string& path, double fps_flag, bool as_json, const std::string& smplx) {
  auto skeleton = load_skeleton(smplx);
  auto motion = read_motion_file(path, skeleton);
  const double fps = fps_flag > 0 ? fps_flag : motion.fps > 0 ? motion.fps : kMotionFps;
  const auto& d = motion.data;
  const int64_t frames = motion.kind == MotionKind::PairSamples ? d.size(1) : d.size(0);
  nlohmann::json out = {{"file", path},
                        {"kind", kind_name(motion.kind)},
                        {"shape", d.sizes().vec()},
                        {"frames", frames},
                        {"seconds", frames / fps}};
  if (!motion.detected.empty()) out["retargeted"] = motion.detected;
  for (const auto& [name, person] : persons_of(motion)) {
    auto joints = person_joints(skeleton, person);  // [...,T,55,3]
    auto pelvis = joints.select(-2, 0);             // [...,T,3]
    auto speed = (joints.narrow(-3, 1, frames - 1) - joints.narrow(-3, 0, frames - 1)).norm(2, -1) * fps;
    out[name] = {
        {"lowest_joint_m", joints.select(-1, 1).min().item<double>()},
        {"pelvis_height_m", {pelvis.select(-1, 1).min().item<double>(), pelvis.select(-1, 1).max().item<double>()}},
        {"root_path_m", frames > 1 ? (pelvis.narrow(-2, 1, frames - 1) - pelvis.narrow(-2, 0, frames - 1))
                                         .norm(2, -1)
                                         .sum(-1)
                                         .mean()
                                         .item<double>()
                                   : 0.0},
        {"max_joint_speed_m_s", frames > 1 ? speed.max().item<double>() : 0.0}};
  }
  if (as_json) {
    std::cout << out.dump(1) << "\n";
    return;
  }
  std::printf("%s: %s, shape %s, %lld frames (%.2f s at %g fps)\n", path.c_str(), kind_name(motion.kind),
              c10::str(d.sizes()).c_str(), (long long)frames, frames / fps, fps);
  if (!motion.detected.empty()) std::printf("  %s\n", motion.detected.c_str());
  for (const auto& [name, person] : persons_of(motion)) {
    const auto& p = out[name];
    std::printf("  %-8s lowest joint %.3f m, pelvis height %.3f..%.3f m, root path %.2f m, max joint speed %.2f m/s\n",
                name.c_str(), p["lowest_joint_m"].get<double>(), p["pelvis_height_m"][0].get<double>(),
                p["pelvis_height_m"][1].get<double>(), p["root_path_m"].get<double>(),
                p["max_joint_speed_m_s"].get<double>());
  }
}

void run_fk(const std::string& path, const std::string& out_path, const std::string& smplx) {
  auto skeleton = load_skeleton(smplx);
  auto motion = read_motion_file(path, skeleton);
  // pairs: [...,T,2,55,3] (actor, reactor); one person: [T,55,3]
  auto result =
      motion.kind == MotionKind::Person ? person_joints(skeleton, motion.data) : pair_joints(skeleton, motion.data);
  write_npy(out_path, result.contiguous());
  std::cerr << "arflow: wrote " << out_path << " " << c10::str(result.sizes()) << "\n";
}

// The one pair [T,56,6] (or person [T,56,3]) of a checked motion: sample `sample` of a samples file.
torch::Tensor pick_sample(const CheckedMotion& motion, const std::string& path, int sample) {
  if (motion.kind == MotionKind::PairSamples) {
    if (sample >= motion.data.size(0))
      fail(path, "has " + std::to_string(motion.data.size(0)) + " samples, --sample " + std::to_string(sample) +
                     " does not exist");
    return motion.data[sample];
  }
  if (sample != 0) fail(path, "holds one motion, --sample " + std::to_string(sample) + " does not exist");
  return motion.data;
}

// PATH.bvh -> PATH_<who>.bvh
std::string with_suffix(const std::string& path, const std::string& who) {
  const bool bvh = ends_with(path, ".bvh");
  return (bvh ? path.substr(0, path.size() - 4) : path) + "_" + who + ".bvh";
}

struct ExportFlags {
  std::string path, format = "npz", out, person = "both", smplx;
  int sample = 0;
  double fps = 0;  // 0: the input's own (a .bvh's), else kMotionFps
};

void run_export(const ExportFlags& f) {
  auto skeleton = load_skeleton(f.smplx);
  auto motion = read_motion_file(f.path, skeleton);
  const double fps = f.fps > 0 ? f.fps : motion.fps > 0 ? motion.fps : kMotionFps;
  auto data = pick_sample(motion, f.path, f.sample);
  std::vector<std::pair<std::string, torch::Tensor>> persons;  // (name, [T,56,3])
  if (motion.kind == MotionKind::Person) {
    persons.push_back({"", data});
  } else {
    for (std::string who : {"actor", "reactor"})
      if (f.person == "both" || f.person == who) persons.push_back({who, data.narrow(-1, who == "actor" ? 0 : 3, 3)});
  }
  if (f.format == "bvh") {
    if (!ends_with(f.out, ".bvh")) fail(f.out, "--format bvh writes a .bvh file: give --out NAME.bvh");
    for (const auto& [who, person] : persons) {
      const std::string out = persons.size() > 1 ? with_suffix(f.out, who) : f.out;
      write_bvh(out, person, skeleton, fps);
      std::cerr << "arflow: wrote " << out << " (" << person.size(0) << " frames at " << fps << " fps)\n";
    }
    return;
  }
  const auto arrays = smplx_arrays_of(data, f.person);
  write_npz(f.out, arrays);
  std::cerr << "arflow: wrote " << f.out << " (" << arrays.size() << " arrays)\n";
}

struct RenderFlags {
  std::vector<std::string> paths;
  std::string out, smplx, title;
  int panels = 6, sample = 0, width = 480, height = 360;
  double fps = kMotionFps;
};

void run_render(const RenderFlags& f) {
  const bool html = ends_with(f.out, ".html"), gif = ends_with(f.out, ".gif"), png = ends_with(f.out, ".png");
  if (!html && !gif && !png) fail(f.out, "--out must end in .html (viewer), .gif (animation) or .png (contact sheet)");
  if (!html && f.paths.size() > 1)
    fail(f.out, "a .gif or .png shows one motion: give one --motion (the viewer takes several)");
  auto skeleton = load_skeleton(f.smplx);
  std::vector<ViewerMotion> motions;  // the pairs to show, named
  for (const auto& path : f.paths) {
    auto motion = read_motion_file(path, skeleton);
    if (motion.kind == MotionKind::Person) fail(path, "render draws pairs [T,56,6] or [K,T,56,6]");
    const std::string name = path.substr(path.find_last_of('/') + 1);
    if (html && motion.kind == MotionKind::PairSamples) {
      for (int64_t k = 0; k < motion.data.size(0); ++k)
        motions.push_back({name + " · sample " + std::to_string(k), motion.data[k]});
    } else {
      motions.push_back({name, pick_sample(motion, path, f.sample)});
    }
  }
  if (html) {
    write_viewer(f.out, motions, skeleton, f.fps, f.title.empty() ? motions[0].name : f.title);
    std::cerr << "arflow: wrote " << f.out << " (" << motions.size() << (motions.size() == 1 ? " motion" : " motions")
              << "; open it in a browser)\n";
  } else if (gif) {
    write_gif(f.out, motions[0].pair, skeleton, GifOptions{f.fps, f.width, f.height});
    std::cerr << "arflow: wrote " << f.out << " (" << motions[0].pair.size(0) << " frames)\n";
  } else {
    contact_sheet(motions[0].pair, skeleton, f.panels).write_png(f.out);
    std::cerr << "arflow: wrote " << f.out << "\n";
  }
}

}  // namespace

void register_motion_commands(CLI::App& app, Commands& commands) {
  {
    auto* sub = app.add_subcommand("render",
                                   "Draw pair motions: a self-contained HTML viewer (.html), an animated GIF (.gif) or "
                                   "a PNG contact sheet (.png); actor blue, reactor green");
    auto f = std::make_shared<RenderFlags>();
    sub->add_option("--motion", f->paths,
                    "pair [T,56,6] or samples [K,T,56,6] (.npy); repeat it to put several files in one viewer, where "
                    "every sample is selectable")
        ->required();
    sub->add_option("--out", f->out,
                    "output: .html (viewer: play/pause, scrub bar, speed, orbit camera, frame counter, penetrating "
                    "frames in red), .gif (animation from a fixed camera) or .png (side view over top view)")
        ->required();
    sub->add_option("--fps", f->fps, "frame rate of the motion (playback speed of the viewer and the GIF)")
        ->check(CLI::Range(1.0, 1000.0));
    sub->add_option("--sample", f->sample,
                    "which sample of a [K,T,56,6] file a .gif or .png shows (0-based; the viewer shows all)")
        ->check(CLI::NonNegativeNumber);
    sub->add_option("--panels", f->panels, ".png: frames shown, evenly spaced from first to last")
        ->check(CLI::Range(1, 64));
    sub->add_option("--width", f->width, ".gif: width in pixels")->check(CLI::Range(16, 4096));
    sub->add_option("--height", f->height, ".gif: height in pixels")->check(CLI::Range(16, 4096));
    sub->add_option("--title", f->title, ".html: the viewer's title (default: the first file's name)");
    add_smplx_flag(sub, f->smplx);
    commands.push_back({sub, [=] { run_render(*f); }});
  }
  {
    auto* sub = app.add_subcommand("info",
                                   "Check a motion file (.npy, or a .bvh of any skeleton) and print its shape, simple "
                                   "statistics and, for a retargeted BVH, what was detected");
    auto path = std::make_shared<std::string>();
    auto fps = std::make_shared<double>(0.0);
    auto json = std::make_shared<bool>(false);
    auto smplx = std::make_shared<std::string>();
    sub->add_option("--motion", *path,
                    "motion file: pair [T,56,6], samples [K,T,56,6] or one person [T,56,3] (.npy), or one person .bvh "
                    "(any skeleton: retargeted to SMPL-X, see arflow retarget)")
        ->required();
    sub->add_option("--fps", *fps, "frame rate of the motion, for seconds and speeds (default: a .bvh's own, else 30)")
        ->check(CLI::PositiveNumber);
    sub->add_flag("--json", *json, "print JSON instead of text");
    add_smplx_flag(sub, *smplx);
    commands.push_back({sub, [=] { run_info(*path, *fps, *json, *smplx); }});
  }
  {
    auto* sub = app.add_subcommand(
        "retarget",
        "Turn anyone's BVH (CMU, Mixamo, Biovision, SMPL names, or your own with --map) into one SMPL-X person .npy "
        "[T,56,3] at the model's frame rate (docs/io.md, Real motion capture)");
    auto f = std::make_shared<RetargetFlags>();
    sub->add_option("--in", f->in, "the .bvh file")->required();
    sub->add_option("--out", f->out, "output .npy: one person [T,56,3], SMPL-X axis-angle + translation")->required();
    sub->add_option("--map", f->map,
                    "JSON {\"smplx_joint\": \"file joint\", ...} over the detected convention's names, for a skeleton "
                    "arflow does not know (joint names: docs/io.md)");
    sub->add_option("--fps", f->fps, "the output's frame rate (the models are trained at 30)")
        ->check(CLI::Range(1.0, 1000.0))
        ->capture_default_str();
    add_smplx_flag(sub, f->smplx);
    commands.push_back({sub, [=] { run_retarget(*f); }});
  }
  {
    auto* sub = app.add_subcommand("fk", "Forward kinematics: write world joint positions of a motion file");
    auto path = std::make_shared<std::string>();
    auto out = std::make_shared<std::string>();
    auto smplx = std::make_shared<std::string>();
    sub->add_option("--motion", *path,
                    "motion file: pair [T,56,6], samples [K,T,56,6] or one person [T,56,3] (.npy), or one person .bvh "
                    "(any skeleton: retargeted to SMPL-X, see arflow retarget)")
        ->required();
    sub->add_option("--out", *out,
                    "output .npy: [T,2,55,3] for a pair (actor, reactor), [K,T,2,55,3] for samples, [T,55,3] for one "
                    "person; metres")
        ->required();
    add_smplx_flag(sub, *smplx);
    commands.push_back({sub, [=] { run_fk(*path, *out, *smplx); }});
  }
  {
    auto* sub = app.add_subcommand(
        "export", "Export a motion to SMPL-X parameter arrays (.npz) or BVH (Blender, Unity, MotionBuilder)");
    auto f = std::make_shared<ExportFlags>();
    sub->add_option("--motion", f->path,
                    "motion file: pair [T,56,6], samples [K,T,56,6] or one person [T,56,3] (.npy or .bvh)")
        ->required();
    sub->add_option("--format", f->format,
                    "npz: arrays global_orient [T,3], body_pose [T,63], jaw/leye/reye_pose [T,3], left/right_hand_pose "
                    "[T,45], transl [T,3] (what smplx.SMPLX takes); bvh: the SMPL-X hierarchy with rest offsets in "
                    "metres, root position + ZXY Euler channels in degrees")
        ->check(CLI::IsMember({"npz", "bvh"}));
    sub->add_option("--out", f->out,
                    "output path (bvh with both persons: NAME.bvh becomes NAME_actor.bvh and NAME_reactor.bvh)")
        ->required();
    sub->add_option("--person", f->person,
                    "actor, reactor, or both (npz: arrays prefixed actor_/reactor_; bvh: one file each)")
        ->check(CLI::IsMember({"actor", "reactor", "both"}));
    sub->add_option("--sample", f->sample, "which sample of a [K,T,56,6] file (0-based)")
        ->check(CLI::NonNegativeNumber);
    sub->add_option("--fps", f->fps, "bvh: frame rate written as Frame Time (default: a .bvh input's own, else 30)")
        ->check(CLI::Range(1.0, 1000.0));
    add_smplx_flag(sub, f->smplx, "for the bvh rest offsets (its exact rest joints)");
    commands.push_back({sub, [=] { run_export(*f); }});
  }
}

}  // namespace arflow::cli
