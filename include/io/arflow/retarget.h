#pragma once
// Any person's BVH onto the SMPL-X skeleton (docs/io.md, "Real motion capture"): CMU's cgspeed
// conversion, Mixamo (mixamorig:), Biovision / Motion Analysis names (Ab, Chest, LeftCollar,
// LeftElbow, ...), SMPL's own names (left_hip or L_Hip), or a map the user gives.
//
// How (retarget_bvh):
// - Joints by name: each convention's table of SMPL-X joint -> source joint; the convention that
//   places the most joints wins, and a table is only taken if each placed joint's nearest placed
//   SMPL-X ancestor is an ancestor of it in the file too (so "Spine1", CMU's upper back and
//   Mixamo's middle one, is not taken for the wrong joint). The map (SMPL-X name -> file name)
//   goes over the table. The body's 14 main joints must be placed (UserError naming the missing).
// - Axes: up from the rest pose (feet to head), the person's left from the hips; SMPL-X's are
//   +y up, +x left, +z forward (each snapped to the file's nearest signed axis).
// - Rotations: each placed joint takes its source joint's world rotation (in SMPL-X's axes), times
//   a rest correction: the smallest rotation that turns SMPL-X's rest bone (to the next placed joint
//   down its chain) onto the file's rest bone. So every placed bone points where the source bone
//   points, at every frame, and keeps the source's twist. A joint with no source (spine3 of a
//   two-joint spine, fingers, jaw, eyes) keeps its rest pose relative to its parent: never NaN.
// - Scale: the translation in metres is the file's root position times SMPL-X's leg length over the
//   file's (hip to knee to ankle, both legs). The unit reported is the nearest of metres,
//   centimetres, millimetres, inches and CMU's (1/0.45 inch).
// - Ground: where the source stands (its lowest foot joint within 5 cm of its floor), ours stands
//   as high over y = 0 as SMPL-X's rest feet over their soles: the median over those frames (the legs
//   match in sum, not bone by bone, so a pose can put a foot a few cm off).
// - Frame rate: resampled to `fps` (slerp of each joint's rotation, lerp of the translation).
#include <map>
#include <string>
#include <utility>
#include <vector>

#include <torch/torch.h>

#include "arflow/bvh.h"
#include "arflow/skeleton.h"

namespace arflow {

struct RetargetOptions {
  double fps = 30;                         // the output's frame rate (arflow's models: 30)
  std::map<std::string, std::string> map;  // SMPL-X joint name -> the file's joint name, over the table
};

struct RetargetReport {
  std::string convention;             // "CMU (cgspeed)", "Mixamo", ...
  std::string unit;                   // "centimetres", "CMU units (1/0.45 inch)", ...
  double metres_per_unit = 1;         // the scale applied to the file's lengths
  std::string up_axis, forward_axis;  // the file's: "+y", "-z", ...
  double fps_in = 0, fps_out = 0;
  int64_t frames_in = 0, frames_out = 0;
  double height_m = 0;                                      // the source's rest height (feet to head), scaled
  std::vector<std::pair<std::string, std::string>> mapped;  // SMPL-X joint, source joint
  std::vector<std::string> unused;                          // source joints no SMPL-X joint takes
  std::string describe() const;                             // one paragraph, for `arflow info`
};

struct Retargeted {
  torch::Tensor person;  // [T,56,3] float32, ReGenNet layout, at options.fps
  RetargetReport report;
};
// UserError naming `where` for a skeleton it cannot place (the joints missing, the convention tried).
Retargeted retarget_bvh(const BvhClip& clip, const Skeleton& skeleton, const RetargetOptions& options,
                        const std::string& where);
// A map file: {"left_hip": "LThigh", ...} (SMPL-X joint names; UserError for an unknown one).
std::map<std::string, std::string> read_retarget_map(const std::string& path);

}  // namespace arflow
