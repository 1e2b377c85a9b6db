#pragma once
// Reading the files a motion or a skeleton comes in (the file formats live in src/io and src/data;
// src/motion holds the maths only).
#include <string>

#include "arflow/npz.h"
#include "arflow/pair_layout.h"
#include "arflow/skeleton.h"

namespace arflow {

// Reads a motion file and checks it with check_motion (messages name the file): .npy as is, or a
// .bvh of one person on the SMPL-X skeleton (bvh.h; translation relative to `skeleton`; its frame
// rate in `fps`).
constexpr double kMotionFps = 30;  // NTU's and our benchmark's frame rate
CheckedMotion read_motion_file(const std::string& path, const Skeleton& skeleton = Skeleton::default_adult());

// Exact SMPL-X rest joints from a user's SMPLX_*.npz: J = J_regressor [55,V] @ v_template [V,3]
// (betas = 0). UserError naming the file when it lacks these arrays or has the wrong shapes.
Skeleton read_smplx_skeleton(const std::string& path);
// "" -> Skeleton::default_adult(), otherwise read_smplx_skeleton(path).
Skeleton load_skeleton(const std::string& smplx_npz_path_or_empty);

// SMPL-X parameter arrays of one person [T,56,3], as smplx.SMPLX.forward takes them, each named
// prefix + global_orient [T,3], body_pose [T,63], jaw_pose, leye_pose, reye_pose [T,3],
// left_hand_pose, right_hand_pose [T,45], transl [T,3] (what `arflow export --format npz` writes).
NamedArrays smplx_arrays(const torch::Tensor& person, const std::string& prefix = "");
// The same for a motion: a person [T,56,3] unprefixed; of a pair [T,56,6] the persons `person`
// names ("both", "actor" or "reactor"), prefixed actor_ / reactor_ when both.
NamedArrays smplx_arrays_of(const torch::Tensor& motion, const std::string& person = "both");

}  // namespace arflow
