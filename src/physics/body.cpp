#include "arflow/body.h"

#include <algorithm>
#include <string>
#include <vector>

namespace arflow {

const std::array<float, kNumJoints> kCapsuleRadius = [] {
  std::array<float, kNumJoints> r{};
  const float body[25] = {
      0.0f,            // pelvis: no bone
      0.09f,  0.09f,   // pelvis -> hips
      0.11f,           // pelvis -> spine1
      0.07f,  0.07f,   // thighs
      0.11f,           // spine1 -> spine2
      0.05f,  0.05f,   // shins
      0.12f,           // spine2 -> spine3 (chest)
      0.04f,  0.04f,   // feet
      0.05f,           // neck
      0.06f,  0.06f,   // spine3 -> collars
      0.06f,           // neck -> head
      0.055f, 0.055f,  // collar -> shoulder
      0.045f, 0.045f,  // upper arms
      0.038f, 0.038f,  // forearms
      0.06f,           // jaw
      0.09f,  0.09f,   // head -> eyes: the skull
  };
  for (int j = 0; j < 25; ++j) r[j] = body[j];
  for (int j = 25; j < kNumJoints; ++j) r[j] = (kParents[j] == 20 || kParents[j] == 21) ? 0.02f : 0.01f;
  return r;
}();

namespace {

torch::Tensor index_tensor(const std::vector<int64_t>& v, const torch::Tensor& like) {
  return torch::tensor(v, torch::kLong).to(like.device());
}

Capsules capsules_between(const torch::Tensor& joints, const std::vector<int64_t>& from, const std::vector<int64_t>& to,
                          const std::vector<float>& radius) {
  return {joints.index_select(-2, index_tensor(from, joints)), joints.index_select(-2, index_tensor(to, joints)),
          torch::tensor(radius).to(joints.options())};
}

}  // namespace

double dot_clamp_eps(torch::ScalarType t) { return t == torch::kFloat64 ? 1e-24 : 1e-12; }

Capsules body_capsules(const torch::Tensor& joints) {
  std::vector<int64_t> parent, child;
  std::vector<float> radius;
  for (int j = 1; j < kNumJoints; ++j) {
    parent.push_back(kParents[j]);
    child.push_back(j);
    radius.push_back(kCapsuleRadius[j]);
  }
  return capsules_between(joints, parent, child, radius);
}

const CapsuleTable& collision_capsule_table() {
  static const CapsuleTable table = [] {
    CapsuleTable t;
    for (int j = 1; j < 25; ++j) {
      t.from.push_back(kParents[j]);
      t.to.push_back(j);
      t.radius.push_back(kCapsuleRadius[j]);
    }
    for (const char* side : {"left", "right"}) {
      t.from.push_back(joint_index(std::string(side) + "_wrist"));
      t.to.push_back(joint_index(std::string(side) + "_middle1"));
      t.radius.push_back(0.04f);
    }
    return t;
  }();
  return table;
}

Capsules collision_capsules(const torch::Tensor& joints) {
  const auto& t = collision_capsule_table();
  return capsules_between(joints, t.from, t.to, t.radius);
}

AxisPoints axis_points(const Capsules& c, int k) {
  auto u = ((torch::arange(k, c.start.options()) + 0.5) / k).view({k, 1});    // [k,1]
  auto points = c.start.unsqueeze(-2) + u * (c.end - c.start).unsqueeze(-2);  // [...,C,k,3]
  auto sizes = c.start.sizes().vec();
  sizes[sizes.size() - 2] *= k;
  return {points.reshape(sizes), c.radius.repeat_interleave(k)};
}

torch::Tensor point_segment_distance(const torch::Tensor& p, const torch::Tensor& a, const torch::Tensor& b) {
  auto ab = b - a, ap = p - a;
  auto u = ((ap * ab).sum(-1) / (ab * ab).sum(-1).clamp_min(dot_clamp_eps(p.scalar_type()))).clamp(0, 1);
  auto v = ap - u.unsqueeze(-1) * ab;
  auto d2 = (v * v).sum(-1);
  // sqrt with gradient 0 (not NaN) at exactly 0
  return torch::where(d2 > 0, d2.clamp_min(dot_clamp_eps(p.scalar_type())).sqrt(), torch::zeros_like(d2));
}

torch::Tensor segment_segment_distance(const torch::Tensor& p1, const torch::Tensor& q1, const torch::Tensor& p2,
                                       const torch::Tensor& q2) {
  // Closest points p1 + s d1 and p2 + t d2 (Ericson, Real-Time Collision Detection, 5.1.9),
  // every case evaluated and the right one chosen per element.
  const double eps = dot_clamp_eps(p1.scalar_type());
  auto d1 = q1 - p1, d2 = q2 - p2, r = p1 - p2;
  auto dot = [](const torch::Tensor& x, const torch::Tensor& y) { return (x * y).sum(-1); };
  auto a = dot(d1, d1), e = dot(d2, d2), f = dot(d2, r), c = dot(d1, r), b = dot(d1, d2);
  auto a_safe = a.clamp_min(eps), e_safe = e.clamp_min(eps);
  auto denom = a * e - b * b;
  auto s =
      torch::where(denom > 1e-9 * a * e, ((b * f - c * e) / denom.clamp_min(eps)).clamp(0, 1), torch::zeros_like(a));
  auto t = (b * s + f) / e_safe;
  s = torch::where(t < 0, (-c / a_safe).clamp(0, 1), torch::where(t > 1, ((b - c) / a_safe).clamp(0, 1), s));
  t = t.clamp(0, 1);
  const auto point1 = a <= eps, point2 = e <= eps;  // segments of length 0
  s = torch::where(point1, torch::zeros_like(s), torch::where(point2, (-c / a_safe).clamp(0, 1), s));
  t = torch::where(point2, torch::zeros_like(t), torch::where(point1, (f / e_safe).clamp(0, 1), t));
  return (p1 + s.unsqueeze(-1) * d1 - p2 - t.unsqueeze(-1) * d2).norm(2, -1);
}

torch::Tensor capsule_sdf(const torch::Tensor& points, const Capsules& c) {
  auto distance =
      point_segment_distance(points.unsqueeze(-2), c.start.unsqueeze(-3), c.end.unsqueeze(-3));  // [...,P,C]
  return std::get<0>((distance - c.radius).min(-1));
}

torch::Tensor body_sdf(const torch::Tensor& points, const torch::Tensor& joints) {
  return capsule_sdf(points, body_capsules(joints));
}

namespace {

// penetration_depth of one batch of frames: a, b [N,55,3] -> [N]. Its intermediates are
// [N,270,54,3]: the public function feeds it bounded chunks.
torch::Tensor penetration_depth_chunk(const torch::Tensor& a_joints, const torch::Tensor& b_joints) {
  auto on_b = axis_points(body_capsules(b_joints), 5);         // [N,270,3]
  auto depth = on_b.radius - body_sdf(on_b.points, a_joints);  // [N,270]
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
