#pragma once
// BVH (Biovision hierarchy) files of one person on the SMPL-X skeleton, written and read.
//
// What we write: ROOT pelvis with OFFSET 0 0 0 and channels Xposition Yposition Zposition
// Zrotation Xrotation Yrotation (the position channels are the pelvis' world position, so readers
// that add the root OFFSET and readers that do not agree); every other SMPL-X joint as a JOINT with
// OFFSET = its rest bone vector (metres) and Zrotation Xrotation Yrotation in degrees, i.e. the
// local rotation R = Rz(a)·Rx(b)·Ry(c); joints without children get an End Site half their bone
// long. Children appear in SMPL-X joint order. Frame Time = 1/fps.
//
// What we read: any BVH whose joints are exactly the 55 SMPL-X joints (by name, same parents,
// any order in the file, any rotation channel order per joint, End Sites ignored, position channels
// below the root only if they hold still at the OFFSET or 0 (Blender writes such), ignored), whose bones
// point as ours do (within 30 degrees) and whose bone lengths are ours in metres or in centimetres
// (detected, scaled). Root world position = root OFFSET + position channels (as three.js's
// BVHLoader reads it). Anything else is a UserError naming the file (and the line or joint).
#include <cstdint>
#include <string>
#include <vector>

#include <torch/torch.h>

#include "arflow/skeleton.h"

namespace arflow {

// Local rotation matrices from Euler angles applied in channel order: R = R_order[0](angle[0]) ·
// R_order[1](angle[1]) · R_order[2](angle[2]). angles_deg: [...,3] degrees; order: e.g. "ZXY".
// Returns [...,3,3] in angles_deg's dtype.
torch::Tensor rotation_from_euler(const torch::Tensor& angles_deg, const std::string& order);
// Inverse for the order we write: R [...,3,3] -> (a, b, c) degrees [...,3] with
// R = Rz(a)·Rx(b)·Ry(c), b in [-90, 90]; at b = ±90 (gimbal lock) c = 0.
torch::Tensor euler_zxy_from_rotation(const torch::Tensor& R);

// The BVH text of one person. person: [T,56,3] axis-angle + translation (ReGenNet layout).
std::string bvh_text(const torch::Tensor& person, const Skeleton& skeleton, double fps);
// bvh_text written atomically to `path`.
void write_bvh(const std::string& path, const torch::Tensor& person, const Skeleton& skeleton, double fps);

// The most frames a BVH may declare unless the caller says otherwise: 200,000 frames (28 minutes at
// 120 Hz). The values are read into [T, channels] float64 (SMPL-X's 333 channels: 2.7 KB a frame),
// so the cap bounds what a file's `Frames:` line can make us allocate (about 530 MB).
constexpr int64_t kMaxBvhFrames = 200000;

struct BvhMotion {
  torch::Tensor person;               // [T,56,3] float32, ReGenNet layout (translation relative to `skeleton`)
  double frame_time_s;                // the file's Frame Time, or the resampled one of a retargeted clip
  std::vector<std::string> warnings;  // what was read leniently, one line each ("<where>: ...")
  std::string detected;               // a retargeted clip: what was detected (retarget.h), else ""
};

// Any BVH as it is written: the hierarchy and the channel values, before any interpretation.
struct BvhJoint {
  std::string name;
  int parent;  // index into the file's joint list, -1 for the root (parents come before children)
  double offset[3];
  std::vector<std::string> channels;  // e.g. Xposition, Zrotation
  int first_value;                    // index of its first channel within a frame's values
};
struct BvhClip {
  std::vector<BvhJoint> joints;
  torch::Tensor values;  // [T, channels] float64, the MOTION block
  double frame_time_s = 0;
  std::vector<std::string> warnings;  // what was read leniently (values past the declared frames)
};
// The file's hierarchy and values, any skeleton; UserError naming `where` and the line. Values past
// the declared `Frames:` are ignored with a warning, as three.js's BVHLoader and Blender's importer
// ignore them; fewer values than declared are an error.
BvhClip parse_bvh_clip(const std::string& text, const std::string& where, int64_t max_frames = kMaxBvhFrames);
bool is_smplx_skeleton(const BvhClip& clip);  // 55 joints, one named pelvis: read by name, not retargeted

// The clip's forward kinematics as three.js's BVHLoader plays it: a joint's local transform is its
// OFFSET plus its position channels, then its rotation channels applied in the file's order; world
// positions [T,J,3] in the file's units and axes, world rotations [T,J,3,3]; rest_positions [J,3]
// (every channel 0).
struct BvhPose {
  torch::Tensor positions, rotations, rest_positions;
};
BvhPose bvh_forward_kinematics(const BvhClip& clip);
// Parses BVH text (`where` names it in messages) into one SMPL-X person: an SMPL-X skeleton by its
// joint names (above); any other (CMU, Mixamo, Biovision or SMPL names) retargeted to SMPL-X at
// 30 fps (retarget.h; retarget_bvh takes a map for other names). The translation row is the
// root's world position minus `skeleton`'s rest pelvis, as SMPL-X's transl. A file declaring more
// than max_frames frames is a UserError before anything is allocated for them. Memory: the values,
// never a copy of the text's tokens; no recursion deeper than the hierarchy's 64-joint limit.
BvhMotion parse_bvh(const std::string& text, const std::string& where, const Skeleton& skeleton,
                    int64_t max_frames = kMaxBvhFrames);
BvhMotion read_bvh(const std::string& path, const Skeleton& skeleton, int64_t max_frames = kMaxBvhFrames);

}  // namespace arflow
