#include "synth_rig.h"

#include <algorithm>
#include <cmath>

namespace arflow::synth {

namespace {

constexpr int kPelvis = 0, kLeftHip = 1, kRightHip = 2, kSpine1 = 3, kLeftKnee = 4, kRightKnee = 5, kSpine2 = 6,
              kLeftAnkle = 7, kRightAnkle = 8, kSpine3 = 9, kNeck = 12, kLeftCollar = 13, kRightCollar = 14, kHead = 15,
              kLeftShoulder = 16, kRightShoulder = 17, kLeftElbow = 18, kRightElbow = 19, kLeftWrist = 20,
              kRightWrist = 21;

// Orthonormal frame with first column u and second column n (made orthogonal to u).
Mat3 frame(const Vec3& u, const Vec3& n) {
  Vec3 a = u.normalized();
  Vec3 b = (n - n.dot(a) * a).normalized();
  Mat3 F;
  F.col(0) = a;
  F.col(1) = b;
  F.col(2) = a.cross(b);
  return F;
}

Vec3 to_axis_angle(const Mat3& R) {
  Eigen::AngleAxisd aa(R);
  return aa.axis() * aa.angle();
}

}  // namespace

Mat3 rot_x(double a) { return Eigen::AngleAxisd(a, Vec3::UnitX()).toRotationMatrix(); }
Mat3 rot_y(double a) { return Eigen::AngleAxisd(a, Vec3::UnitY()).toRotationMatrix(); }
Mat3 rot_z(double a) { return Eigen::AngleAxisd(a, Vec3::UnitZ()).toRotationMatrix(); }

double smoothstep(double x) {
  x = std::clamp(x, 0.0, 1.0);
  return x * x * (3 - 2 * x);
}

double ramp(double t, double start, double duration) { return smoothstep((t - start) / std::max(duration, 1e-6)); }

Rig::Rig(const Skeleton& skeleton) {
  auto J = skeleton.rest_joints.to(torch::kFloat64).contiguous();
  auto a = J.accessor<double, 2>();
  for (int j = 0; j < kNumJoints; ++j) rest_[j] = Vec3(a[j][0], a[j][1], a[j][2]);
  thigh_ = (rest_[kLeftKnee] - rest_[kLeftHip]).norm();
  shin_ = (rest_[kLeftAnkle] - rest_[kLeftKnee]).norm();
}

void Rig::forward(const std::array<Mat3, kNumJoints>& local, const Vec3& translation, Pose& pose) const {
  for (int j = 0; j < kNumJoints; ++j) {
    const int p = kParents[j];
    if (p < 0) {
      pose.global[j] = local[j];
      pose.joints[j] = rest_[j] + translation;
    } else {
      pose.global[j] = pose.global[p] * local[j];
      pose.joints[j] = pose.joints[p] + pose.global[p] * (rest_[j] - rest_[p]);
    }
  }
}

// Two-bone IK: places `mid` on the circle of solutions on the side of `pole`, and sets the global
// rotations of the two bones so that each maps its rest direction onto the solved one, with the
// hinge axis `flex_axis` (rest-pose flexion axis of the mid joint) mapped onto the bend normal.
// The mid joint's local rotation is then a rotation about its flexion axis by a positive angle:
// elbows and knees only ever flex, never hyper-extend.
void Rig::solve_limb(Pose& pose, std::array<Mat3, kNumJoints>& local, int root, int mid, int end, const Vec3& target,
                     const Vec3& pole, const Vec3& flex_axis) const {
  const Vec3 S = pose.joints[root];
  const double a = (rest_[mid] - rest_[root]).norm(), b = (rest_[end] - rest_[mid]).norm();
  Vec3 to_target = target - S;
  double d = to_target.norm();
  const Vec3 dir = d > 1e-9 ? Vec3(to_target / d) : Vec3(0, -1, 0);
  d = std::clamp(d, std::abs(a - b) + 1e-3, a + b - 1e-4);
  Vec3 m = pole - pole.dot(dir) * dir;
  if (m.norm() < 1e-6) m = dir.unitOrthogonal();
  m.normalize();
  const double cos_alpha = std::clamp((a * a + d * d - b * b) / (2 * a * d), -1.0, 1.0);
  const double sin_alpha = std::sqrt(1 - cos_alpha * cos_alpha);
  const Vec3 E = S + a * (cos_alpha * dir + sin_alpha * m);
  const Vec3 W = S + d * dir;
  const Vec3 normal = m.cross(dir);  // proportional to u x v: the bend normal
  const Mat3 upper = frame(E - S, normal) * frame(rest_[mid] - rest_[root], flex_axis).transpose();
  const Mat3 lower = frame(W - E, normal) * frame(rest_[end] - rest_[mid], flex_axis).transpose();
  local[root] = pose.global[kParents[root]].transpose() * upper;
  local[mid] = upper.transpose() * lower;
  pose.global[root] = upper;
  pose.global[mid] = lower;
}

Vec3 Rig::relaxed_hand(const Pose& torso, int side) const {
  const int shoulder = side == 0 ? kLeftShoulder : kRightShoulder;
  const double out = side == 0 ? 1 : -1;
  return torso.joints[shoulder] + torso.global[kSpine3] * Vec3(0.05 * out, -0.47, 0.09);
}

Pose Rig::solve(const Intent& in) const {
  std::array<Mat3, kNumJoints> local;
  local.fill(Mat3::Identity());
  const Mat3 facing = rot_y(in.yaw);
  // Torso: the pelvis takes 30% of the lean, the three spine joints the rest, with the twist.
  local[kPelvis] = facing * rot_x(0.3 * in.lean) * rot_z(-0.3 * in.side_lean);
  for (int s : {kSpine1, kSpine2, kSpine3})
    local[s] = rot_y(in.twist / 3) * rot_x(0.7 * in.lean / 3) * rot_z(-0.7 * in.side_lean / 3);
  const Vec3 pelvis(in.x, in.pelvis_height, in.z);
  Pose pose;
  pose.translation = pelvis - rest_[kPelvis];
  forward(local, pose.translation, pose);

  // Head: look-at split 40/60 between neck and head, clamped to a comfortable range.
  Vec3 d = pose.global[kSpine3].transpose() * (in.look - pose.joints[kHead]);
  const double yaw = std::clamp(std::atan2(d.x(), d.z()), -1.2, 1.2);
  const double pitch = std::clamp(std::atan2(-d.y(), std::hypot(d.x(), d.z())) + in.nod, -0.6, 0.8);
  local[kNeck] = rot_y(0.4 * yaw) * rot_x(0.4 * pitch);
  local[kHead] = rot_y(0.6 * yaw) * rot_x(0.6 * pitch);

  // Legs: knees point where the foot points.
  for (int side = 0; side < 2; ++side) {
    const int hip = side == 0 ? kLeftHip : kRightHip, knee = side == 0 ? kLeftKnee : kRightKnee,
              ankle = side == 0 ? kLeftAnkle : kRightAnkle;
    const Mat3 foot = rot_y(in.foot_yaw[side]);
    solve_limb(pose, local, hip, knee, ankle, in.ankle[side], foot * Vec3(0, 0, 1), Vec3(1, 0, 0));
    local[ankle] = pose.global[knee].transpose() * foot * rot_x(in.foot_pitch[side]);
  }
  // Arms: elbows point back, down and out.
  for (int side = 0; side < 2; ++side) {
    const int shoulder = side == 0 ? kLeftShoulder : kRightShoulder, elbow = side == 0 ? kLeftElbow : kRightElbow,
              wrist = side == 0 ? kLeftWrist : kRightWrist;
    const double out = side == 0 ? 1 : -1;
    const Vec3 relaxed = relaxed_hand(pose, side);
    const double w = std::clamp(in.reach[side], 0.0, 1.0);
    const Vec3 target = (1 - w) * relaxed + w * in.hand[side];
    const Vec3 pole = pose.global[kSpine3] * Vec3(0.35 * out, -0.45, -1.0);
    solve_limb(pose, local, shoulder, elbow, wrist, target, pole, Vec3(0, -out, 0));
    local[wrist] = rot_z(-out * in.wrist_pitch[side]);
  }
  // Fingers: curl towards the palm (palm faces -y in the rest pose); thumbs curl less.
  for (int side = 0; side < 2; ++side) {
    const double out = side == 0 ? 1 : -1;
    const int first = side == 0 ? 25 : 40;
    for (int k = 0; k < 15; ++k) {
      const bool thumb = k >= 12;
      const double phalanx_gain[3] = {0.9, 1.2, 0.8};
      const double angle = in.curl[side] * phalanx_gain[k % 3] * (thumb ? 0.4 : 1.0);
      local[first + k] = thumb ? rot_y(out * angle) : rot_z(-out * angle);
    }
  }
  forward(local, pose.translation, pose);
  for (int j = 0; j < kNumJoints; ++j) pose.axis_angle[j] = to_axis_angle(local[j]);
  return pose;
}

}  // namespace arflow::synth
