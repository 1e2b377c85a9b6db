// Role-switching sequences of the synthetic benchmark (paper App. B.5; docs/synthetic_benchmark.md, "Role
// switching"): segments of the plain benchmark's interactions in which the acting person alternates
// (A punches and B dodges, then B pushes and A staggers, ...), joined into one continuous motion.
//
// How a segment joins the previous one, frame k = 1..L of its own L+1 generated frames (its frame 0
// is dropped so that no pose repeats at the seam):
//   1. a rigid yaw + ground translation maps the segment's first pair of pelvises (midpoint and the
//      line between them) onto the previous segment's last one;
//   2. what still differs at the seam (each joint's rotation, each root translation) is added back
//      and decays to nothing over the first kBlendFrames frames (smoothstep).
// Each segment's reactor is the plain benchmark's delay-line reactor of that segment's actor, and
// the join reads only the previous segment's last frame, so every frame stays causal with respect
// to whoever acts in it.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iterator>

#include "arflow/dataset.h"
#include "arflow/errors.h"
#include "arflow/pair_layout.h"
#include "progress.h"
#include "role_annotation.h"
#include "synth.h"
#include "synth_internal.h"

namespace arflow {

namespace {

constexpr int64_t kBlendFrames = 15;  // 0.5 s at 30 fps
// The classes whose actor and reactor move differently (push / stagger back, punch / dodge, kick /
// step aside, point / look there). In the others both persons do the same (shake hands, hug,
// wave, high five, bow), so who acts shows only in who started first, which no one person's own
// motion can tell: a causal role classifier could not be right there (docs/roles.md).
constexpr int kRoleClasses[] = {0, 1, 5, 9};

using synth::Mat3;
using synth::Vec3;

// One person's frame: 55 joint rotations (axis-angle; the root's is global) + the root translation.
struct PersonFrame {
  std::array<Vec3, kNumJoints> rotation;
  Vec3 translation;
};
using Track = std::vector<PersonFrame>;

Mat3 to_matrix(const Vec3& axis_angle) {
  const double angle = axis_angle.norm();
  if (angle < 1e-12) return Mat3::Identity();
  return Eigen::AngleAxisd(angle, axis_angle / angle).toRotationMatrix();
}
Vec3 to_axis_angle(const Mat3& R) {
  const Eigen::AngleAxisd a(R);
  return a.axis() * a.angle();
}
// The rotation R scaled to w of its angle (the slerp from the identity).
Mat3 fraction_of(const Mat3& R, double w) {
  const Eigen::AngleAxisd a(R);
  return Eigen::AngleAxisd(a.angle() * w, a.axis()).toRotationMatrix();
}
double heading(const Vec3& v) { return std::atan2(v.x(), v.z()); }  // rot_y(heading) * +z ~ v

// pair: [T,56,6] -> the track of the person in channels 3*person.
Track person_track(const torch::Tensor& pair, int person) {
  const auto a = pair.accessor<float, 3>();
  Track track(pair.size(0));
  for (int64_t k = 0; k < pair.size(0); ++k) {
    for (int j = 0; j < kNumJoints; ++j)
      track[k].rotation[j] = Vec3(a[k][j][3 * person], a[k][j][3 * person + 1], a[k][j][3 * person + 2]);
    track[k].translation = Vec3(a[k][kTranslationRow][3 * person], a[k][kTranslationRow][3 * person + 1],
                                a[k][kTranslationRow][3 * person + 2]);
  }
  return track;
}

// Rotates a frame by `yaw` about the vertical axis through the world origin, then moves it by
// `shift`: the pelvis (translation + rest pelvis) is what moves rigidly.
PersonFrame moved(const PersonFrame& f, const Mat3& yaw, const Vec3& shift, const Vec3& rest_pelvis) {
  PersonFrame out = f;
  out.rotation[0] = to_axis_angle(yaw * to_matrix(f.rotation[0]));
  out.translation = yaw * (f.translation + rest_pelvis) + shift - rest_pelvis;
  return out;
}

// Appends frames 1..L of the segment (persons A, B) to the tracks, joined as the header says.
void append_segment(std::array<Track, 2>& tracks, const std::array<Track, 2>& segment, const Vec3& rest_pelvis) {
  Mat3 yaw = Mat3::Identity();
  Vec3 shift = Vec3::Zero();
  if (!tracks[0].empty()) {
    auto pelvis = [&](const PersonFrame& f) { return f.translation + rest_pelvis; };
    const Vec3 p_a = pelvis(tracks[0].back()), p_b = pelvis(tracks[1].back());
    const Vec3 q_a = pelvis(segment[0][0]), q_b = pelvis(segment[1][0]);
    yaw = synth::rot_y(heading(p_b - p_a) - heading(q_b - q_a));
    shift = (p_a + p_b) / 2 - yaw * (q_a + q_b) / 2;
    shift.y() = 0;
  }
  for (int person = 0; person < 2; ++person) {
    const int64_t L = static_cast<int64_t>(segment[person].size()) - 1;
    const PersonFrame first = moved(segment[person][0], yaw, shift, rest_pelvis);
    std::array<Mat3, kNumJoints> seam_rotation;
    Vec3 seam_translation = Vec3::Zero();
    for (int j = 0; j < kNumJoints; ++j) seam_rotation[j] = Mat3::Identity();
    if (!tracks[person].empty()) {
      const PersonFrame& last = tracks[person].back();
      for (int j = 0; j < kNumJoints; ++j)
        seam_rotation[j] = to_matrix(last.rotation[j]) * to_matrix(first.rotation[j]).transpose();
      seam_translation = last.translation - first.translation;
    }
    for (int64_t k = 1; k <= L; ++k) {
      const double u = std::min(1.0, double(k) / kBlendFrames), w = u * u * (3 - 2 * u);  // 0 -> 1
      PersonFrame f = moved(segment[person][k], yaw, shift, rest_pelvis);
      for (int j = 0; j < kNumJoints; ++j)
        f.rotation[j] = to_axis_angle(fraction_of(seam_rotation[j], 1 - w) * to_matrix(f.rotation[j]));
      f.translation += (1 - w) * seam_translation;
      tracks[person].push_back(f);
    }
  }
}

torch::Tensor to_pair_tensor(const std::array<Track, 2>& tracks) {
  const int64_t T = static_cast<int64_t>(tracks[0].size());
  auto pair = torch::zeros({T, kNumRows, 6});
  auto a = pair.accessor<float, 3>();
  for (int64_t k = 0; k < T; ++k)
    for (int person = 0; person < 2; ++person) {
      const PersonFrame& f = tracks[person][k];
      for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < kNumJoints; ++j) a[k][j][3 * person + i] = static_cast<float>(f.rotation[j][i]);
        a[k][kTranslationRow][3 * person + i] = static_cast<float>(f.translation[i]);
      }
    }
  return pair;
}

}  // namespace

RoleSwitchingSequence synth_role_switching_sequence(uint64_t seed, int segments, const SynthOptions& options) {
  if (segments < 1) fail("synth", "a role-switching sequence needs at least 1 segment");
  static const synth::Rig rig(Skeleton::default_adult());
  synth::Random r(seed);
  RoleSwitchingSequence out;
  out.first_actor = r.integer(2);
  out.segment_frames = options.frames;
  SynthOptions segment_options = options;
  segment_options.frames = options.frames + 1;  // its frame 0 is the seam, dropped
  std::array<Track, 2> tracks;
  for (int s = 0; s < segments; ++s) {
    const int c = kRoleClasses[r.integer(static_cast<int>(std::size(kRoleClasses)))];
    const uint64_t segment_seed = r.next();
    out.classes.push_back(c);
    const auto pair = synth_sequence(c, segment_seed, segment_options).motion;  // actor 0:3, reactor 3:6
    const int actor = (out.first_actor + s) % 2;                                // the person acting now
    if (s > 0) {  // the roles change when the new actor starts: its onset (frame 0 is dropped)
      const auto onset = std::llround(synth::sample_params(c, segment_seed, segment_options).onset * options.fps);
      out.switches.push_back(s * options.frames + std::max<int64_t>(0, onset - 1));
    }
    std::array<Track, 2> segment;
    segment[actor] = person_track(pair, 0);
    segment[1 - actor] = person_track(pair, 1);
    append_segment(tracks, segment, rig.rest()[0]);
  }
  out.motion = to_pair_tensor(tracks);
  return out;
}

void write_role_switching_dataset(const std::string& dir, int64_t train, int64_t test, const SynthOptions& options) {
  if (train < 1 || test < 1) fail("synth", "train and test (sequence counts) must be at least 1");
  if (options.frames < kBlendFrames + 1)
    fail("synth", "frames (one segment) must be at least " + std::to_string(kBlendFrames + 1));
  if (!(options.fps > 0)) fail("synth", "fps must be positive");
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) fail(dir, "cannot create the folder (" + ec.message() + ")");
  Progress progress("synth", train + test);
  int64_t done = 0;
  for (int split = 0; split < 2; ++split) {
    std::vector<RawSequence> sequences;
    for (int64_t i = 0; i < (split == 0 ? train : test); ++i) {
      check_interrupted();
      const uint64_t seed =
          synth::Random(options.seed * 0x100000001B3ULL + (uint64_t(split) << 40) + (1ULL << 39) + uint64_t(i)).next();
      const int segments = 3 + static_cast<int>(seed % 2);  // 3 or 4: at least two switches
      auto seq = synth_role_switching_sequence(seed, segments, options);
      char key[48];
      std::snprintf(key, sizeof key, "N%06lldA%03d", static_cast<long long>(i), seq.classes[0] + 1);
      auto attributes = RoleAnnotation{seq.first_actor, seq.switches}.attributes();  // who acts when
      attributes["segment_frames"] = double(seq.segment_frames);                     // Tab. B.6's segments
      for (int s = 0; s < segments; ++s) attributes["class_" + std::to_string(s)] = seq.classes[s];
      sequences.push_back({key, seq.motion, seq.classes[0], attributes});
      progress.update(++done);
    }
    write_dataset(dir + (split == 0 ? "/roles_train.h5" : "/roles_test.h5"), synth_class_names(), sequences);
  }
  progress.finish();
}

}  // namespace arflow
