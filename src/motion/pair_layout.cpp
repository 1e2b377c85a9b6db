#include "arflow/pair_layout.h"

#include <cmath>

#include "arflow/errors.h"
#include "arflow/files.h"
#include "arflow/rotation.h"

namespace arflow {

using torch::indexing::Ellipsis;
using torch::indexing::Slice;

namespace {

void check_rows(const torch::Tensor& x, int64_t channels, const char* what) {
  if (x.dim() < 3 || x.size(-2) != kNumRows || x.size(-1) != channels)
    fail(what, "expected [...,T,56," + std::to_string(channels) + "], got " + c10::str(x.sizes()));
}

// origin [...,3] -> [...,1,3], broadcastable against a translation row [...,T,3]
torch::Tensor per_frame(const torch::Tensor& origin) { return origin.unsqueeze(-2); }

}  // namespace

torch::Tensor person_to_features(const torch::Tensor& person, const torch::Tensor& origin) {
  check_rows(person, 3, "person_to_features");
  auto rotations = axis_angle_to_rotation_6d(person.narrow(-2, 0, kNumJoints));  // [...,T,55,6]
  auto translation = person.select(-2, kTranslationRow) - per_frame(origin);     // [...,T,3]
  auto padded = torch::cat({translation, torch::zeros_like(translation)}, -1);   // [...,T,6]
  return torch::cat({rotations, padded.unsqueeze(-2)}, -2);
}

torch::Tensor features_to_person(const torch::Tensor& features, const torch::Tensor& origin) {
  check_rows(features, 6, "features_to_person");
  auto rotations = rotation_6d_to_axis_angle(features.narrow(-2, 0, kNumJoints));
  auto translation = features.select(-2, kTranslationRow).narrow(-1, 0, 3) + per_frame(origin);
  return torch::cat({rotations, translation.unsqueeze(-2)}, -2);
}

PairFeatures pair_to_features(const torch::Tensor& pair) {
  check_rows(pair, 6, "pair_to_features");
  auto actor = pair.narrow(-1, 0, 3), reactor = pair.narrow(-1, 3, 3);
  auto origin = origin_of(actor);  // [...,3]
  return {person_to_features(actor, origin), person_to_features(reactor, origin), origin};
}

torch::Tensor features_to_pair(const PairFeatures& f) {
  return torch::cat({features_to_person(f.actor, f.origin), features_to_person(f.reactor, f.origin)},
                    -1);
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
    fail(where, std::string("motion must be float32 (or float64), got ") +
                    c10::toString(motion.scalar_type()));
  auto s = motion.sizes();
  MotionKind kind;
  if (motion.dim() == 3 && s[1] == kNumRows && s[2] == 6) kind = MotionKind::Pair;
  else if (motion.dim() == 4 && s[2] == kNumRows && s[3] == 6) kind = MotionKind::PairSamples;
  else if (motion.dim() == 3 && s[1] == kNumRows && s[2] == 3) kind = MotionKind::Person;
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

torch::Tensor origin_of(const torch::Tensor& person) {
  return person.select(-3, 0).select(-2, kTranslationRow).narrow(-1, 0, 3);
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
  auto w = (source - i0.to(torch::kFloat64)).to(motion.dtype());                    // [T']
  auto a = motion.index_select(0, i0), b = motion.index_select(0, i1);            // [T',56,C]
  std::vector<torch::Tensor> persons;
  for (int64_t c = 0; c < motion.size(2); c += 3) {
    auto ra = a.narrow(2, c, 3), rb = b.narrow(2, c, 3);
    auto q = slerp(matrix_to_quaternion(axis_angle_to_matrix(ra.narrow(1, 0, kNumJoints))),
                   matrix_to_quaternion(axis_angle_to_matrix(rb.narrow(1, 0, kNumJoints))),
                   w.unsqueeze(1).expand({out_frames, kNumJoints}));
    auto translation = torch::lerp(ra.narrow(1, kTranslationRow, 1), rb.narrow(1, kTranslationRow, 1), w.view({-1, 1, 1}));
    persons.push_back(torch::cat({quaternion_to_axis_angle(q), translation}, 1));
  }
  return torch::cat(persons, 2);
}

}  // namespace arflow
