// The foot lock (foot_lock.h): contacts and holds per foot, then two-bone IK of the leg, in plain
// double loops (a few hundred flops per foot and frame; a stream's single frame would spend more on
// LibTorch's small ops than on the arithmetic).
#include "arflow/foot_lock.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "arflow/pair_layout.h"
#include "arflow/physics.h"
#include "arflow/rotation.h"

namespace arflow {

namespace {

using Vec = std::array<double, 3>;
using Mat = std::array<double, 9>;  // row-major

Vec operator+(const Vec& a, const Vec& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
Vec operator-(const Vec& a, const Vec& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
Vec operator*(double s, const Vec& a) { return {s * a[0], s * a[1], s * a[2]}; }
double dot(const Vec& a, const Vec& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Vec cross(const Vec& a, const Vec& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
double norm(const Vec& a) { return std::sqrt(dot(a, a)); }

Mat matmul(const Mat& a, const Mat& b) {
  Mat c{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) c[3 * i + j] += a[3 * i + k] * b[3 * k + j];
  return c;
}
Mat transpose(const Mat& a) { return {a[0], a[3], a[6], a[1], a[4], a[7], a[2], a[5], a[8]}; }
Vec rotate(const Mat& m, const Vec& v) {
  return {m[0] * v[0] + m[1] * v[1] + m[2] * v[2], m[3] * v[0] + m[4] * v[1] + m[5] * v[2],
          m[6] * v[0] + m[7] * v[1] + m[8] * v[2]};
}

// The smallest rotation taking unit vector a to unit vector b (Rodrigues with axis a x b).
Mat rotation_between(const Vec& a, const Vec& b) {
  const Vec v = cross(a, b);
  const double c = dot(a, b);
  if (c < -1 + 1e-9) {  // opposite: half a turn about any axis orthogonal to a
    Vec axis = cross(a, std::abs(a[0]) < 0.9 ? Vec{1, 0, 0} : Vec{0, 1, 0});
    axis = (1 / norm(axis)) * axis;
    Mat r{};
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) r[3 * i + j] = 2 * axis[i] * axis[j] - (i == j);
    return r;
  }
  const Mat k = {0, -v[2], v[1], v[2], 0, -v[0], -v[1], v[0], 0};
  const Mat k2 = matmul(k, k);
  Mat r{};
  for (int i = 0; i < 9; ++i) r[i] = (i % 4 == 0) + k[i] + k2[i] / (1 + c);
  return r;
}

// One leg's pose in the world: joint positions and world rotations of hip, knee and ankle.
struct Leg {
  Vec hip, knee, ankle;
  Mat hip_r, knee_r, ankle_r;
};
// The leg's new world rotations of hip and knee.
struct Bent {
  Mat hip_r, knee_r;
  Vec ankle;  // where the ankle ends up (the target, or the nearest point of the leg's reach)
};

// Unit vector along v, or `otherwise` where v has no length.
Vec unit(const Vec& v, const Vec& otherwise) {
  const double n = norm(v);
  return n > 1e-9 ? (1 / n) * v : otherwise;
}

// Two-bone IK: the hip's and knee's world rotations that put the ankle at `target`. The knee bends
// to the side it bent to in G's pose (its offset from G's hip-ankle line; a straight leg: the hip's
// forward axis, where a knee points), so a hold never bends a knee backwards. A target out of
// reach is brought to the nearest reachable point on the hip-target line (a foot held further
// than the leg reaches rises toward the hip, at most kFootLockReach). A bone of no length (a
// degenerate skeleton) leaves the leg as it is.
Bent reach(const Leg& leg, const Vec& target) {
  const double thigh = norm(leg.knee - leg.hip), shin = norm(leg.ankle - leg.knee);
  if (thigh < 1e-6 || shin < 1e-6) return {leg.hip_r, leg.knee_r, leg.ankle};
  const Vec along = unit(leg.ankle - leg.hip, rotate(leg.hip_r, {0, -1, 0}));  // G's hip-ankle line
  const Vec u = unit(target - leg.hip, along);
  const double nearest = std::abs(thigh - shin) + 1e-4, farthest = std::max(nearest, (thigh + shin) * (1 - 1e-4));
  const double d = std::clamp(norm(target - leg.hip), nearest, farthest);
  const Vec ankle = leg.hip + d * u;
  const Vec forward = rotate(leg.hip_r, {0, 0, 1});
  Vec side = (leg.knee - leg.hip) - dot(leg.knee - leg.hip, along) * along;  // G's knee off G's line
  if (norm(side) < 5e-3) side = forward;                                     // straight within 5 mm: G's side is noise
  side = side - dot(side, u) * u;                                            // the same side, off the new line
  if (norm(side) < 1e-9) side = cross(u, rotate(leg.hip_r, {1, 0, 0}));
  const Vec bend = unit(side, unit(cross(u, {1, 0, 0}), {0, 0, 1}));
  const double cos_a = std::clamp((thigh * thigh + d * d - shin * shin) / (2 * thigh * d), -1.0, 1.0);
  const Vec knee = leg.hip + thigh * (cos_a * u + std::sqrt(1 - cos_a * cos_a) * bend);
  const Mat turn_hip = rotation_between((1 / thigh) * (leg.knee - leg.hip), (1 / thigh) * (knee - leg.hip));
  const Vec shin_now = rotate(turn_hip, leg.ankle - leg.knee);
  const Mat turn_knee = rotation_between((1 / shin) * shin_now, (1 / shin) * (ankle - knee));
  return {matmul(turn_hip, leg.hip_r), matmul(turn_knee, matmul(turn_hip, leg.knee_r)), ankle};
}

constexpr int kHip[2] = {1, 2}, kKnee[2] = {4, 5}, kAnkle[2] = {7, 8};
// Columns of kFootJoints per foot: the ankle's, the toes'.
constexpr int kColumns[2][2] = {{0, 2}, {1, 3}};

}  // namespace

torch::Tensor lock_feet(const Skeleton& skeleton, const torch::Tensor& person, const torch::Tensor& known,
                        FootLockState& state) {
  TORCH_CHECK(person.dim() == 4 && person.size(2) == kNumRows && person.size(3) == 3 && known.sizes() == person.sizes(),
              "lock_feet takes person and known [B,T,56,3], got ", person.sizes(), " and ", known.sizes());
  const int64_t B = person.size(0), T = person.size(1);
  if (T == 0) return person;
  const auto cpu = torch::TensorOptions().dtype(torch::kFloat64);
  const Skeleton bones{skeleton.rest_joints.to(torch::kCPU, torch::kFloat64), skeleton.source};
  const auto person64 = person.to(torch::kCPU, torch::kFloat64);
  const auto parts = person_to_rotations(person64);
  const auto fk = forward_kinematics(bones, parts.rotations, parts.translation);
  const bool first = !state.floor.defined();
  TORCH_CHECK(first || state.floor.size(0) == B, "lock_feet: the state holds ", state.floor.size(0), " sequences, not ",
              B);
  // The metrics' floor and contacts (physics.h), causal and continued from the state's floor.
  auto floor = foot_floor(person_joints(bones, known.to(torch::kCPU, torch::kFloat64)), true);  // [B,T,4]
  if (!first) floor = torch::minimum(floor, state.floor.unsqueeze(1));
  const auto in_contact = foot_contacts(fk.joints, floor).contiguous();  // [B,T,4]
  // The next state is a new one (the caller's tensors are not written: a stream keeps its last state
  // when a frame fails after this).
  FootLockState next{floor.select(1, T - 1).clone(), first ? torch::zeros({B, 4, 3}, cpu) : state.feet.clone(),
                     first ? torch::zeros({B, 4}, torch::kBool) : state.contact.clone(),
                     first ? torch::zeros({B, 2, 3}, cpu) : state.offset.clone()};
  auto joints = fk.joints.accessor<double, 4>();           // [B,T,55,3]
  auto world = fk.global_rotations.accessor<double, 5>();  // [B,T,55,3,3]
  auto touches = in_contact.accessor<bool, 3>();           // [B,T,4]
  auto feet = next.feet.accessor<double, 3>();
  auto contact = next.contact.accessor<bool, 2>();
  auto offset = next.offset.accessor<double, 3>();
  auto locals = torch::zeros({B, T, 2, 3, 3, 3}, cpu);  // new local rotations of hip, knee, ankle per foot
  auto local = locals.accessor<double, 6>();
  auto moved = torch::zeros({B, T, 2}, torch::kBool);
  auto is_moved = moved.accessor<bool, 3>();
  auto vec = [&](int64_t b, int64_t t, int j) {
    return Vec{joints[b][t][j][0], joints[b][t][j][1], joints[b][t][j][2]};
  };
  auto mat = [&](int64_t b, int64_t t, int j) {
    Mat m;
    for (int i = 0; i < 9; ++i) m[i] = world[b][t][j][i / 3][i % 3];
    return m;
  };
  for (int64_t b = 0; b < B; ++b)
    for (int64_t t = 0; t < T; ++t) {
      std::array<bool, 4> now{};
      for (int c = 0; c < 4; ++c) now[c] = touches[b][t][c];
      for (int f = 0; f < 2; ++f) {
        Vec hold{0, 0, 0}, before{offset[b][f][0], offset[b][f][1], offset[b][f][2]};
        int held = 0;
        for (int c : kColumns[f])
          if (now[c] && contact[b][c]) {
            hold = hold + (Vec{feet[b][c][0], 0, feet[b][c][2]} -
                           Vec{joints[b][t][kFootJoints[c]][0], 0, joints[b][t][kFootJoints[c]][2]});
            ++held;
          }
        Vec want = held ? (1.0 / held) * hold : kFootLockRelease * before;
        if (norm(want) > kFootLockReach) want = (kFootLockReach / norm(want)) * want;  // it slides, held behind
        Vec moved_by{0, 0, 0};
        if (norm(want) > 1e-7) {
          const Leg leg{vec(b, t, kHip[f]), vec(b, t, kKnee[f]), vec(b, t, kAnkle[f]),
                        mat(b, t, kHip[f]), mat(b, t, kKnee[f]), mat(b, t, kAnkle[f])};
          const Bent bent = reach(leg, leg.ankle + want);
          moved_by = bent.ankle - leg.ankle;
          const Mat pelvis = mat(b, t, 0);
          const std::array<Mat, 3> new_local = {matmul(transpose(pelvis), bent.hip_r),
                                                matmul(transpose(bent.hip_r), bent.knee_r),
                                                matmul(transpose(bent.knee_r), leg.ankle_r)};
          for (int k = 0; k < 3; ++k)
            for (int i = 0; i < 9; ++i) local[b][t][f][k][i / 3][i % 3] = new_local[k][i];
          is_moved[b][t][f] = true;
        }
        for (int i = 0; i < 3; ++i) offset[b][f][i] = moved_by[i];
        for (int c : kColumns[f])
          for (int i = 0; i < 3; ++i) feet[b][c][i] = joints[b][t][kFootJoints[c]][i] + moved_by[i];
      }
      for (int c = 0; c < 4; ++c) contact[b][c] = now[c];
    }
  if (!moved.any().item<bool>()) {
    state = next;
    return person;
  }
  const auto axis_angles = matrix_to_axis_angle(locals).to(person.dtype());  // [B,T,2,3,3]
  auto out = person.clone();
  for (int f = 0; f < 2; ++f) {
    const auto where = moved.select(2, f).to(person.device()).unsqueeze(-1);  // [B,T,1]
    const int rows[3] = {kHip[f], kKnee[f], kAnkle[f]};
    for (int k = 0; k < 3; ++k) {
      auto row = out.select(2, rows[k]);
      row.copy_(torch::where(where, axis_angles.select(2, f).select(2, k).to(person.device()), row));
    }
  }
  state = next;  // only now: a throw above leaves the caller's state as it was
  return out;
}

}  // namespace arflow
