#pragma once
// The synthetic benchmark's body rig (internal to src/data): turns a person's *intentions* for one
// frame (where the pelvis is and where it faces, torso lean, where each hand and ankle should be,
// where the head looks, finger curl) into SMPL-X joint rotations on arflow's skeleton, by analytic
// two-bone IK for arms and legs and a simple spine/neck distribution. Plain double-precision Eigen
// math: the generator solves ~500k poses for a default dataset, far too many for tensor ops.
#include <array>

#include <Eigen/Dense>

#include "arflow/skeleton.h"

namespace arflow::synth {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

Mat3 rot_x(double a);
Mat3 rot_y(double a);
Mat3 rot_z(double a);
double smoothstep(double x);                           // 0 below 0, 1 above 1, C1 in between
double ramp(double t, double start, double duration);  // smoothstep((t - start) / duration)

// One frame of a person's intentions, in world space (y up, metres, radians).
struct Intent {
  double x = 0, z = 0;  // pelvis ground position
  double yaw = 0;       // facing: 0 = +z, positive turns left (towards +x)
  double pelvis_height = 0.89;
  double lean = 0;        // torso pitch, positive = forward
  double side_lean = 0;   // torso roll, positive = towards the person's left
  double twist = 0;       // torso yaw relative to the pelvis, positive = left
  Vec3 look{0, 1.6, 10};  // world point the head looks at
  double nod = 0;         // extra head pitch (positive = down)
  // Hands (0 = left, 1 = right): wrist target, blended with the relaxed arm by `reach` in [0,1].
  std::array<Vec3, 2> hand{Vec3::Zero(), Vec3::Zero()};
  std::array<double, 2> reach{0, 0};
  std::array<double, 2> curl{0.15, 0.15};  // finger curl, 0 = flat, 1 = fist
  std::array<double, 2> wrist_pitch{0, 0};
  // Feet (0 = left, 1 = right): ankle target and foot yaw (set by the locomotion planner).
  std::array<Vec3, 2> ankle{Vec3::Zero(), Vec3::Zero()};
  std::array<double, 2> foot_yaw{0, 0};
  std::array<double, 2> foot_pitch{0, 0};
  bool hold_feet = false;  // the foot planner starts no new step (e.g. during a kick)
};

// A solved pose: SMPL-X axis-angle rotations [55] and root translation, plus FK joint positions.
struct Pose {
  std::array<Vec3, kNumJoints> axis_angle;
  Vec3 translation;
  std::array<Vec3, kNumJoints> joints;  // world positions
  std::array<Mat3, kNumJoints> global;  // world rotations
};

class Rig {
 public:
  explicit Rig(const Skeleton& skeleton);
  Pose solve(const Intent& intent) const;
  // World wrist position of the relaxed arm (hanging, slightly bent) for the torso in `pose`.
  Vec3 relaxed_hand(const Pose& torso, int side) const;
  const std::array<Vec3, kNumJoints>& rest() const { return rest_; }
  double leg_length() const { return thigh_ + shin_; }

 private:
  void forward(const std::array<Mat3, kNumJoints>& local, const Vec3& translation, Pose& pose) const;
  void solve_limb(Pose& pose, std::array<Mat3, kNumJoints>& local, int root, int mid, int end, const Vec3& target,
                  const Vec3& pole, const Vec3& flex_axis) const;

  std::array<Vec3, kNumJoints> rest_;
  double thigh_, shin_;
};

}  // namespace arflow::synth
