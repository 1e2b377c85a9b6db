#pragma once
// Reading the files a motion or a skeleton comes in (the file formats live in src/io and src/data;
// src/motion holds the maths only).
#include <string>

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

}  // namespace arflow
