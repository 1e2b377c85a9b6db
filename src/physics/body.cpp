#include "arflow/body.h"

#include <algorithm>

namespace arflow {

const std::array<float, kNumJoints> kCapsuleRadius = [] {
  std::array<float, kNumJoints> r{};
  const float body[25] = {
      0.0f,                  // pelvis: no bone
      0.09f,   0.09f,        // pelvis -> hips
      0.11f,                 // pelvis -> spine1
      0.07f,   0.07f,        // thighs
      0.11f,                 // spine1 -> spine2
      0.05f,   0.05f,        // shins
      0.12f,                 // spine2 -> spine3 (chest)
      0.04f,   0.04f,        // feet
      0.05f,                 // neck
      0.06f,   0.06f,        // spine3 -> collars
      0.06f,                 // neck -> head
      0.055f,  0.055f,       // collar -> shoulder
      0.045f,  0.045f,       // upper arms
      0.038f,  0.038f,       // forearms
      0.06f,                 // jaw
      0.09f,   0.09f,        // head -> eyes: the skull
  };
  for (int j = 0; j < 25; ++j) r[j] = body[j];
  for (int j = 25; j < kNumJoints; ++j) r[j] = (kParents[j] == 20 || kParents[j] == 21) ? 0.02f : 0.01f;
  return r;
}();

namespace {

// Bone segments of a body: starts [...,54,3], ends [...,54,3], radii [54].
struct Bones {
  torch::Tensor start, end, radius;
};
Bones bones_of(const torch::Tensor& joints) {
  std::vector<int64_t> parent, child;
  std::vector<float> radius;
  for (int j = 1; j < kNumJoints; ++j) {
    parent.push_back(kParents[j]);
    child.push_back(j);
    radius.push_back(kCapsuleRadius[j]);
  }
  auto index = [&](const std::vector<int64_t>& v) { return torch::tensor(v, torch::kLong).to(joints.device()); };
  return {joints.index_select(-2, index(parent)), joints.index_select(-2, index(child)),
          torch::tensor(radius).to(joints.options())};
}

}  // namespace

torch::Tensor body_sdf(const torch::Tensor& points, const torch::Tensor& joints) {
  auto bones = bones_of(joints);
  auto a = bones.start.unsqueeze(-3), ab = (bones.end - bones.start).unsqueeze(-3);  // [...,1,54,3]
  auto ap = points.unsqueeze(-2) - a;                                                // [...,P,54,3]
  auto u = ((ap * ab).sum(-1) / (ab * ab).sum(-1).clamp_min(1e-12)).clamp(0, 1);     // [...,P,54]
  auto distance = (ap - u.unsqueeze(-1) * ab).norm(2, -1);                           // [...,P,54]
  return std::get<0>((distance - bones.radius).min(-1));
}

namespace {

// penetration_depth of one batch of frames: a, b [N,55,3] -> [N]. Its intermediates are
// [N,270,54,3]: the public function feeds it bounded chunks.
torch::Tensor penetration_depth_chunk(const torch::Tensor& a_joints, const torch::Tensor& b_joints) {
  auto bones = bones_of(b_joints);
  auto u = torch::linspace(0, 1, 5, b_joints.options()).view({5, 1, 1});                   // [5,1,1]
  auto points = bones.start.unsqueeze(-3) + u * (bones.end - bones.start).unsqueeze(-3);  // [...,5,54,3]
  auto sizes = points.sizes().vec();
  sizes.erase(sizes.end() - 3, sizes.end() - 1);
  sizes.insert(sizes.end() - 1, 5 * (kNumJoints - 1));
  auto depth = bones.radius.repeat({5}) - body_sdf(points.reshape(sizes), a_joints);        // [...,270]
  return std::get<0>(depth.max(-1)).clamp_min(0);
}

}  // namespace

torch::Tensor penetration_depth(const torch::Tensor& a_joints, const torch::Tensor& b_joints) {
  TORCH_CHECK(a_joints.sizes() == b_joints.sizes() && a_joints.size(-2) == kNumJoints && a_joints.size(-1) == 3,
              "penetration_depth: two [...,55,3] of the same shape");
  auto frames = a_joints.sizes().vec();
  frames.resize(frames.size() - 2);  // the leading dims
  auto a = a_joints.reshape({-1, kNumJoints, 3}), b = b_joints.reshape({-1, kNumJoints, 3});
  constexpr int64_t kChunk = 128;  // frames at a time: about 66 MB per float32 intermediate
  std::vector<torch::Tensor> depths;
  for (int64_t start = 0; start < a.size(0); start += kChunk) {
    const int64_t n = std::min(kChunk, a.size(0) - start);
    depths.push_back(penetration_depth_chunk(a.narrow(0, start, n), b.narrow(0, start, n)));
  }
  return (depths.empty() ? torch::zeros({0}, a.options()) : torch::cat(depths)).reshape(frames);
}

}  // namespace arflow
