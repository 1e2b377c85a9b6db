// src/data/synth*: the synthetic interaction benchmark: rig, causality, plausibility, diversity.
#include <iomanip>
#include <limits>

#include "arflow/dataset.h"
#include "arflow/pair_layout.h"
#include "arflow/rotation.h"
#include "../src/data/synth_internal.h"
#include "test_helpers.h"

using namespace arflow;
using namespace arflow::synth;
using arflow::testing::max_abs_diff;

namespace {
torch::Tensor joints_tensor(const Joints& J) {
  auto t = torch::empty({kNumJoints, 3}, torch::kFloat64);
  for (int j = 0; j < kNumJoints; ++j)
    for (int i = 0; i < 3; ++i) t[j][i] = J[j][i];
  return t;
}
torch::Tensor axis_angle_tensor(const Pose& p) {
  auto t = torch::empty({kNumJoints, 3}, torch::kFloat64);
  for (int j = 0; j < kNumJoints; ++j)
    for (int i = 0; i < 3; ++i) t[j][i] = p.axis_angle[j][i];
  return t;
}
}  // namespace

TEST(SynthRig, SolvedRotationsReproduceTheRigJointsThroughOurFk) {
  auto skeleton = Skeleton::default_adult();
  Rig rig(skeleton);
  Intent I;
  I.x = 0.3;
  I.z = -0.2;
  I.yaw = 0.7;
  I.lean = 0.3;
  for (int s = 0; s < 2; ++s) I.ankle[s] = Vec3(0.3 + (s == 0 ? 0.1 : -0.1), 0.08, -0.2), I.foot_yaw[s] = 0.7;
  I.hand[1] = Vec3(0.3, 1.3, 0.2);
  I.reach[1] = 1;
  Pose pose = rig.solve(I);
  auto fk = forward_kinematics(
      skeleton, axis_angle_to_matrix(axis_angle_tensor(pose)),
      torch::tensor({pose.translation[0], pose.translation[1], pose.translation[2]}, torch::kFloat64));
  EXPECT_LT(max_abs_diff(fk.joints, joints_tensor(pose.joints)), 1e-6);
  EXPECT_LT((pose.joints[7] - I.ankle[0]).norm(), 1e-6);
  EXPECT_LT((pose.joints[8] - I.ankle[1]).norm(), 1e-6);
  EXPECT_LT((pose.joints[21] - I.hand[1]).norm(), 1e-6);  // reachable: 0.55 m from the shoulder
}

namespace {

const std::vector<int> kContactClasses = {0, 2, 3, 6, 7};  // push, handshake, hug, high_five, hand_over
const std::vector<int> kDistantClasses = {4, 8, 9};        // wave, bow, point

struct Generated {
  SynthSequence seq;
  torch::Tensor joints;  // [2,T,55,3] actor, reactor (library FK of the written pair)
};

Generated make(int c, uint64_t seed, int64_t frames = 60) {
  SynthOptions o;
  o.frames = frames;
  Generated g{synth_sequence(c, seed, o), {}};
  std::vector<torch::Tensor> js;
  for (int p = 0; p < 2; ++p) {
    auto rt = person_to_rotations(g.seq.motion.narrow(-1, 3 * p, 3).to(torch::kFloat64));
    js.push_back(forward_kinematics(Skeleton::default_adult(), rt.rotations, rt.translation).joints);
  }
  g.joints = torch::stack(js);
  return g;
}

// Joint positions [2,T,55,3] in the actor's frame at frame 0 (origin at its pelvis, facing +z).
torch::Tensor canonical(const Generated& g) {
  auto R0 = axis_angle_to_matrix(g.seq.motion[0][0].narrow(0, 0, 3).to(torch::kFloat64));
  const double yaw = std::atan2(R0[0][2].item<double>(), R0[2][2].item<double>());
  auto rot = axis_angle_to_matrix(torch::tensor({0.0, -yaw, 0.0}, torch::kFloat64));
  auto origin = g.joints[0][0][0].clone();
  origin[1] = 0;
  return torch::matmul(g.joints - origin, rot.t());
}

// A small descriptor: 12 joints of one person at 8 evenly spaced frames.
torch::Tensor descriptor(const torch::Tensor& person /*[T,55,3]*/) {
  auto frames = torch::linspace(0, person.size(0) - 1, 8).to(torch::kLong);
  auto joints = torch::tensor({0, 4, 5, 7, 8, 9, 15, 16, 17, 18, 20, 21}, torch::kLong);
  return person.index_select(0, frames).index_select(1, joints).reshape({-1});
}

double nearest_centroid_accuracy(const std::vector<torch::Tensor>& train_x, const std::vector<int>& train_y,
                                 const std::vector<torch::Tensor>& test_x, const std::vector<int>& test_y,
                                 int classes) {
  std::vector<torch::Tensor> centroid(classes);
  std::vector<int> count(classes, 0);
  for (size_t i = 0; i < train_x.size(); ++i) {
    centroid[train_y[i]] = count[train_y[i]] ? centroid[train_y[i]] + train_x[i] : train_x[i].clone();
    count[train_y[i]]++;
  }
  for (int c = 0; c < classes; ++c) centroid[c] /= count[c];
  int right = 0;
  for (size_t i = 0; i < test_x.size(); ++i) {
    int best = 0;
    double best_d = 1e300;
    for (int c = 0; c < classes; ++c) {
      double d = (test_x[i] - centroid[c]).norm().item<double>();
      if (d < best_d) best_d = d, best = c;
    }
    right += best == test_y[i];
  }
  return double(right) / test_x.size();
}

}  // namespace

TEST(SynthCausality, ReactorFramesDoNotDependOnTheActorsFuture) {
  Rig rig(Skeleton::default_adult());
  SynthOptions o;
  int later_changed = 0, checks = 0;
  for (int c = 0; c < static_cast<int>(synth_class_names().size()); ++c) {
    for (uint64_t seed : {1u, 2u}) {
      const Params p = sample_params(c, seed, o);
      const auto actor = generate_actor(p, rig);
      std::vector<Joints> seen;
      for (const auto& pose : actor) seen.push_back(pose.joints);
      const auto reactor = generate_reactor(p, rig, seen);
      const int64_t delay = delay_frames(p);
      EXPECT_GE(delay, 4);   // 150 ms at 30 fps
      EXPECT_LE(delay, 12);  // 400 ms
      for (int64_t h : {10, 20, 30, 40}) {
        auto perturbed = seen;  // the actor does something else entirely after frame h
        for (int64_t k = h + 1; k < static_cast<int64_t>(seen.size()); ++k)
          for (auto& j : perturbed[k]) j = j * 0.3 + Vec3(0.4, 0.5, 0.2) * std::sin(double(k));
        const auto other = generate_reactor(p, rig, perturbed);
        for (int64_t k = 0; k < p.frames; ++k) {
          bool same = true;
          for (int j = 0; j < kNumJoints; ++j) same = same && other[k].axis_angle[j] == reactor[k].axis_angle[j];
          same = same && other[k].translation == reactor[k].translation;
          if (k <= h + delay)
            EXPECT_TRUE(same) << "class " << c << " frame " << k << " cut " << h;
          else if (!same) {
            ++later_changed;
            break;
          }
        }
        ++checks;
      }
    }
  }
  // The reactor does look at the actor: changing the actor changes later reactor frames.
  EXPECT_GT(later_changed, checks * 3 / 4) << later_changed << " of " << checks;
}

TEST(SynthDeterminism, SameSeedSameSequenceOtherSeedOtherSequence) {
  SynthOptions o;
  auto a = synth_sequence(3, 77, o), b = synth_sequence(3, 77, o), c = synth_sequence(3, 78, o);
  EXPECT_TRUE(torch::equal(a.motion, b.motion));
  EXPECT_FALSE(torch::equal(a.motion, c.motion));
  EXPECT_EQ(a.motion.sizes(), (std::vector<int64_t>{60, 56, 6}));
  o.frames = 150;
  EXPECT_EQ(synth_sequence(3, 77, o).motion.size(0), 150);
}

// dataset_entry is what write_synth_dataset draws each file's sequence from (the experiments that
// redraw a test reactor rely on it): every sequence of both files, and the entries differ.
TEST(SynthDeterminism, DatasetEntryRegeneratesEachSequenceOfTheFiles) {
  arflow::testing::TempDir dir;
  SynthOptions o;
  o.seed = 5;
  o.frames = 12;
  write_synth_dataset(dir.path().string(), 3, 12, o);
  for (int split = 0; split < 2; ++split) {
    const auto file = read_dataset(dir / (split == 0 ? "synth_train.h5" : "synth_test.h5"));
    for (size_t i = 0; i < file.sequences.size(); ++i) {
      const auto entry = dataset_entry(o.seed, split, int64_t(i));
      EXPECT_EQ(entry.class_index, file.sequences[i].label) << split << " " << i;
      EXPECT_EQ(entry.key, file.sequences[i].key);
      EXPECT_TRUE(torch::equal(synth_sequence(entry.class_index, entry.seed, o).motion, file.sequences[i].motion))
          << split << " " << i;
    }
  }
  EXPECT_NE(dataset_entry(o.seed, 0, 0).seed, dataset_entry(o.seed, 1, 0).seed);
  EXPECT_NE(dataset_entry(o.seed, 1, 0).seed, dataset_entry(o.seed + 1, 1, 0).seed);
  EXPECT_EQ(dataset_entry(o.seed, 1, 11).class_index, 1);
}

TEST(SynthPlausibility, FeetOnTheGroundJointLimitsNoSlidingNoArmThroughTorso) {
  int64_t frames = 0, floating = 0, planted_steps = 0, slides = 0;
  // Minima start at +infinity, so that what is printed and checked is what the data has.
  const double inf = std::numeric_limits<double>::infinity();
  double worst_floor = inf, worst_knee = inf, worst_elbow = inf, worst_torso = inf;
  for (int c = 0; c < 10; ++c)
    for (uint64_t seed = 0; seed < 12; ++seed) {
      auto g = make(c, 1000 + seed);
      auto J = g.joints;  // [2,T,55,3]
      const int64_t T = J.size(1);
      worst_floor = std::min(worst_floor, J.select(3, 1).min().item<double>());
      for (int p = 0; p < 2; ++p) {
        auto ankle_y = J[p].index({torch::indexing::Slice(), torch::tensor({7, 8})}).select(2, 1);  // [T,2]
        floating += (std::get<0>(ankle_y.min(1)) > 0.12).sum().item<int64_t>();
        frames += T;
        for (int side = 0; side < 2; ++side) {
          auto ankle = J[p].select(1, 7 + side);  // [T,3]
          for (int64_t k = 1; k < T; ++k) {
            if (ankle[k][1].item<double>() > 0.081 || ankle[k - 1][1].item<double>() > 0.081) continue;
            ++planted_steps;
            auto d = ankle[k] - ankle[k - 1];
            slides += std::hypot(d[0].item<double>(), d[2].item<double>()) > 0.005;
          }
        }
        // Hinges: knees flex about their +x axis, elbows about -y (left) / +y (right), never back.
        auto aa = g.seq.motion.narrow(-1, 3 * p, 3).to(torch::kFloat64);  // [T,56,3]
        for (int knee : {4, 5}) worst_knee = std::min(worst_knee, aa.select(1, knee).select(1, 0).min().item<double>());
        worst_elbow = std::min(worst_elbow, (-aa.select(1, 18).select(1, 1)).min().item<double>());
        worst_elbow = std::min(worst_elbow, aa.select(1, 19).select(1, 1).min().item<double>());
        // Wrists stay outside the torso: distance to the pelvis-neck segment.
        auto a0 = J[p].select(1, 0), a1 = J[p].select(1, 12);
        for (int wrist : {20, 21}) {
          auto w = J[p].select(1, wrist);
          auto axis = a1 - a0;
          auto u = (((w - a0) * axis).sum(1) / (axis * axis).sum(1)).clamp(0, 1).unsqueeze(1);
          worst_torso = std::min(worst_torso, (w - (a0 + u * axis)).norm(2, 1).min().item<double>());
        }
      }
    }
  std::cout << "frames " << frames << ", lowest joint " << worst_floor << " m, frames with both feet up " << floating
            << ", planted steps " << planted_steps << " sliding > 5 mm " << slides << ", knee min flexion "
            << worst_knee << ", elbow min flexion " << worst_elbow << ", wrist-torso min " << worst_torso << " m\n";
  EXPECT_GT(worst_floor, -0.03);          // nothing sinks into the floor
  EXPECT_LT(worst_floor, 0.05);           // and the lowest toe does reach it (measured 0.02 m)
  EXPECT_LT(floating, frames / 100);      // somebody standing on nothing: < 1% of frames
  EXPECT_LT(slides, planted_steps / 50);  // planted feet do not slide
  EXPECT_GT(worst_knee, -0.1);            // no knee bends backwards
  EXPECT_GT(worst_elbow, -0.1);           // no elbow hyper-extends
  EXPECT_GT(worst_torso, 0.08);           // no arm through the torso
}

TEST(SynthInteraction, ContactClassesTouchAndDistantOnesDoNot) {
  // Min over frames of the distance from the actor's hand joints (wrists, finger tips) to the
  // reactor's joints; a body's surface is within ~0.12 m of its nearest joint.
  auto hands_to_body = [](const torch::Tensor& J) {
    auto hands = J[0].index({torch::indexing::Slice(), torch::tensor({20, 21, 27, 30, 42, 45})});  // [T,6,3]
    return torch::cdist(hands, J[1]).min().item<double>();
  };
  for (int c : kContactClasses) {
    int touching = 0;
    for (uint64_t seed = 0; seed < 20; ++seed) touching += hands_to_body(make(c, 500 + seed).joints) < 0.12;
    EXPECT_GE(touching, 18) << synth_class_names()[c];
  }
  for (int c : kDistantClasses) {
    int apart = 0;
    for (uint64_t seed = 0; seed < 20; ++seed) {
      auto J = make(c, 500 + seed).joints;
      apart += torch::cdist(J[0].reshape({-1, 55, 3}), J[1].reshape({-1, 55, 3})).min().item<double>() > 0.3;
    }
    EXPECT_GE(apart, 18) << synth_class_names()[c];
  }
  // The per-class means docs/synthetic_benchmark.md quotes, printed from the same 20 sequences per class.
  std::cout << "mean minimum hand-to-partner distance (m):";
  for (int c = 0; c < 10; ++c) {
    double sum = 0;
    for (uint64_t seed = 0; seed < 20; ++seed) sum += hands_to_body(make(c, 500 + seed).joints);
    std::cout << " " << synth_class_names()[c] << " " << std::fixed << std::setprecision(2) << sum / 20;
  }
  std::cout << "\n";
}

TEST(SynthClasses, DistinguishableByANearestCentroidClassifier) {
  std::vector<torch::Tensor> train_both, train_reactor, test_both, test_reactor;
  std::vector<int> train_y, test_y;
  for (int c = 0; c < 10; ++c)
    for (uint64_t i = 0; i < 40; ++i) {
      auto J = canonical(make(c, 9000 + i));
      auto both = torch::cat({descriptor(J[0]), descriptor(J[1])}), reactor = descriptor(J[1]);
      if (i < 30)
        train_both.push_back(both), train_reactor.push_back(reactor), train_y.push_back(c);
      else
        test_both.push_back(both), test_reactor.push_back(reactor), test_y.push_back(c);
    }
  const double both = nearest_centroid_accuracy(train_both, train_y, test_both, test_y, 10);
  const double reactor = nearest_centroid_accuracy(train_reactor, train_y, test_reactor, test_y, 10);
  std::cout << "nearest-centroid accuracy (chance 0.10): both persons " << both << ", reactor only " << reactor << "\n";
  EXPECT_GT(both, 0.5);
  EXPECT_GT(reactor, 0.35);
}

TEST(SynthStyles, ResponsesWithinAClassDifferByStyle) {
  // For each class: reactor trajectories (in the actor's frame) of different styles are further
  // apart than those of the same style.
  int classes_with_distinct_styles = 0;
  for (int c = 0; c < 10; ++c) {
    std::vector<std::pair<int, torch::Tensor>> r;
    for (uint64_t i = 0; i < 24; ++i) {
      auto g = make(c, 7000 + i);
      auto J = canonical(g)[1];
      r.push_back(
          {g.seq.style, (J - J[0][0]).index({torch::indexing::Slice(), torch::tensor({0, 15, 20, 21})}).reshape({-1})});
    }
    double within = 0, between = 0;
    int nw = 0, nb = 0;
    for (size_t a = 0; a < r.size(); ++a)
      for (size_t b = a + 1; b < r.size(); ++b) {
        const double d = (r[a].second - r[b].second).norm().item<double>();
        if (r[a].first == r[b].first)
          within += d, ++nw;
        else
          between += d, ++nb;
      }
    if (nw && nb && between / nb > 1.15 * within / nw) ++classes_with_distinct_styles;
  }
  EXPECT_GE(classes_with_distinct_styles, 7);
}

// ---------------------------------------------------------------- role switching (synth_roles.cpp)

namespace {
// Mean joint move of each person from frame h-1 to h: pair [T,56,6] -> [T-1,2] metres.
torch::Tensor pair_steps(const torch::Tensor& pair) {
  auto joints = pair_joints(Skeleton::default_adult(), pair);  // [T,2,55,3]
  const int64_t T = joints.size(0);
  return (joints.narrow(0, 1, T - 1) - joints.narrow(0, 0, T - 1)).norm(2, -1).mean(-1);
}
}  // namespace

TEST(SynthRoles, SegmentsAlternateAndJoinWithoutAJump) {
  SynthOptions options;
  const auto seq = synth_role_switching_sequence(5, 4, options);
  ASSERT_EQ(seq.motion.sizes(), (std::vector<int64_t>{240, kNumRows, 6}));
  ASSERT_EQ(seq.classes.size(), 4u);
  EXPECT_EQ(seq.segment_frames, 60);
  auto steps = pair_steps(seq.motion);  // [239,2]
  double seam = 0, blend = 0;
  std::vector<float> other;
  for (int64_t h = 1; h < 240; ++h) {
    const auto step = steps[h - 1].max().item<float>();
    if (h % 60 == 0) seam = std::max<double>(seam, step);
    if (h % 60 < 15 && h >= 60) blend = std::max<double>(blend, step);
    if (h % 60 >= 15) other.push_back(step);
  }
  std::sort(other.begin(), other.end());
  const double p95 = other[other.size() * 95 / 100];
  std::cout << "role switching seams: largest joint move " << seam << " m/frame at a seam, " << blend
            << " within a blend (15 frames), elsewhere 95th percentile " << p95 << ", largest " << other.back() << "\n";
  EXPECT_LT(seam, 0.05);  // 1.5 m/s mean joint speed: a step, not a jump
  EXPECT_LT(seam, 2 * p95);
  EXPECT_LT(blend, 1.25 * other.back());  // the join moves no faster than the interactions themselves
  // the roles change once per segment, when its actor starts (onset 0.05-0.3 s: frames 1..9)
  ASSERT_EQ(seq.switches.size(), 3u);
  for (int s = 1; s < 4; ++s) {
    EXPECT_GE(seq.switches[s - 1], 60 * s);
    EXPECT_LE(seq.switches[s - 1], 60 * s + 9);
  }
  for (int c : seq.classes) EXPECT_TRUE(c == 0 || c == 1 || c == 5 || c == 9) << c;  // push, punch, kick, point
}

TEST(SynthRoles, ASegmentNeverChangesWhatCameBefore) {
  SynthOptions options;
  options.frames = 40;
  const auto three = synth_role_switching_sequence(11, 3, options),
             four = synth_role_switching_sequence(11, 4, options);
  EXPECT_EQ(max_abs_diff(four.motion.narrow(0, 0, 120), three.motion), 0);
  EXPECT_EQ(three.first_actor, four.first_actor);
  // the other seed, another sequence
  EXPECT_GT(max_abs_diff(synth_role_switching_sequence(12, 3, options).motion, three.motion), 0.1);
}
