#include "arflow/skeleton.h"

#include "arflow/cpu_loops.h"
#include "arflow/errors.h"

namespace arflow {

const std::array<int, kNumJoints> kParents = {
    -1, 0,  0,  0,  1,  2,  3,  4,  5,  6,  7,  8,  9,  9,  9,  12, 13, 14, 16, 17, 18, 19, 15, 15, 15, 20, 25, 26,
    20, 28, 29, 20, 31, 32, 20, 34, 35, 20, 37, 38, 21, 40, 41, 21, 43, 44, 21, 46, 47, 21, 49, 50, 21, 52, 53};

const std::array<const char*, kNumJoints> kJointNames = {
    "pelvis",       "left_hip",      "right_hip",     "spine1",         "left_knee",    "right_knee",   "spine2",
    "left_ankle",   "right_ankle",   "spine3",        "left_foot",      "right_foot",   "neck",         "left_collar",
    "right_collar", "head",          "left_shoulder", "right_shoulder", "left_elbow",   "right_elbow",  "left_wrist",
    "right_wrist",  "jaw",           "left_eye",      "right_eye",      "left_index1",  "left_index2",  "left_index3",
    "left_middle1", "left_middle2",  "left_middle3",  "left_pinky1",    "left_pinky2",  "left_pinky3",  "left_ring1",
    "left_ring2",   "left_ring3",    "left_thumb1",   "left_thumb2",    "left_thumb3",  "right_index1", "right_index2",
    "right_index3", "right_middle1", "right_middle2", "right_middle3",  "right_pinky1", "right_pinky2", "right_pinky3",
    "right_ring1",  "right_ring2",   "right_ring3",   "right_thumb1",   "right_thumb2", "right_thumb3"};

int joint_index(const std::string& name) {
  for (int j = 0; j < kNumJoints; ++j)
    if (name == kJointNames[j]) return j;
  fail("skeleton", "unknown joint '" + name + "'");
}

namespace {

// Authored rest pose, metres: an adult of 1.72 m in a T-pose, arms along +-x, palms down,
// thumbs forward, feet flat on y = 0 (ankle 8 cm, ball of the foot 2 cm above the floor).
// Joints 0..39 are listed; the right hand (40..54) mirrors the left hand (25..39) in x.
constexpr float kRestJoints[40][3] = {
    {0.000f, 0.930f, 0.000f},    // pelvis
    {0.088f, 0.850f, -0.005f},   // left_hip
    {-0.088f, 0.850f, -0.005f},  // right_hip
    {0.000f, 1.040f, -0.015f},   // spine1
    {0.100f, 0.480f, 0.005f},    // left_knee
    {-0.100f, 0.480f, 0.005f},   // right_knee
    {0.000f, 1.170f, -0.005f},   // spine2
    {0.105f, 0.080f, -0.035f},   // left_ankle
    {-0.105f, 0.080f, -0.035f},  // right_ankle
    {0.000f, 1.225f, 0.010f},    // spine3
    {0.115f, 0.020f, 0.095f},    // left_foot
    {-0.115f, 0.020f, 0.095f},   // right_foot
    {0.000f, 1.450f, -0.020f},   // neck
    {0.075f, 1.360f, 0.000f},    // left_collar
    {-0.075f, 1.360f, 0.000f},   // right_collar
    {0.000f, 1.540f, 0.010f},    // head
    {0.180f, 1.390f, -0.015f},   // left_shoulder
    {-0.180f, 1.390f, -0.015f},  // right_shoulder
    {0.440f, 1.380f, -0.035f},   // left_elbow
    {-0.440f, 1.380f, -0.035f},  // right_elbow
    {0.690f, 1.385f, -0.030f},   // left_wrist
    {-0.690f, 1.385f, -0.030f},  // right_wrist
    {0.000f, 1.520f, 0.050f},    // jaw
    {0.032f, 1.610f, 0.085f},    // left_eye
    {-0.032f, 1.610f, 0.085f},   // right_eye
    {0.785f, 1.385f, 0.025f},    // left_index1
    {0.820f, 1.383f, 0.027f},    // left_index2
    {0.843f, 1.380f, 0.028f},    // left_index3
    {0.790f, 1.387f, 0.002f},    // left_middle1
    {0.830f, 1.385f, 0.002f},    // left_middle2
    {0.856f, 1.382f, 0.002f},    // left_middle3
    {0.770f, 1.382f, -0.040f},   // left_pinky1
    {0.792f, 1.380f, -0.044f},   // left_pinky2
    {0.810f, 1.378f, -0.046f},   // left_pinky3
    {0.782f, 1.385f, -0.020f},   // left_ring1
    {0.817f, 1.383f, -0.022f},   // left_ring2
    {0.842f, 1.380f, -0.023f},   // left_ring3
    {0.715f, 1.372f, 0.030f},    // left_thumb1
    {0.740f, 1.365f, 0.052f},    // left_thumb2
    {0.762f, 1.360f, 0.068f},    // left_thumb3
};

// Joints grouped by tree depth; for each joint of level l > 0, the position of its parent within
// level l-1. Built once from kParents.
struct Levels {
  std::vector<std::vector<int64_t>> joints;
  std::vector<std::vector<int64_t>> parent_slot;
  std::vector<int64_t> joint_order_to_level_order;  // inverse permutation
};

const Levels& tree_levels() {
  static const Levels levels = [] {
    Levels L;
    std::array<int, kNumJoints> depth{};
    std::array<int64_t, kNumJoints> slot{};
    for (int j = 0; j < kNumJoints; ++j) {
      depth[j] = kParents[j] < 0 ? 0 : depth[kParents[j]] + 1;  // parents precede children
      if (static_cast<int>(L.joints.size()) <= depth[j]) {
        L.joints.emplace_back();
        L.parent_slot.emplace_back();
      }
      slot[j] = static_cast<int64_t>(L.joints[depth[j]].size());
      L.joints[depth[j]].push_back(j);
      L.parent_slot[depth[j]].push_back(kParents[j] < 0 ? 0 : slot[kParents[j]]);
    }
    std::vector<int64_t> level_order;
    for (auto& level : L.joints) level_order.insert(level_order.end(), level.begin(), level.end());
    L.joint_order_to_level_order.resize(kNumJoints);
    for (int64_t i = 0; i < kNumJoints; ++i) L.joint_order_to_level_order[level_order[i]] = i;
    return L;
  }();
  return levels;
}

torch::Tensor index_tensor(const std::vector<int64_t>& v, const torch::Device& device) {
  return torch::tensor(v, torch::kLong).to(device);
}

// Forward kinematics in plain loops, for a few CPU frames that need no gradient (a stream step's
// 1-16: there the level-by-level version's ~110 small LibTorch ops cost more than the arithmetic).
// The same products in the same order as forward_kinematics: G_j = G_parent R_j, p_j = p_parent +
// G_parent offset_j, the pelvis at offset_0 + translation. rotations [N,55,3,3], translation [N,3].
template <typename T>
FkResult forward_kinematics_loops(const torch::Tensor& offsets_in, const torch::Tensor& rotations_in,
                                  const torch::Tensor& translation_in) {
  auto rotations = rotations_in.contiguous(), translation = translation_in.contiguous(),
       offsets = offsets_in.contiguous();
  const int64_t N = translation.numel() / 3;
  auto joints = torch::empty({N, kNumJoints, 3}, rotations.options());
  auto global = torch::empty({N, kNumJoints, 3, 3}, rotations.options());
  const T* R = rotations.data_ptr<T>();
  const T* tr = translation.data_ptr<T>();
  const T* off = offsets.data_ptr<T>();
  T* P = joints.data_ptr<T>();
  T* G = global.data_ptr<T>();
  for (int64_t n = 0; n < N; ++n, R += kNumJoints * 9, tr += 3, P += kNumJoints * 3, G += kNumJoints * 9) {
    for (int k = 0; k < 9; ++k) G[k] = R[k];
    for (int k = 0; k < 3; ++k) P[k] = tr[k] + off[k];
    for (int j = 1; j < kNumJoints; ++j) {
      const T* Gp = G + 9 * kParents[j];
      const T* Pp = P + 3 * kParents[j];
      const T* Rj = R + 9 * j;
      const T* o = off + 3 * j;
      for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 3; ++c)
          G[9 * j + 3 * r + c] = Gp[3 * r] * Rj[c] + Gp[3 * r + 1] * Rj[3 + c] + Gp[3 * r + 2] * Rj[6 + c];
        P[3 * j + r] = Pp[r] + (Gp[3 * r] * o[0] + Gp[3 * r + 1] * o[1] + Gp[3 * r + 2] * o[2]);
      }
    }
  }
  auto sizes = translation_in.sizes().vec();
  sizes.pop_back();
  auto joint_sizes = sizes, global_sizes = sizes;
  joint_sizes.insert(joint_sizes.end(), {kNumJoints, 3});
  global_sizes.insert(global_sizes.end(), {kNumJoints, 3, 3});
  return {joints.view(joint_sizes), global.view(global_sizes)};
}

}  // namespace

bool takes_cpu_loops(std::initializer_list<torch::Tensor> tensors, int64_t numbers_per_frame,
                     bool loops_have_no_backward) {
  const auto type = tensors.begin()->scalar_type();
  if (type != torch::kFloat32 && type != torch::kFloat64) return false;
  if (tensors.begin()->numel() > kMostFramesInLoops * numbers_per_frame) return false;
  for (const auto& x : tensors) {
    if (!x.device().is_cpu() || x.scalar_type() != type) return false;
    if (loops_have_no_backward && torch::GradMode::is_enabled() && x.requires_grad()) return false;
  }
  return true;
}

torch::Tensor Skeleton::offsets(torch::ScalarType dtype) const {  // in loops: it runs at every stream step
  auto rest = rest_joints.to(torch::kCPU, dtype).contiguous();
  auto out = torch::empty_like(rest);
  AT_DISPATCH_FLOATING_TYPES_AND2(at::kHalf, at::kBFloat16, rest.scalar_type(), "offsets", [&] {
    const auto* r = rest.data_ptr<scalar_t>();
    auto* o = out.data_ptr<scalar_t>();
    for (int j = 0; j < kNumJoints; ++j)
      for (int k = 0; k < 3; ++k) o[3 * j + k] = j == 0 ? r[k] : r[3 * j + k] - r[3 * kParents[j] + k];
  });
  return out.to(rest_joints.device());
}

Skeleton Skeleton::default_adult() {
  auto J = torch::zeros({kNumJoints, 3});
  auto a = J.accessor<float, 2>();
  for (int j = 0; j < 40; ++j)
    for (int k = 0; k < 3; ++k) a[j][k] = kRestJoints[j][k];
  for (int j = 40; j < kNumJoints; ++j) {  // right hand = mirrored left hand
    a[j][0] = -kRestJoints[j - 15][0];
    a[j][1] = kRestJoints[j - 15][1];
    a[j][2] = kRestJoints[j - 15][2];
  }
  return {J, "default"};
}

FkResult forward_kinematics(const Skeleton& skeleton, const torch::Tensor& rotations,
                            const torch::Tensor& translation) {
  if (rotations.dim() < 3 || rotations.size(-3) != kNumJoints || rotations.size(-2) != 3 || rotations.size(-1) != 3)
    fail("forward_kinematics", "rotations must be [...,55,3,3], got " + c10::str(rotations.sizes()));
  if (translation.size(-1) != 3 ||
      translation.sizes().slice(0, translation.dim() - 1) != rotations.sizes().slice(0, rotations.dim() - 3))
    fail("forward_kinematics", "translation must be [...,3] matching rotations " + c10::str(rotations.sizes()) +
                                   ", got " + c10::str(translation.sizes()));
  auto offsets = skeleton.offsets(rotations.scalar_type()).to(rotations.device());  // [55,3]
  if (takes_cpu_loops({translation, rotations}, 3, true))
    return rotations.scalar_type() == torch::kFloat64
               ? forward_kinematics_loops<double>(offsets, rotations, translation)
               : forward_kinematics_loops<float>(offsets, rotations, translation);
  const Levels& L = tree_levels();

  // Level 0: the pelvis.
  auto R_prev = rotations.narrow(-3, 0, 1);                // [...,1,3,3]
  auto p_prev = (translation + offsets[0]).unsqueeze(-2);  // [...,1,3]
  std::vector<torch::Tensor> R_levels{R_prev}, p_levels{p_prev};
  for (size_t l = 1; l < L.joints.size(); ++l) {
    auto joints = index_tensor(L.joints[l], rotations.device());
    auto R_parent = R_prev.index_select(-3, index_tensor(L.parent_slot[l], rotations.device()));  // [...,n,3,3]
    auto p_parent = p_prev.index_select(-2, index_tensor(L.parent_slot[l], rotations.device()));  // [...,n,3]
    auto local = rotations.index_select(-3, joints);                                              // [...,n,3,3]
    auto offset = offsets.index_select(0, joints).unsqueeze(-1);                                  // [n,3,1]
    R_prev = torch::matmul(R_parent, local);
    p_prev = p_parent + torch::matmul(R_parent, offset).squeeze(-1);
    R_levels.push_back(R_prev);
    p_levels.push_back(p_prev);
  }
  auto order = index_tensor(L.joint_order_to_level_order, rotations.device());
  return {torch::cat(p_levels, -2).index_select(-2, order), torch::cat(R_levels, -3).index_select(-3, order)};
}

}  // namespace arflow
