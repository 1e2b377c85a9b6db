#pragma once
// The SMPL-X body skeleton: 55 joints (names and parents as SMPL-X orders them), rest-pose joint
// positions in metres (y up, the person faces +z, their left is +x), and forward kinematics.
#include <array>
#include <string>
#include <vector>

#include <torch/torch.h>

namespace arflow {

constexpr int kNumJoints = 55;       // rows 0..54 of a motion frame: joint rotations
constexpr int kTranslationRow = 55;  // row 55: root translation
constexpr int kNumRows = 56;
// The most frames that FK, penetration_frames and RE-GUID's gradient take in plain loops on the
// CPU (a stream step's 1-16), where their tensor versions' small LibTorch ops cost more than the
// arithmetic; more frames go through LibTorch ops.
constexpr int64_t kMostFramesInLoops = 64;

extern const std::array<int, kNumJoints> kParents;             // -1 for the pelvis
extern const std::array<const char*, kNumJoints> kJointNames;  // "pelvis", "left_hip", ...

// Index of a joint by name; UserError for an unknown name.
int joint_index(const std::string& name);

struct Skeleton {
  torch::Tensor rest_joints;  // [55,3] float32, absolute rest-pose joint positions (metres)
  std::string source;         // "default" or the SMPL-X file it came from

  // Bone offsets J_j - J_parent(j) (J_0 itself for the pelvis): [55,3], computed in `dtype`.
  torch::Tensor offsets(torch::ScalarType dtype = torch::kFloat32) const;

  // arflow's authored adult skeleton (1.72 m tall, feet on y = 0 when the root translation is 0).
  static Skeleton default_adult();
  // (An SMPL-X model file's exact rest joints: read_smplx_skeleton in motion_file.h.)
};

struct FkResult {
  torch::Tensor joints;            // [...,55,3] world joint positions
  torch::Tensor global_rotations;  // [...,55,3,3] world rotation of each joint's frame
};

// Forward kinematics, batched over any leading dims, differentiable w.r.t. rotations and
// translation. Pelvis world position = rest pelvis + translation (as SMPL-X's `transl`).
//   rotations: [...,55,3,3] local joint rotations (row 0 = global orientation)
//   translation: [...,3] root translation
// Runs level by level over the tree depth (11 levels), each level one batched matmul.
FkResult forward_kinematics(const Skeleton& skeleton, const torch::Tensor& rotations, const torch::Tensor& translation);

}  // namespace arflow
