#include "arflow/log.h"
#include "arflow/motion_file.h"

#include <iostream>

#include "arflow/bvh.h"
#include "arflow/errors.h"
#include "arflow/npy.h"
#include "arflow/npz.h"
#include "files.h"

namespace arflow {

CheckedMotion read_motion_file(const std::string& path, const Skeleton& skeleton) {
  if (!ends_with(path, ".bvh")) return check_motion(read_npy(path), path);
  auto motion = read_bvh(path, skeleton);
  for (const auto& w : motion.warnings) log_warning(w);
  return {motion.person, MotionKind::Person, 1.0 / motion.frame_time_s, motion.detected};
}

Skeleton read_smplx_skeleton(const std::string& path) {
  NpzReader npz(path);
  for (const char* name : {"J_regressor", "v_template"})
    if (!npz.contains(name)) fail(path, std::string("not an SMPL-X model file: no '") + name + "' array");
  auto regressor = npz.read("J_regressor").to(torch::kFloat64);
  auto vertices = npz.read("v_template").to(torch::kFloat64);
  if (vertices.dim() != 2 || vertices.size(1) != 3)
    fail(path, "v_template has shape " + c10::str(vertices.sizes()) + ", expected [V,3]");
  if (regressor.dim() != 2 || regressor.size(0) != kNumJoints || regressor.size(1) != vertices.size(0))
    fail(path, "J_regressor has shape " + c10::str(regressor.sizes()) + ", expected [55," +
                   std::to_string(vertices.size(0)) + "] (an SMPL-X model has 55 joints)");
  if (npz.contains("kintree_table")) {
    auto tree = npz.read("kintree_table").to(torch::kLong);
    if (tree.dim() != 2 || tree.size(0) != 2 || tree.size(1) != kNumJoints)
      fail(path, "kintree_table has shape " + c10::str(tree.sizes()) + ", expected [2,55]");
    for (int j = 1; j < kNumJoints; ++j)
      if (tree[0][j].item<int64_t>() != kParents[j])
        fail(path, "kintree_table: parent of joint " + std::to_string(j) + " is " +
                       std::to_string(tree[0][j].item<int64_t>()) + ", SMPL-X has " + std::to_string(kParents[j]));
  }
  auto J = torch::matmul(regressor, vertices).to(torch::kFloat32);
  if (!torch::isfinite(J).all().item<bool>()) fail(path, "rest joints are not finite");
  return {J, path};
}

Skeleton load_skeleton(const std::string& smplx_npz_path_or_empty) {
  return smplx_npz_path_or_empty.empty() ? Skeleton::default_adult() : read_smplx_skeleton(smplx_npz_path_or_empty);
}

NamedArrays smplx_arrays(const torch::Tensor& person, const std::string& prefix) {
  auto rows = [&](int first, int count) {
    return person.narrow(1, first, count).reshape({person.size(0), 3 * count}).contiguous();
  };
  return {{prefix + "global_orient", rows(0, 1)},     {prefix + "body_pose", rows(1, 21)},
          {prefix + "jaw_pose", rows(22, 1)},         {prefix + "leye_pose", rows(23, 1)},
          {prefix + "reye_pose", rows(24, 1)},        {prefix + "left_hand_pose", rows(25, 15)},
          {prefix + "right_hand_pose", rows(40, 15)}, {prefix + "transl", rows(55, 1)}};
}

NamedArrays smplx_arrays_of(const torch::Tensor& motion, const std::string& person) {
  if (motion.dim() != 3 || motion.size(1) != kNumRows || (motion.size(2) != 3 && motion.size(2) != 6))
    fail_field("motion", "must be a person [T,56,3] or a pair [T,56,6], not " + c10::str(motion.sizes()));
  if (person != "both" && person != "actor" && person != "reactor")
    fail_field("person", "is both, actor or reactor, not '" + person + "'");
  if (motion.size(2) == 3) return smplx_arrays(motion);
  if (person != "both") return smplx_arrays(motion.narrow(-1, person == "actor" ? 0 : 3, 3));
  auto arrays = smplx_arrays(motion.narrow(-1, 0, 3), "actor_");
  const auto reactor = smplx_arrays(motion.narrow(-1, 3, 3), "reactor_");
  arrays.insert(arrays.end(), reactor.begin(), reactor.end());
  return arrays;
}

}  // namespace arflow
