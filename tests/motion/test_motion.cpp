// src/motion: rotations, the SMPL-X skeleton, forward kinematics, the pair layout.
#include <cmath>
#include <functional>

#include "arflow/errors.h"
#include "arflow/motion_file.h"
#include "arflow/npz.h"
#include "arflow/pair_layout.h"
#include "arflow/rotation.h"
#include "arflow/skeleton.h"
#include "test_helpers.h"

using namespace arflow;
using arflow::testing::max_abs_diff;
using arflow::testing::random_axis_angle;
using arflow::testing::turn_scene;
using torch::indexing::Slice;

namespace {

const double kPi = 3.14159265358979323846;

// Central finite differences of a scalar function f at x (float64), for `count` coordinates.
// Returns the largest |analytic - numeric| over those coordinates.
double gradient_error(const std::function<torch::Tensor(const torch::Tensor&)>& f, torch::Tensor x, int count = 24,
                      double eps = 1e-6) {
  x = x.detach().clone().set_requires_grad(true);
  auto y = f(x);
  auto analytic = torch::autograd::grad({y}, {x})[0].reshape(-1);
  auto flat = x.detach().reshape(-1);
  double worst = 0;
  const int64_t n = flat.numel();
  for (int k = 0; k < count && k < n; ++k) {
    const int64_t i = (k * 7919) % n;
    auto plus = flat.clone(), minus = flat.clone();
    plus[i] += eps;
    minus[i] -= eps;
    double numeric = (f(plus.view_as(x)).item<double>() - f(minus.view_as(x)).item<double>()) / (2 * eps);
    worst = std::max(worst, std::abs(numeric - analytic[i].item<double>()));
  }
  return worst;
}

}  // namespace

// ---------------------------------------------------------------- rotations

TEST(Rotation, RodriguesMatchesClosedFormAboutZ) {
  for (double theta : {0.0, 1e-7, 0.3, 1.5, 3.0, kPi}) {
    auto R = axis_angle_to_matrix(torch::tensor({0.0, 0.0, theta}, torch::kFloat64));
    auto expected =
        torch::tensor({std::cos(theta), -std::sin(theta), 0.0, std::sin(theta), std::cos(theta), 0.0, 0.0, 0.0, 1.0},
                      torch::kFloat64)
            .reshape({3, 3});
    EXPECT_LT(max_abs_diff(R, expected), 1e-12) << "theta " << theta;
  }
}

TEST(Rotation, MatricesAreProperRotations) {
  auto R = axis_angle_to_matrix(random_axis_angle(1000, 2 * kPi, torch::kFloat64));
  auto eye = torch::eye(3, torch::kFloat64).expand_as(R);
  EXPECT_LT(max_abs_diff(torch::matmul(R, R.transpose(-1, -2)), eye), 1e-12);
  EXPECT_LT(max_abs_diff(torch::det(R), torch::ones({1000}, torch::kFloat64)), 1e-12);
}

TEST(Rotation, AxisAngleTo6DToMatrixToAxisAngleRoundTrip) {
  // Random angles in [0, pi), plus angles near 0 and near pi.
  auto aa = random_axis_angle(2000, kPi * (1 - 1e-9), torch::kFloat64);
  std::vector<torch::Tensor> parts{aa};
  for (double angle : {0.0, 1e-9, 1e-6, 1e-4, 1e-2, kPi - 1e-2, kPi - 1e-4, kPi - 1e-6}) {
    auto axis = torch::randn({50, 3}, torch::kFloat64);
    parts.push_back(axis / axis.norm(2, -1, true) * angle);
  }
  aa = torch::cat(parts);
  auto back = matrix_to_axis_angle(rotation_6d_to_matrix(axis_angle_to_rotation_6d(aa)));
  EXPECT_LT(max_abs_diff(back, aa), 1e-14);  // measured 8.9e-16 (near pi), 2e-25 near 0
  // float32 holds the same round trip away from pi (measured 4.8e-7).
  auto aa32 = random_axis_angle(2000, kPi - 0.05, torch::kFloat32);
  EXPECT_LT(max_abs_diff(rotation_6d_to_axis_angle(axis_angle_to_rotation_6d(aa32)), aa32), 2e-6);
}

TEST(Rotation, ExactlyPiGivesTheSameRotation) {
  // At pi, +axis and -axis are the same rotation: compare matrices, not vectors.
  auto axis = torch::randn({100, 3}, torch::kFloat64);
  auto aa = axis / axis.norm(2, -1, true) * kPi;
  auto R = axis_angle_to_matrix(aa);
  auto back = matrix_to_axis_angle(R);
  EXPECT_LT(max_abs_diff(back.norm(2, -1), torch::full({100}, kPi, torch::kFloat64)), 1e-9);
  EXPECT_LT(max_abs_diff(axis_angle_to_matrix(back), R), 1e-9);
}

TEST(Rotation, SixDIsTheFirstTwoRows) {
  auto R = axis_angle_to_matrix(random_axis_angle(10, kPi, torch::kFloat64));
  auto d6 = matrix_to_rotation_6d(R);
  ASSERT_EQ(d6.sizes(), (std::vector<int64_t>{10, 6}));
  EXPECT_EQ(max_abs_diff(d6.index({Slice(), Slice(0, 3)}), R.select(1, 0)), 0.0);
  EXPECT_EQ(max_abs_diff(d6.index({Slice(), Slice(3, 6)}), R.select(1, 1)), 0.0);
  EXPECT_LT(max_abs_diff(rotation_6d_to_matrix(d6), R), 1e-12);
}

TEST(Rotation, SixDDecodesAnyVectorToARotation) {
  auto d6 = torch::randn({500, 6}, torch::kFloat64);
  auto R = rotation_6d_to_matrix(d6);
  EXPECT_LT(max_abs_diff(torch::matmul(R, R.transpose(-1, -2)), torch::eye(3, torch::kFloat64).expand_as(R)), 1e-12);
  EXPECT_LT(max_abs_diff(torch::det(R), torch::ones({500}, torch::kFloat64)), 1e-12);
  // Gram-Schmidt: the first row is the normalised first 3-vector.
  auto a1 = d6.index({Slice(), Slice(0, 3)});
  EXPECT_LT(max_abs_diff(R.select(1, 0), a1 / a1.norm(2, -1, true)), 1e-12);
}

TEST(Rotation, QuaternionHasNonNegativeW) {
  auto q = matrix_to_quaternion(axis_angle_to_matrix(random_axis_angle(500, 2 * kPi, torch::kFloat64)));
  EXPECT_GE(q.select(-1, 0).min().item<double>(), 0.0);
  EXPECT_LT(max_abs_diff(q.norm(2, -1), torch::ones({500}, torch::kFloat64)), 1e-12);
}

TEST(Rotation, GradientsMatchFiniteDifferences) {
  auto weights = torch::randn({4, 3, 3}, torch::kFloat64);
  auto aa = random_axis_angle(4, kPi - 0.1, torch::kFloat64);
  auto through_matrix = [&](const torch::Tensor& x) { return (axis_angle_to_matrix(x) * weights).sum(); };
  EXPECT_LT(gradient_error(through_matrix, aa), 1e-7);
  // At angle exactly 0 the gradient exists and is finite (dR/dr = [e_k]_x).
  auto zero = torch::zeros({4, 3}, torch::kFloat64);
  EXPECT_LT(gradient_error(through_matrix, zero), 1e-7);
  auto through_6d = [&](const torch::Tensor& x) { return (rotation_6d_to_matrix(x) * weights).sum(); };
  EXPECT_LT(gradient_error(through_6d, torch::randn({4, 6}, torch::kFloat64)), 1e-7);
  auto w3 = torch::randn({4, 3}, torch::kFloat64);
  auto back_to_aa = [&](const torch::Tensor& x) { return (matrix_to_axis_angle(rotation_6d_to_matrix(x)) * w3).sum(); };
  EXPECT_LT(gradient_error(back_to_aa, axis_angle_to_rotation_6d(aa)), 1e-6);
}

// Up to the rotations of kMostFramesInLoops frames without a gradient, the conversions take plain
// loops in double (rotation.cpp); with a gradient wanted, or more rotations, LibTorch's ops. Both
// give the same numbers, at angles near 0 and pi, for quaternions with w < 0 and for 6D vectors of
// any length.
TEST(Rotation, TheLoopsOfAFewFramesEqualTheOps) {
  torch::manual_seed(31);
  std::vector<torch::Tensor> parts{random_axis_angle(300, 2 * kPi, torch::kFloat64)};
  for (double angle : {0.0, 1e-9, 1e-4, 1e-3, kPi - 1e-6, kPi}) {
    auto axis = torch::randn({20, 3}, torch::kFloat64);
    parts.push_back(axis / axis.norm(2, -1, true) * angle);
  }
  const auto aa = torch::cat(parts);  // [420,3]
  auto q = matrix_to_quaternion(axis_angle_to_matrix(aa));
  q.narrow(0, 0, 100).neg_();  // w < 0: the same rotations
  auto d6 = torch::randn({420, 6}, torch::kFloat64);
  d6.narrow(0, 0, 10).mul_(1e-9);
  for (auto type : {torch::kFloat64, torch::kFloat32}) {
    const double tolerance = type == torch::kFloat64 ? 1e-12 : 1e-6;
    auto both = [&](const torch::Tensor& x, const std::function<torch::Tensor(const torch::Tensor&)>& f,
                    const char* what) {
      auto input = x.to(type);
      auto loops = f(input);
      auto ops = f(input.clone().requires_grad_(true)).detach();
      auto many = f(input.repeat({10, 1}).reshape({-1, input.size(-1)}));  // more than the loops take: ops
      EXPECT_EQ(loops.scalar_type(), type) << what;
      EXPECT_LT(max_abs_diff(loops, ops), tolerance) << what;
      EXPECT_LT(max_abs_diff(many.narrow(0, 0, x.size(0)), loops), tolerance) << what;
    };
    both(aa, axis_angle_to_matrix, "axis_angle_to_matrix");
    both(
        axis_angle_to_matrix(aa).reshape({-1, 9}),
        [](const torch::Tensor& m) {
          return matrix_to_quaternion(m.reshape({-1, 3, 3}));
        },
        "matrix_to_quaternion");
    both(q, quaternion_to_axis_angle, "quaternion_to_axis_angle");
    both(
        d6,
        [](const torch::Tensor& d) {
          return rotation_6d_to_matrix(d).reshape({-1, 9});
        },
        "rotation_6d_to_matrix");
  }
}

TEST(Rotation, SlerpTurnsAtConstantSpeedTheShortWayRound) {
  // q0 = identity, q1 = 2.5 rad about a fixed axis: slerp(w) = w * 2.5 rad about that axis (closed form).
  auto axis = torch::tensor({0.3, -0.5, 0.8}, torch::kFloat64);
  axis = axis / axis.norm();
  auto q0 = torch::tensor({1.0, 0.0, 0.0, 0.0}, torch::kFloat64).expand({5, 4});
  auto q1 = matrix_to_quaternion(axis_angle_to_matrix(axis * 2.5)).expand({5, 4});
  auto w = torch::tensor({0.0, 0.25, 0.5, 0.9, 1.0}, torch::kFloat64);
  auto expected = (w.unsqueeze(-1) * 2.5) * axis;  // [5,3]
  EXPECT_LT(max_abs_diff(quaternion_to_axis_angle(slerp(q0, q1, w)), expected), 1e-12);
  EXPECT_LT(max_abs_diff(quaternion_to_axis_angle(slerp(q0, -q1, w)), expected), 1e-12);  // -q1: same rotation
  // nearly equal rotations take the linear branch and stay unit
  auto q2 = matrix_to_quaternion(axis_angle_to_matrix(axis * 1e-9)).expand({5, 4});
  EXPECT_LT(max_abs_diff(slerp(q0, q2, w).norm(2, -1), torch::ones({5}, torch::kFloat64)), 1e-15);
}

TEST(PairLayout, PairJointsIsBothPersonsJointsInOneCall) {
  torch::manual_seed(6);
  auto pair = torch::randn({2, 4, kNumRows, 6}, torch::kFloat64) * 0.4;  // [K,T,56,6]
  auto skeleton = Skeleton::default_adult();
  auto joints = pair_joints(skeleton, pair);
  ASSERT_EQ(joints.sizes(), (std::vector<int64_t>{2, 4, 2, kNumJoints, 3}));
  EXPECT_LT(max_abs_diff(joints.select(2, 0), person_joints(skeleton, pair.narrow(-1, 0, 3))), 1e-12);
  EXPECT_LT(max_abs_diff(joints.select(2, 1), person_joints(skeleton, pair.narrow(-1, 3, 3))), 1e-12);
}

// feature_joints reads flattened features as person_joints reads axis-angle: the world features
// (the zero frame) of a person give that person's joints, with its rotations and translation.
TEST(PairLayout, FeatureJointsOfWorldFeaturesArePersonJoints) {
  torch::manual_seed(7);
  auto person = torch::randn({2, 3, kNumRows, 3}, torch::kFloat64) * 0.5;  // [B,T,56,3]
  auto skeleton = Skeleton::default_adult();
  const auto zero_frame = translation_frame(torch::zeros({2, 3}, torch::kFloat64));
  const auto flat = person_to_features(person, zero_frame).reshape({2, 3, kFeatureDim});
  const auto got = feature_joints(skeleton, flat);
  ASSERT_EQ(got.joints.sizes(), (std::vector<int64_t>{2, 3, kNumJoints, 3}));
  EXPECT_LT(max_abs_diff(got.joints, person_joints(skeleton, person)), 1e-10);
  EXPECT_LT(max_abs_diff(got.rt.translation, person.select(-2, kTranslationRow)), 1e-12);
  EXPECT_LT(max_abs_diff(got.rt.rotations.select(-3, 4), axis_angle_to_matrix(person.select(-2, 4))), 1e-12);
  EXPECT_THROW(feature_joints(skeleton, flat.narrow(-1, 0, 335)), std::exception);
}

TEST(PairLayout, ResampleMotionKeepsConstantSpeedMotionExact) {
  // one person at 24 fps: the left elbow turns at 0.48 rad/s about x, the root walks 1.2 m/s in z
  const int64_t T = 25;
  auto person = torch::zeros({T, kNumRows, 3}, torch::kFloat64);
  auto t = torch::arange(T, torch::kFloat64) / 24.0;  // seconds
  person.select(1, joint_index("left_elbow")).select(1, 0).copy_(0.48 * t);
  person.select(1, kTranslationRow).select(1, 2).copy_(1.2 * t);
  auto at30 = resample_motion(person, 24, 30);
  ASSERT_EQ(at30.size(0), 31);  // 1 s: frames 0..30
  auto t30 = torch::arange(31, torch::kFloat64) / 30.0;
  EXPECT_LT(max_abs_diff(at30.select(1, joint_index("left_elbow")).select(1, 0), 0.48 * t30), 1e-12);
  EXPECT_LT(max_abs_diff(at30.select(1, kTranslationRow).select(1, 2), 1.2 * t30), 1e-12);
  // same rate: the same motion; a pair resamples both persons
  torch::manual_seed(5);
  auto pair = torch::cat({person, person.flip(0)}, 2);
  pair.narrow(1, 0, kNumJoints)
      .narrow(2, 3, 3)
      .copy_(random_axis_angle(T * kNumJoints, 3.0, torch::kFloat64).view({T, kNumJoints, 3}));
  EXPECT_LT(max_abs_diff(axis_angle_to_matrix(resample_motion(pair, 30, 30).narrow(1, 0, kNumJoints).narrow(2, 3, 3)),
                         axis_angle_to_matrix(pair.narrow(1, 0, kNumJoints).narrow(2, 3, 3))),
            1e-12);
  EXPECT_EQ(resample_motion(pair, 30, 60).size(0), 49);
}

TEST(Rotation, RejectsWrongShapes) {
  EXPECT_THROW(axis_angle_to_matrix(torch::zeros({4, 2})), UserError);
  EXPECT_THROW(rotation_6d_to_matrix(torch::zeros({4, 5})), UserError);
  EXPECT_THROW(matrix_to_axis_angle(torch::zeros({4, 3, 2})), UserError);
}

// ---------------------------------------------------------------- skeleton

TEST(Skeleton, ParentsPrecedeChildrenAndNamesAreUnique) {
  EXPECT_EQ(kParents[0], -1);
  for (int j = 1; j < kNumJoints; ++j) EXPECT_LT(kParents[j], j) << kJointNames[j];
  for (int j = 0; j < kNumJoints; ++j) EXPECT_EQ(joint_index(kJointNames[j]), j);
  EXPECT_EQ(joint_index("left_wrist"), 20);
  EXPECT_EQ(joint_index("right_thumb3"), 54);
  EXPECT_THROW(joint_index("tail"), UserError);
}

TEST(Skeleton, DefaultIsAnUprightSymmetricAdult) {
  auto J = Skeleton::default_adult().rest_joints;
  ASSERT_EQ(J.sizes(), (std::vector<int64_t>{55, 3}));
  // y up, feet at the floor, head about 1.5-1.7 m; faces +z (toes ahead of ankles); left is +x.
  EXPECT_NEAR(J[joint_index("left_foot")][1].item<float>(), 0.02, 1e-6);
  EXPECT_GT(J[joint_index("left_foot")][2].item<float>(), J[joint_index("left_ankle")][2].item<float>());
  EXPECT_GT(J[joint_index("left_hip")][0].item<float>(), 0);
  EXPECT_GT(J[joint_index("head")][1].item<float>(), 1.5);
  EXPECT_LT(J[joint_index("left_eye")][1].item<float>(), 1.7);
  // Left/right mirror images in x.
  for (int j = 0; j < kNumJoints; ++j) {
    std::string name = kJointNames[j];
    if (name.rfind("left_", 0) != 0) continue;
    int r = joint_index("right_" + name.substr(5));
    EXPECT_NEAR(J[j][0].item<float>(), -J[r][0].item<float>(), 1e-6) << name;
    EXPECT_NEAR(J[j][1].item<float>(), J[r][1].item<float>(), 1e-6) << name;
    EXPECT_NEAR(J[j][2].item<float>(), J[r][2].item<float>(), 1e-6) << name;
  }
  // Every bone has a length (no two joints at the same place) and none is absurd.
  auto lengths = Skeleton::default_adult().offsets().index({Slice(1)}).norm(2, -1);
  EXPECT_GT(lengths.min().item<float>(), 0.01);
  EXPECT_LT(lengths.max().item<float>(), 0.45);
}

TEST(Skeleton, LoadsRestJointsFromAnSmplxNpz) {
#ifndef ARFLOW_WITH_NPZ
  GTEST_SKIP() << "built without .npz support (ARFLOW_WITH_NPZ=OFF)";
#endif
  arflow::testing::TempDir dir;
  const int64_t V = 80;
  auto v_template = torch::randn({V, 3}, torch::kFloat64);
  auto regressor = torch::rand({kNumJoints, V}, torch::kFloat64);
  regressor = regressor / regressor.sum(1, true);  // convex combinations, as SMPL-X's regressor
  auto kintree =
      torch::stack({torch::tensor(std::vector<int64_t>(kParents.begin(), kParents.end())), torch::arange(kNumJoints)})
          .to(torch::kInt64);
  kintree[0][0] = static_cast<int64_t>(4294967295LL);  // SMPL-X stores the root's parent as uint32 -1
  write_npz(dir / "SMPLX_NEUTRAL.npz", {{"v_template", v_template},
                                        {"J_regressor", regressor},
                                        {"kintree_table", kintree},
                                        {"f", torch::zeros({10, 3}, torch::kInt32)}});
  auto skeleton = read_smplx_skeleton(dir / "SMPLX_NEUTRAL.npz");
  // Independent recompute: J_j = sum_v W[j,v] * v_template[v], in a plain loop.
  auto W = regressor.accessor<double, 2>();
  auto T = v_template.accessor<double, 2>();
  for (int j = 0; j < kNumJoints; j += 6)
    for (int k = 0; k < 3; ++k) {
      double sum = 0;
      for (int v = 0; v < V; ++v) sum += W[j][v] * T[v][k];
      EXPECT_NEAR(skeleton.rest_joints[j][k].item<float>(), sum, 1e-6);
    }
  EXPECT_EQ(skeleton.source, dir / "SMPLX_NEUTRAL.npz");
}

TEST(Skeleton, RejectsBadSmplxFiles) {
#ifndef ARFLOW_WITH_NPZ
  GTEST_SKIP() << "built without .npz support (ARFLOW_WITH_NPZ=OFF)";
#endif
  arflow::testing::TempDir dir;
  write_npz(dir / "no_regressor.npz", {{"v_template", torch::zeros({5, 3})}});
  write_npz(dir / "wrong_joints.npz", {{"v_template", torch::zeros({5, 3})}, {"J_regressor", torch::zeros({24, 5})}});
  auto bad_tree = torch::zeros({2, kNumJoints}, torch::kInt64);
  write_npz(
      dir / "wrong_tree.npz",
      {{"v_template", torch::zeros({5, 3})}, {"J_regressor", torch::zeros({55, 5})}, {"kintree_table", bad_tree}});
  for (std::string name : {"no_regressor.npz", "wrong_joints.npz", "wrong_tree.npz", "missing.npz"}) {
    try {
      read_smplx_skeleton(dir / name);
      ADD_FAILURE() << name << " was accepted";
    } catch (const UserError& e) {
      EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
    }
  }
}

// ---------------------------------------------------------------- forward kinematics

namespace {

// Reference FK: one joint at a time in float64 (parents precede children), for one pose.
// R: [55,3,3], transl: [3] -> joints [55,3]
torch::Tensor reference_fk(const torch::Tensor& rest, const torch::Tensor& R, const torch::Tensor& transl) {
  auto J = rest.to(torch::kFloat64);
  std::vector<torch::Tensor> G(kNumJoints), p(kNumJoints);
  for (int j = 0; j < kNumJoints; ++j) {
    if (kParents[j] < 0) {
      G[j] = R[j];
      p[j] = J[j] + transl;
    } else {
      int q = kParents[j];
      G[j] = torch::matmul(G[q], R[j]);
      p[j] = p[q] + torch::matmul(G[q], J[j] - J[q]);
    }
  }
  return torch::stack(p);
}

torch::Tensor identity_pose(std::vector<int64_t> batch) {
  batch.push_back(kNumJoints);
  auto R = torch::eye(3);
  for (size_t i = 0; i < batch.size(); ++i) R = R.unsqueeze(0);
  batch.push_back(3);
  batch.push_back(3);
  return R.expand(batch).clone();
}

}  // namespace

TEST(ForwardKinematics, IdentityPoseGivesRestJointsPlusTranslation) {
  auto skeleton = Skeleton::default_adult();
  auto transl = torch::tensor({0.5f, 0.0f, -1.0f});
  auto out = forward_kinematics(skeleton, identity_pose({}), transl);
  EXPECT_LT(max_abs_diff(out.joints, skeleton.rest_joints + transl), 1e-6);
  EXPECT_LT(max_abs_diff(out.global_rotations, identity_pose({})), 1e-7);
}

TEST(ForwardKinematics, NinetyDegreesAtTheElbowMovesExactlyItsDescendants) {
  auto skeleton = Skeleton::default_adult();
  const int elbow = joint_index("left_elbow");
  auto R = identity_pose({}).to(torch::kFloat64);
  // 90 degrees about +y: (x, y, z) -> (z, y, -x).
  R[elbow] = torch::tensor({0.0, 0.0, 1.0, 0.0, 1.0, 0.0, -1.0, 0.0, 0.0}, torch::kFloat64).reshape({3, 3});
  auto joints = forward_kinematics(skeleton, R, torch::zeros({3}, torch::kFloat64)).joints;
  auto rest = skeleton.rest_joints.to(torch::kFloat64);
  auto descends = [&](int j) {
    for (int a = j; a >= 0; a = kParents[a])
      if (a == elbow && j != elbow) return true;
    return false;
  };
  int moved = 0;
  for (int j = 0; j < kNumJoints; ++j) {
    auto expected = rest[j].clone();
    if (descends(j)) {  // by hand: rotate the offset from the elbow
      auto d = rest[j] - rest[elbow];
      expected = rest[elbow] + torch::stack({d[2], d[1], -d[0]});
      ++moved;
    }
    EXPECT_LT(max_abs_diff(joints[j], expected), 1e-6) << kJointNames[j];
  }
  EXPECT_EQ(moved, 16);  // the wrist and the 15 finger joints of the left hand
  // The wrist, 25 cm along +x from the elbow, now points along -z.
  EXPECT_LT(joints[joint_index("left_wrist")][2].item<double>(), rest[elbow][2].item<double>() - 0.24);
}

TEST(ForwardKinematics, MatchesPerJointReferenceAndPreservesBoneLengths) {
  auto skeleton = Skeleton::default_adult();
  auto aa = random_axis_angle(3 * 4 * kNumJoints, kPi, torch::kFloat64).reshape({3, 4, kNumJoints, 3});
  auto R = axis_angle_to_matrix(aa);
  auto transl = torch::randn({3, 4, 3}, torch::kFloat64);
  auto out = forward_kinematics(skeleton, R, transl);
  ASSERT_EQ(out.joints.sizes(), (std::vector<int64_t>{3, 4, 55, 3}));
  ASSERT_EQ(out.global_rotations.sizes(), (std::vector<int64_t>{3, 4, 55, 3, 3}));
  for (int b = 0; b < 3; ++b)
    for (int t = 0; t < 4; ++t)
      EXPECT_LT(max_abs_diff(out.joints[b][t], reference_fk(skeleton.rest_joints, R[b][t], transl[b][t])), 1e-12);
  auto parents = torch::tensor(std::vector<int64_t>(kParents.begin() + 1, kParents.end()));
  auto bones = (out.joints.index({Slice(), Slice(), Slice(1)}) - out.joints.index_select(2, parents)).norm(2, -1);
  auto rest_bones = skeleton.offsets(torch::kFloat64).index({Slice(1)}).norm(2, -1);
  EXPECT_LT(max_abs_diff(bones, rest_bones.expand_as(bones)), 1e-12);
}

// A few frames that need no gradient go through plain loops (a stream step), the rest level by
// level through LibTorch ops: the two give the same joints and rotations.
TEST(ForwardKinematics, TheLoopsOfAFewFramesEqualTheLevelByLevelOps) {
  auto skeleton = Skeleton::default_adult();
  for (auto type : {torch::kFloat64, torch::kFloat32}) {
    auto aa = random_axis_angle(5 * kNumJoints, kPi, torch::kFloat64).reshape({5, kNumJoints, 3});
    auto R = axis_angle_to_matrix(aa).to(type);
    auto transl = torch::randn({5, 3}, torch::kFloat64).to(type);
    auto loops = forward_kinematics(skeleton, R, transl);                     // 5 frames, no gradient
    auto ops = forward_kinematics(skeleton, R.requires_grad_(true), transl);  // a gradient wanted: the ops
    const double tolerance = type == torch::kFloat64 ? 1e-12 : 1e-5;
    EXPECT_LT(max_abs_diff(loops.joints, ops.joints.detach()), tolerance);
    EXPECT_LT(max_abs_diff(loops.global_rotations, ops.global_rotations.detach()), tolerance);
    EXPECT_FALSE(loops.joints.requires_grad());
    auto many = forward_kinematics(skeleton, R.detach().repeat({20, 1, 1, 1}), transl.repeat({20, 1}));  // 100: ops
    EXPECT_LT(max_abs_diff(many.joints.narrow(0, 0, 5), loops.joints), tolerance);
  }
}

TEST(ForwardKinematics, GradientMatchesFiniteDifferences) {
  auto skeleton = Skeleton::default_adult();
  auto weights = torch::randn({2, kNumJoints, 3}, torch::kFloat64);
  auto aa = random_axis_angle(2 * kNumJoints, 2.0, torch::kFloat64).reshape({2, kNumJoints, 3});
  auto transl = torch::randn({2, 3}, torch::kFloat64);
  auto of_rotations = [&](const torch::Tensor& x) {
    return (forward_kinematics(skeleton, axis_angle_to_matrix(x), transl).joints * weights).sum();
  };
  EXPECT_LT(gradient_error(of_rotations, aa, 60), 1e-7);
  auto of_translation = [&](const torch::Tensor& x) {
    return (forward_kinematics(skeleton, axis_angle_to_matrix(aa), x).joints * weights).sum();
  };
  EXPECT_LT(gradient_error(of_translation, transl, 6), 1e-7);
}

TEST(ForwardKinematics, FeatureJointsVjpEqualsAutogradThroughSixDAndFk) {
  // Random 6D (neither unit nor orthogonal, as G's outputs), one frame whose first column is
  // ~0 (the clamp at 1e-8), a random translation, random joint gradients; the default skeleton
  // and a scaled one (the offsets come from the skeleton).
  torch::manual_seed(21);
  auto features = torch::randn({5, kNumRows, 6}, torch::kFloat64);
  features[2][7].narrow(0, 0, 3).zero_();
  auto joint_grad = torch::randn({5, kNumJoints, 3}, torch::kFloat64);
  auto tall = Skeleton::default_adult();
  tall.rest_joints = tall.rest_joints * 1.1;
  for (const auto& skeleton : {Skeleton::default_adult(), tall}) {
    auto x = features.clone().requires_grad_(true);
    auto rt = features_to_rotations(x);
    auto joints = forward_kinematics(skeleton, rt.rotations, rt.translation).joints;
    auto expected = torch::autograd::grad({(joints * joint_grad).sum()}, {x})[0];
    auto ours = feature_joints_vjp(skeleton, features, joint_grad);
    EXPECT_LT(max_abs_diff(ours, expected), 1e-9 * expected.abs().max().item<double>());
    EXPECT_EQ(ours.select(1, kTranslationRow).narrow(-1, 3, 3).abs().max().item<double>(), 0.0);
    // float32 in, float32 out, the same numbers to float rounding
    auto ours32 = feature_joints_vjp(skeleton, features.to(torch::kFloat32), joint_grad.to(torch::kFloat32));
    EXPECT_EQ(ours32.scalar_type(), torch::kFloat32);
    EXPECT_LT(max_abs_diff(ours32, expected), 1e-4 * expected.abs().max().item<double>());
  }
  EXPECT_THROW(feature_joints_vjp(Skeleton::default_adult(), features, joint_grad.narrow(0, 0, 4)), std::exception);
}

TEST(ForwardKinematics, RejectsMismatchedShapes) {
  auto skeleton = Skeleton::default_adult();
  EXPECT_THROW(forward_kinematics(skeleton, identity_pose({2}).narrow(1, 0, 54), torch::zeros({2, 3})), UserError);
  EXPECT_THROW(forward_kinematics(skeleton, identity_pose({2}), torch::zeros({3, 3})), UserError);
}

// ---------------------------------------------------------------- pair layout

TEST(PairLayout, FeaturesAreInTheActorsClipFrameAndRoundTrip) {
  const int64_t T = 7;
  auto pair = torch::zeros({T, kNumRows, 6}, torch::kFloat64);
  pair.index_put_({Slice(), Slice(0, kNumJoints), Slice(0, 3)},
                  random_axis_angle(T * kNumJoints, kPi - 0.01, torch::kFloat64).reshape({T, kNumJoints, 3}));
  pair.index_put_({Slice(), Slice(0, kNumJoints), Slice(3, 6)},
                  random_axis_angle(T * kNumJoints, kPi - 0.01, torch::kFloat64).reshape({T, kNumJoints, 3}));
  pair.index_put_({Slice(), kTranslationRow}, torch::randn({T, 6}, torch::kFloat64));
  auto f = pair_to_features(pair);
  ASSERT_EQ(f.actor.sizes(), (std::vector<int64_t>{T, 56, 6}));
  ASSERT_EQ(f.frame.sizes(), (std::vector<int64_t>{4}));
  // The frame: the actor's first translation, and the heading of R e_z of its first root rotation.
  const auto R0 = axis_angle_to_matrix(pair[0][0].narrow(0, 0, 3));
  const double yaw = std::atan2(R0[0][2].item<double>(), R0[2][2].item<double>());
  EXPECT_LT(max_abs_diff(f.frame.narrow(0, 0, 3), pair[0][kTranslationRow].narrow(0, 0, 3)), 1e-15);
  EXPECT_NEAR(f.frame[3].item<double>(), yaw, 1e-12);
  // The actor starts at translation 0 and faces +z: its turned root's e_z has no x component.
  EXPECT_LT(max_abs_diff(f.actor[0][kTranslationRow].narrow(0, 0, 3), torch::zeros({3}, torch::kFloat64)), 1e-12);
  const auto actor_root = rotation_6d_to_matrix(f.actor[0][0]);
  EXPECT_NEAR(actor_root[0][2].item<double>(), 0.0, 1e-12);
  EXPECT_GT(actor_root[2][2].item<double>(), 0.0);
  // Both persons turn by R_y(-yaw) about the actor's start, written out by hand.
  const double c = std::cos(yaw), s = std::sin(yaw);
  for (int64_t k = 0; k < T; ++k) {
    auto d = (pair[k][kTranslationRow].narrow(0, 3, 3) - pair[0][kTranslationRow].narrow(0, 0, 3));
    const double dx = d[0].item<double>(), dz = d[2].item<double>();
    auto got = f.reactor[k][kTranslationRow];
    EXPECT_NEAR(got[0].item<double>(), c * dx - s * dz, 1e-12) << k;
    EXPECT_NEAR(got[1].item<double>(), d[1].item<double>(), 1e-12) << k;
    EXPECT_NEAR(got[2].item<double>(), s * dx + c * dz, 1e-12) << k;
    EXPECT_EQ(got.narrow(0, 3, 3).abs().max().item<double>(), 0.0);  // padding is zero
  }
  auto turn = torch::tensor({c, 0.0, -s, 0.0, 1.0, 0.0, s, 0.0, c}, torch::kFloat64).reshape({3, 3});
  auto reactor_root = torch::matmul(turn, axis_angle_to_matrix(pair[4][0].narrow(0, 3, 3)));
  EXPECT_LT(max_abs_diff(f.reactor[4][0], reactor_root.narrow(0, 0, 2).reshape({6})), 1e-12);
  // Other joints' 6D rows are the first two rows of their own matrix, untouched by the frame.
  auto R = axis_angle_to_matrix(pair[3][10].narrow(0, 3, 3));
  EXPECT_LT(max_abs_diff(f.reactor[3][10], R.narrow(0, 0, 2).reshape({6})), 1e-15);
  EXPECT_LT(max_abs_diff(features_to_pair(f), pair), 1e-9);
  // Batched: [K,T,56,6]
  auto batch = torch::stack({pair, pair * 0.5});
  auto fb = pair_to_features(batch);
  ASSERT_EQ(fb.frame.sizes(), (std::vector<int64_t>{2, 4}));
  EXPECT_LT(max_abs_diff(features_to_pair(fb), batch), 1e-9);
  // The frame read from the world features is the same frame.
  EXPECT_LT(max_abs_diff(clip_frame_of_features(features_from_clip_frame(f.actor, f.frame)), f.frame), 1e-12);
}

// A scene turned about the vertical and shifted has the same features: the clip frame turns with it.
TEST(PairLayout, ATurnedAndShiftedSceneHasTheSameFeatures) {
  const int64_t T = 9;
  auto pair = torch::zeros({T, kNumRows, 6}, torch::kFloat64);
  pair.index_put_({Slice(), Slice(0, kNumJoints)}, 0.4 * torch::randn({T, kNumJoints, 6}, torch::kFloat64));
  pair.index_put_({Slice(), kTranslationRow}, torch::randn({T, 6}, torch::kFloat64));
  const auto skeleton = Skeleton::default_adult();
  for (double angle : {0.3, -2.0, 3.1}) {
    const auto shift = torch::tensor({0.7, 0.0, -1.3}, torch::kFloat64);
    auto turned = turn_scene(pair, angle, shift);
    // turn_scene moves every joint rigidly (FK, independent of the clip frame's code).
    const double c = std::cos(angle), s = std::sin(angle);
    auto turn = torch::tensor({c, 0.0, s, 0.0, 1.0, 0.0, -s, 0.0, c}, torch::kFloat64).reshape({3, 3});
    EXPECT_LT(max_abs_diff(pair_joints(skeleton, turned), torch::matmul(pair_joints(skeleton, pair), turn.t()) + shift),
              1e-9);
    auto a = pair_to_features(pair), b = pair_to_features(turned);
    EXPECT_LT(max_abs_diff(a.actor, b.actor), 1e-9) << angle;
    EXPECT_LT(max_abs_diff(a.reactor, b.reactor), 1e-9) << angle;
    EXPECT_NEAR(std::remainder(b.frame[3].item<double>() - a.frame[3].item<double>() - angle, 2 * kPi), 0.0, 1e-9);
  }
}

TEST(PairLayout, CheckMotionAcceptsTheThreeShapesAndRejectsTheRest) {
  EXPECT_EQ(check_motion(torch::zeros({5, 56, 6}), "f").kind, MotionKind::Pair);
  EXPECT_EQ(check_motion(torch::zeros({2, 5, 56, 6}), "f").kind, MotionKind::PairSamples);
  EXPECT_EQ(check_motion(torch::zeros({5, 56, 3}, torch::kFloat64), "f").kind, MotionKind::Person);
  EXPECT_THROW(check_motion(torch::zeros({5, 55, 6}), "f"), UserError);
  EXPECT_THROW(check_motion(torch::zeros({0, 56, 6}), "f"), UserError);
  EXPECT_THROW(check_motion(torch::zeros({5, 56, 6}, torch::kInt32), "f"), UserError);
  auto nan = torch::zeros({5, 56, 6});
  nan[2][7][1] = NAN;
  try {
    check_motion(nan, "clip.npy");
    ADD_FAILURE();
  } catch (const UserError& e) {
    EXPECT_NE(std::string(e.what()).find("clip.npy: motion contains NaN or Inf (first at index [2,7,1])"),
              std::string::npos)
        << e.what();
  }
}
