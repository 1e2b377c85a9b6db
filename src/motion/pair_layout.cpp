#include "arflow/pair_layout.h"

#include <array>
#include <cmath>
#include <vector>

#include "arflow/errors.h"
#include "arflow/rotation.h"
#include "files.h"

namespace arflow {

using torch::indexing::Ellipsis;
using torch::indexing::Slice;

namespace {

void check_rows(const torch::Tensor& x, int64_t channels, const char* what) {
  if (x.dim() < 3 || x.size(-2) != kNumRows || x.size(-1) != channels)
    fail(what, "expected [...,T,56," + std::to_string(channels) + "], got " + c10::str(x.sizes()));
}

// A turn about +y by an angle a, as its cosine and sine [...] (one per clip), applied elementwise:
// the same numbers at any batch size, which the streaming engine's equality with offline sampling
// needs (a batched 3x3 matmul rounds differently for different batch shapes).
struct Turn {
  torch::Tensor c, s;  // [...]
  // v [...,T,3] -> R_y(a) v = (c x + s z, y, -s x + c z)
  torch::Tensor vectors(const torch::Tensor& v) const {
    auto cc = c.unsqueeze(-1), ss = s.unsqueeze(-1);  // [...,1] against [...,T]
    auto x = v.select(-1, 0), z = v.select(-1, 2);
    return torch::stack({cc * x + ss * z, v.select(-1, 1), cc * z - ss * x}, -1);
  }
  // M [...,T,3,3] -> R_y(a) M: row 0 -> c row0 + s row2, row 2 -> c row2 - s row0
  torch::Tensor rows(const torch::Tensor& M) const {
    auto cc = c.unsqueeze(-1).unsqueeze(-1), ss = s.unsqueeze(-1).unsqueeze(-1);  // [...,1,1] against [...,T,3]
    auto r0 = M.select(-2, 0), r2 = M.select(-2, 2);
    return torch::stack({cc * r0 + ss * r2, M.select(-2, 1), cc * r2 - ss * r0}, -2);
  }
};
Turn turn_by(const torch::Tensor& angle) { return {torch::cos(angle), torch::sin(angle)}; }

void check_frame(const torch::Tensor& frame) {
  if (frame.dim() < 1 || frame.size(-1) != kClipFrameDim)
    fail("clip frame", "expected [...,4], got " + c10::str(frame.sizes()));
}

// R [...,3,3] -> yaw [...]: the heading of the direction R e_z (its third column).
torch::Tensor heading_of(const torch::Tensor& R) {
  return torch::atan2(R.select(-1, 2).select(-1, 0), R.select(-1, 2).select(-1, 2));
}

// The translation row of the features: translation [...,T,3] padded with zeros -> [...,T,1,6].
torch::Tensor translation_row(const torch::Tensor& translation) {
  return torch::cat({translation, torch::zeros_like(translation)}, -1).unsqueeze(-2);
}

// Person features with the root rotation turned by `turn` and the translation row replaced by
// `translation` [...,T,3]. features: [...,T,56,6].
torch::Tensor with_root(const torch::Tensor& features, const Turn& turn, const torch::Tensor& translation) {
  auto root = matrix_to_rotation_6d(turn.rows(rotation_6d_to_matrix(features.select(-2, 0))));  // [...,T,6]
  return torch::cat({root.unsqueeze(-2), features.narrow(-2, 1, kNumJoints - 1), translation_row(translation)}, -2);
}

// One person, axis-angle [...,T,56,3] -> world features [...,T,56,6].
torch::Tensor world_features_of(const torch::Tensor& person) {
  auto rotations = axis_angle_to_rotation_6d(person.narrow(-2, 0, kNumJoints));  // [...,T,55,6]
  return torch::cat({rotations, translation_row(person.select(-2, kTranslationRow))}, -2);
}

// The clip frame of a first frame's root rotation R [...,3,3] and translation t [...,3] -> [...,4].
torch::Tensor frame_of_root(const torch::Tensor& R, const torch::Tensor& t) {
  return torch::cat({t, heading_of(R).unsqueeze(-1)}, -1);
}

}  // namespace

torch::Tensor yaw_rotation(const torch::Tensor& yaw) {
  auto c = torch::cos(yaw), s = torch::sin(yaw), zero = torch::zeros_like(yaw), one = torch::ones_like(yaw);
  auto shape = yaw.sizes().vec();
  shape.insert(shape.end(), {3, 3});
  return torch::stack({c, zero, s, zero, one, zero, -s, zero, c}, -1).reshape(shape);
}

torch::Tensor clip_frame_of(const torch::Tensor& person) {
  if (person.dim() < 3 || person.size(-2) != kNumRows || person.size(-1) % 3 != 0)
    fail("clip_frame_of", "expected [...,T,56,3] or [...,T,56,6] axis-angle, got " + c10::str(person.sizes()));
  auto first = person.select(-3, 0).narrow(-1, 0, 3);  // [...,56,3]
  return frame_of_root(axis_angle_to_matrix(first.select(-2, 0)), first.select(-2, kTranslationRow));
}

torch::Tensor clip_frame_of_features(const torch::Tensor& features) {
  check_rows(features, 6, "clip_frame_of_features");
  auto first = features.select(-3, 0);  // [...,56,6]
  return frame_of_root(rotation_6d_to_matrix(first.select(-2, 0)), first.select(-2, kTranslationRow).narrow(-1, 0, 3));
}

torch::Tensor translation_frame(const torch::Tensor& translation) {
  return torch::cat({translation, torch::zeros_like(translation.narrow(-1, 0, 1))}, -1);
}

torch::Tensor features_to_clip_frame(const torch::Tensor& world, const torch::Tensor& frame) {
  check_rows(world, 6, "features_to_clip_frame");
  check_frame(frame);
  const auto f = frame.to(world.dtype());
  const auto turn = turn_by(-f.select(-1, 3));  // world -> clip: R_y(-yaw)
  auto shifted = world.select(-2, kTranslationRow).narrow(-1, 0, 3) - f.narrow(-1, 0, 3).unsqueeze(-2);
  return with_root(world, turn, turn.vectors(shifted));
}

torch::Tensor features_from_clip_frame(const torch::Tensor& features, const torch::Tensor& frame) {
  check_rows(features, 6, "features_from_clip_frame");
  check_frame(frame);
  const auto f = frame.to(features.dtype());
  const auto turn = turn_by(f.select(-1, 3));  // clip -> world: R_y(yaw)
  auto back = turn.vectors(features.select(-2, kTranslationRow).narrow(-1, 0, 3)) + f.narrow(-1, 0, 3).unsqueeze(-2);
  return with_root(features, turn, back);
}

torch::Tensor person_to_features(const torch::Tensor& person, const torch::Tensor& frame) {
  check_rows(person, 3, "person_to_features");
  return features_to_clip_frame(world_features_of(person), frame);
}

torch::Tensor features_to_person(const torch::Tensor& features, const torch::Tensor& frame) {
  check_rows(features, 6, "features_to_person");
  auto world = features_from_clip_frame(features, frame);
  auto rotations = rotation_6d_to_axis_angle(world.narrow(-2, 0, kNumJoints));
  return torch::cat({rotations, world.select(-2, kTranslationRow).narrow(-1, 0, 3).unsqueeze(-2)}, -2);
}

PairFeatures pair_to_features(const torch::Tensor& pair) {
  check_rows(pair, 6, "pair_to_features");
  auto actor = pair.narrow(-1, 0, 3), reactor = pair.narrow(-1, 3, 3);
  auto frame = clip_frame_of(actor);  // [...,4]
  return {person_to_features(actor, frame), person_to_features(reactor, frame), frame};
}

torch::Tensor features_to_pair(const PairFeatures& f) {
  return torch::cat({features_to_person(f.actor, f.frame), features_to_person(f.reactor, f.frame)}, -1);
}

RotationsAndTranslation features_to_rotations(const torch::Tensor& features) {
  check_rows(features, 6, "features_to_rotations");
  return {rotation_6d_to_matrix(features.narrow(-2, 0, kNumJoints)),
          features.select(-2, kTranslationRow).narrow(-1, 0, 3)};
}

RotationsAndTranslation person_to_rotations(const torch::Tensor& person) {
  if (person.dim() < 2 || person.size(-2) != kNumRows || person.size(-1) != 3)
    fail("person_to_rotations", "expected [...,56,3], got " + c10::str(person.sizes()));
  return {axis_angle_to_matrix(person.narrow(-2, 0, kNumJoints)), person.select(-2, kTranslationRow)};
}

torch::Tensor person_joints(const Skeleton& skeleton, const torch::Tensor& person) {
  auto rt = person_to_rotations(person);
  return forward_kinematics(skeleton, rt.rotations, rt.translation).joints;
}

FeatureJoints feature_joints(const Skeleton& skeleton, const torch::Tensor& features) {
  if (features.dim() < 1 || features.size(-1) != kFeatureDim)
    fail("feature_joints", "expected [...,336], got " + c10::str(features.sizes()));
  auto shape = features.sizes().vec();
  shape.back() = kNumRows;
  shape.push_back(6);
  auto rt = features_to_rotations(features.reshape(shape));
  return {forward_kinematics(skeleton, rt.rotations, rt.translation).joints, rt};
}

namespace {

using Vec3 = std::array<double, 3>;
double dot3(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Vec3 cross3(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
Vec3 axpy(double s, const Vec3& x, const Vec3& y) { return {s * x[0] + y[0], s * x[1] + y[1], s * x[2] + y[2]}; }

// One joint's 6D -> matrix (rotation_6d_to_matrix: rows b1, b2, b3), with what its backward needs.
struct GramSchmidt {
  Vec3 a2, b1, b2, b3;
  double n1 = 0, n2 = 0;  // |a1| and |u| (u = a2 - (b1.a2) b1), each clamped at 1e-8 as the ops do
  bool clamped1 = false, clamped2 = false;

  explicit GramSchmidt(const double* d6) {
    const Vec3 a1 = {d6[0], d6[1], d6[2]};
    a2 = {d6[3], d6[4], d6[5]};
    const double l1 = std::sqrt(dot3(a1, a1));
    clamped1 = !(l1 > 1e-8);
    n1 = clamped1 ? 1e-8 : l1;
    b1 = axpy(1 / n1, a1, {0, 0, 0});
    const Vec3 u = axpy(-dot3(b1, a2), b1, a2);
    const double l2 = std::sqrt(dot3(u, u));
    clamped2 = !(l2 > 1e-8);
    n2 = clamped2 ? 1e-8 : l2;
    b2 = axpy(1 / n2, u, {0, 0, 0});
    b3 = cross3(b1, b2);
  }
  double at(int r, int c) const { return (r == 0 ? b1 : r == 1 ? b2 : b3)[c]; }

  // Row gradients g_r = dL/db_r -> dL/d(6D) into out[6].
  void backward(Vec3 g1, Vec3 g2, const Vec3& g3, double* out) const {
    const Vec3 from_b3_1 = cross3(b2, g3), from_b3_2 = cross3(g3, b1);  // b3 = b1 x b2
    for (int k = 0; k < 3; ++k) g1[k] += from_b3_1[k], g2[k] += from_b3_2[k];
    const Vec3 gu = clamped2 ? axpy(1 / n2, g2, {0, 0, 0}) : axpy(1 / n2, axpy(-dot3(b2, g2), b2, g2), {0, 0, 0});
    const Vec3 ga2 = axpy(-dot3(b1, gu), b1, gu);  // u = a2 - (b1.a2) b1
    g1 = axpy(-dot3(b1, gu), a2, axpy(-dot3(b1, a2), gu, g1));
    const Vec3 ga1 = clamped1 ? axpy(1 / n1, g1, {0, 0, 0}) : axpy(1 / n1, axpy(-dot3(b1, g1), b1, g1), {0, 0, 0});
    for (int k = 0; k < 3; ++k) out[k] = ga1[k], out[3 + k] = ga2[k];
  }
};

}  // namespace

torch::Tensor feature_joints_vjp(const Skeleton& skeleton, const torch::Tensor& features,
                                 const torch::Tensor& joints_grad) {
  if (features.dim() != 3 || features.size(1) != kNumRows || features.size(2) != 6 || joints_grad.dim() != 3 ||
      joints_grad.size(0) != features.size(0) || joints_grad.size(1) != kNumJoints || joints_grad.size(2) != 3)
    fail("feature_joints_vjp", "takes features [N,56,6] and joints_grad [N,55,3], got " + c10::str(features.sizes()) +
                                   " and " + c10::str(joints_grad.sizes()));
  const auto f = features.detach().to(torch::kCPU, torch::kFloat64).contiguous();
  const auto gj = joints_grad.detach().to(torch::kCPU, torch::kFloat64).contiguous();
  const auto offsets = skeleton.offsets(torch::kFloat64).to(torch::kCPU).contiguous();
  const double* off = offsets.data_ptr<double>();
  const int64_t N = f.size(0);
  auto out = torch::zeros({N, kNumRows, 6}, torch::kFloat64);
  std::vector<GramSchmidt> local;
  std::vector<double> G(kNumJoints * 9), gG(kNumJoints * 9), gP(kNumJoints * 3);
  for (int64_t n = 0; n < N; ++n) {
    const double* x = f.data_ptr<double>() + n * kNumRows * 6;
    double* y = out.data_ptr<double>() + n * kNumRows * 6;
    local.clear();
    for (int j = 0; j < kNumJoints; ++j) local.emplace_back(x + 6 * j);
    // Forward: the world rotations G_j = G_parent R_j (the positions are not needed backwards).
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) G[3 * r + c] = local[0].at(r, c);
    for (int j = 1; j < kNumJoints; ++j) {
      const double* Gp = &G[9 * kParents[j]];
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c)
          G[9 * j + 3 * r + c] =
              Gp[3 * r] * local[j].at(0, c) + Gp[3 * r + 1] * local[j].at(1, c) + Gp[3 * r + 2] * local[j].at(2, c);
    }
    // Backward, children before parents (kParents[j] < j): P_j = P_p + G_p o_j, G_j = G_p R_j.
    std::copy_n(gj.data_ptr<double>() + n * kNumJoints * 3, kNumJoints * 3, gP.begin());
    std::fill(gG.begin(), gG.end(), 0.0);
    for (int j = kNumJoints - 1; j >= 0; --j) {
      double gR[9];
      if (j == 0) {
        std::copy_n(&gG[0], 9, gR);
      } else {
        const int p = kParents[j];
        const double* o = off + 3 * j;
        const double* Gp = &G[9 * p];
        const double* gGj = &gG[9 * j];
        for (int r = 0; r < 3; ++r) {
          gP[3 * p + r] += gP[3 * j + r];
          for (int c = 0; c < 3; ++c) {
            gG[9 * p + 3 * r + c] += gP[3 * j + r] * o[c] + gGj[3 * r] * local[j].at(c, 0) +
                                     gGj[3 * r + 1] * local[j].at(c, 1) + gGj[3 * r + 2] * local[j].at(c, 2);
            gR[3 * r + c] = Gp[r] * gGj[c] + Gp[3 + r] * gGj[3 + c] + Gp[6 + r] * gGj[6 + c];
          }
        }
      }
      local[j].backward({gR[0], gR[1], gR[2]}, {gR[3], gR[4], gR[5]}, {gR[6], gR[7], gR[8]}, y + 6 * j);
    }
    for (int k = 0; k < 3; ++k) y[6 * kTranslationRow + k] = gP[k];  // P_0 = translation + o_0
  }
  return out.to(features.options());
}

torch::Tensor pair_joints(const Skeleton& skeleton, const torch::Tensor& pair) {
  if (pair.dim() < 2 || pair.size(-2) != kNumRows || pair.size(-1) != 6)
    fail("pair_joints", "expected [...,56,6], got " + c10::str(pair.sizes()));
  auto sizes = pair.sizes().vec();
  sizes.back() = 2;
  sizes.push_back(3);
  return person_joints(skeleton, pair.reshape(sizes).transpose(-2, -3));  // [...,2,56,3] -> [...,2,55,3]
}

CheckedMotion check_motion(const torch::Tensor& motion, const std::string& where) {
  if (!motion.is_floating_point())
    fail(where, std::string("motion must be float32 (or float64), got ") + c10::toString(motion.scalar_type()));
  auto s = motion.sizes();
  MotionKind kind;
  if (motion.dim() == 3 && s[1] == kNumRows && s[2] == 6)
    kind = MotionKind::Pair;
  else if (motion.dim() == 4 && s[2] == kNumRows && s[3] == 6)
    kind = MotionKind::PairSamples;
  else if (motion.dim() == 3 && s[1] == kNumRows && s[2] == 3)
    kind = MotionKind::Person;
  else
    fail(where, "motion has shape " + c10::str(s) +
                    ", expected [T,56,6] (a pair), [K,T,56,6] (K pairs) or [T,56,3] (one person)");
  int64_t frames = kind == MotionKind::PairSamples ? s[1] : s[0];
  if (frames < 1 || (kind == MotionKind::PairSamples && s[0] < 1))
    fail(where, "motion has no frames (shape " + c10::str(s) + ")");
  auto data = motion.to(torch::kFloat32);
  auto finite = torch::isfinite(data);
  if (!finite.all().item<bool>()) {
    auto bad = torch::nonzero(~finite)[0];
    std::string at;
    for (int64_t i = 0; i < bad.size(0); ++i) at += (i ? "," : "") + std::to_string(bad[i].item<int64_t>());
    fail(where, "motion contains NaN or Inf (first at index [" + at + "])");
  }
  return {data.contiguous(), kind};
}

torch::Tensor normalise(const torch::Tensor& x, const FeatureStats& s) {
  return (x - s.mean.to(x.device())) / s.std.to(x.device());
}

torch::Tensor denormalise(const torch::Tensor& x, const FeatureStats& s) {
  return x * s.std.to(x.device()) + s.mean.to(x.device());
}

torch::Tensor resample_motion(const torch::Tensor& motion, double from_fps, double to_fps) {
  TORCH_CHECK(motion.dim() == 3 && motion.size(1) == kNumRows && motion.size(2) % 3 == 0 && from_fps > 0 && to_fps > 0,
              "resample_motion: [T,56,3|6] and positive frame rates");
  const int64_t T = motion.size(0);
  const int64_t out_frames = int64_t(std::floor((T - 1) * to_fps / from_fps + 1e-9)) + 1;
  auto source = torch::arange(out_frames, torch::kFloat64) * (from_fps / to_fps);  // [T'] source frame times
  auto i0 = source.floor().to(torch::kLong).clamp_max(T - 1), i1 = (i0 + 1).clamp_max(T - 1);
  auto w = (source - i0.to(torch::kFloat64)).to(motion.dtype());        // [T']
  auto a = motion.index_select(0, i0), b = motion.index_select(0, i1);  // [T',56,C]
  std::vector<torch::Tensor> persons;
  for (int64_t c = 0; c < motion.size(2); c += 3) {
    auto ra = a.narrow(2, c, 3), rb = b.narrow(2, c, 3);
    auto q = slerp(matrix_to_quaternion(axis_angle_to_matrix(ra.narrow(1, 0, kNumJoints))),
                   matrix_to_quaternion(axis_angle_to_matrix(rb.narrow(1, 0, kNumJoints))),
                   w.unsqueeze(1).expand({out_frames, kNumJoints}));
    auto translation =
        torch::lerp(ra.narrow(1, kTranslationRow, 1), rb.narrow(1, kTranslationRow, 1), w.view({-1, 1, 1}));
    persons.push_back(torch::cat({quaternion_to_axis_angle(q), translation}, 1));
  }
  return torch::cat(persons, 2);
}

}  // namespace arflow
