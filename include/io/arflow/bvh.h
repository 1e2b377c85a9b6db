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

struct BvhMotion {
  torch::Tensor person;  // [T,56,3] float32, ReGenNet layout (translation relative to `skeleton`)
  double frame_time_s;   // the file's Frame Time
};
// The most frames a BVH may declare unless the caller says otherwise: 200,000 frames (28 minutes at
// 120 Hz). The values are read into [T, channels] float64 (SMPL-X's 333 channels: 2.7 KB a frame),
// so the cap bounds what a file's `Frames:` line can make us allocate (about 530 MB).
constexpr int64_t kMaxBvhFrames = 200000;
// Parses BVH text (`where` names it in messages); the translation row is the root's world position
// minus `skeleton`'s rest pelvis, as SMPL-X's transl. A file declaring more than max_frames frames
// is a UserError before anything is allocated for them. Memory: the values, never a copy of the
// text's tokens; no recursion deeper than the hierarchy's 64-joint limit.
BvhMotion parse_bvh(const std::string& text, const std::string& where, const Skeleton& skeleton,
                    int64_t max_frames = kMaxBvhFrames);
BvhMotion read_bvh(const std::string& path, const Skeleton& skeleton, int64_t max_frames = kMaxBvhFrames);

}  // namespace arflow
