// src/physics: capsule geometry (segment distances, SDF), the physical metrics (IV Eq. 25, IF
// Eq. 26, skate) and the guidance losses (L_pene Eq. 10, the foot-slide term of App. D.4).
#include <cmath>

#include "arflow/body.h"
#include "arflow/foot_lock.h"
#include "arflow/pair_layout.h"
#include "arflow/physics.h"
#include "test_helpers.h"

using namespace arflow;
using arflow::testing::max_abs_diff;
using arflow::testing::random_person;

namespace {

torch::Tensor vec(double x, double y, double z) { return torch::tensor({x, y, z}, torch::kFloat64); }

// One capsule per frame: [1,1,3] ends, radius [1].
Capsules one(const torch::Tensor& a, const torch::Tensor& b, double r) {
  return {a.view({1, 1, 3}), b.view({1, 1, 3}), torch::tensor({r}, torch::kFloat64)};
}

// A person standing (rest pose with small random joint rotations) at a root translation: [T,55,3].
torch::Tensor standing(int64_t T, const torch::Tensor& translation, double wiggle = 0.15, uint64_t seed = 1) {
  torch::manual_seed(seed);
  auto person = torch::zeros({T, kNumRows, 3}, torch::kFloat64);
  person.narrow(1, 1, kNumJoints - 1).copy_(torch::randn({T, kNumJoints - 1, 3}, torch::kFloat64) * wiggle);
  person.select(1, kTranslationRow).copy_(translation.expand({T, 3}));
  return person_joints(Skeleton::default_adult(), person);
}

// Closest distance of two segments by dense sampling of both (float64).
double brute_segment_distance(const torch::Tensor& p1, const torch::Tensor& q1, const torch::Tensor& p2,
                              const torch::Tensor& q2) {
  auto u = torch::linspace(0, 1, 2001, torch::kFloat64).unsqueeze(-1);
  auto a = p1 + u * (q1 - p1), b = p2 + u * (q2 - p2);  // [2001,3]
  return torch::cdist(a, b).min().item<double>();
}

}  // namespace

// ---------------------------------------------------------------- geometry

TEST(Capsule, SdfIsTheClosedFormNegativeInsideZeroOnTheSurfaceUnitGradientOutside) {
  auto c = one(vec(0, 0, 0), vec(0, 0.4, 0), 0.1);
  auto sdf = [&](const torch::Tensor& p) { return capsule_sdf(p.view({1, 1, 3}), c).squeeze(); };
  EXPECT_NEAR(sdf(vec(0, 0.2, 0)).item<double>(), -0.1, 1e-12);                                     // on the axis: -r
  EXPECT_NEAR(sdf(vec(0.1, 0.3, 0)).item<double>(), 0.0, 1e-12);                                    // on the side
  EXPECT_NEAR(sdf(vec(0, 0.5, 0)).item<double>(), 0.0, 1e-12);                                      // on the top cap
  EXPECT_NEAR(sdf(vec(0.3, 0.7, 0.4)).item<double>(), std::sqrt(0.09 + 0.09 + 0.16) - 0.1, 1e-12);  // past the end
  EXPECT_NEAR(sdf(vec(0.03, 0.1, -0.04)).item<double>(), 0.05 - 0.1, 1e-12);                        // inside
  torch::manual_seed(3);
  for (int i = 0; i < 20; ++i) {  // outside: |grad| = 1
    auto p = (torch::randn({3}, torch::kFloat64) * 0.5).requires_grad_(true);
    auto d = sdf(p);
    if (d.item<double>() <= 1e-3) continue;
    auto g = torch::autograd::grad({d}, {p})[0];
    EXPECT_NEAR(g.norm().item<double>(), 1.0, 1e-9);
  }
}

TEST(Capsule, SegmentDistanceMatchesDenseSamplingAlsoForPointsAndParallelSegments) {
  torch::manual_seed(5);
  for (int i = 0; i < 40; ++i) {
    auto p1 = torch::randn({3}, torch::kFloat64), q1 = torch::randn({3}, torch::kFloat64);
    auto p2 = torch::randn({3}, torch::kFloat64), q2 = torch::randn({3}, torch::kFloat64);
    if (i % 5 == 1) q1 = p1.clone();  // a point and a segment
    if (i % 5 == 2) q2 = p2.clone();
    if (i % 5 == 3) q1 = p1.clone(), q2 = p2.clone();  // two points
    if (i % 5 == 4) q2 = p2 + (q1 - p1) * 0.7;         // parallel
    const double d = segment_segment_distance(p1, q1, p2, q2).item<double>();
    EXPECT_NEAR(d, brute_segment_distance(p1, q1, p2, q2), 2e-3) << i;
    EXPECT_LE(d, brute_segment_distance(p1, q1, p2, q2) + 1e-12) << i;  // the exact one is never larger
  }
  // batched like the single calls
  auto P = torch::randn({4, 5, 3}, torch::kFloat64), Q = torch::randn({4, 5, 3}, torch::kFloat64);
  auto batched = segment_segment_distance(P, Q, P.flip(0), Q.flip(1));
  EXPECT_NEAR(batched[2][3].item<double>(),
              segment_segment_distance(P[2][3], Q[2][3], P.flip(0)[2][3], Q.flip(1)[2][3]).item<double>(), 1e-14);
}

// ---------------------------------------------------------------- IV / IF

TEST(Intersection, TwoSpheresGiveTheLensVolumeAndApartNothing) {
  const double r = 0.1;
  torch::manual_seed(11);
  for (double d : {0.05, 0.1, 0.15, 0.05, 0.1, 0.15, 0.1, 0.15}) {
    auto c = torch::rand({3}, torch::kFloat64);  // anywhere against the lattice
    auto dir = torch::randn({3}, torch::kFloat64);
    dir = dir / dir.norm();
    auto a = one(c, c, r), b = one(c + d * dir, c + d * dir, r);
    const double lens = M_PI * (4 * r + d) * std::pow(2 * r - d, 2) / 12;  // closed form, equal radii
    const double v = intersection_volume(a, b)[0].item<double>();
    EXPECT_NEAR(v / lens, 1.0, 0.02) << d;
    EXPECT_TRUE(capsules_intersect(a, b)[0].item<bool>());
    EXPECT_EQ(intersection_volume(b, a)[0].item<double>(), v);  // symmetric
  }
  auto a = one(vec(0, 1, 0), vec(0, 1, 0), r), apart = one(vec(0.2001, 1, 0), vec(0.2001, 1, 0), r);
  EXPECT_EQ(intersection_volume(a, apart)[0].item<double>(), 0.0);
  EXPECT_FALSE(capsules_intersect(a, apart)[0].item<bool>());
  auto touching = one(vec(0.1999, 1, 0), vec(0.1999, 1, 0), r);  // overlap too thin for the lattice: IF sees it
  EXPECT_TRUE(capsules_intersect(a, touching)[0].item<bool>());
}

TEST(Intersection, ACapsuleInsideAnotherGivesItsOwnVolumeCountedOnce) {
  auto big = one(vec(0, 0, 0), vec(0.6, 0.1, 0), 0.2);
  auto small = one(vec(0.2, 0.05, 0.02), vec(0.4, 0.08, -0.01), 0.1);
  const double length = (vec(0.4, 0.08, -0.01) - vec(0.2, 0.05, 0.02)).norm().item<double>();
  const double volume = M_PI * 0.01 * length + 4.0 / 3.0 * M_PI * 0.001;
  EXPECT_NEAR(intersection_volume(big, small)[0].item<double>() / volume, 1.0, 0.02);
  // Three copies of the big capsule in one body: the union, not three times it.
  Capsules three{big.start.expand({1, 3, 3}), big.end.expand({1, 3, 3}), torch::full({3}, 0.2, torch::kFloat64)};
  EXPECT_NEAR(intersection_volume(three, small)[0].item<double>() / volume, 1.0, 0.02);
}

// The column count against the definition, point by point: every lattice centre of a box around
// both bodies tested against every capsule (capsule_sdf < 0 in both), float64. Two standing bodies
// 0.1 m apart and in one place, and single capsules with level, vertical and zero-length axes.
TEST(Intersection, TheColumnCountEqualsEveryLatticeCentreTestedOneByOne) {
  double h = 0.03;
  auto brute = [&](const Capsules& a, const Capsules& b) {  // one frame: [1,C,3] -> cells inside both
    auto box = [&](const Capsules& c) {                     // lattice index range around the capsules, [3] each
      auto ends = torch::cat({c.start[0], c.end[0]});
      return std::make_pair(torch::floor(std::get<0>(ends.min(0)) / h - 10),
                            torch::ceil(std::get<0>(ends.max(0)) / h + 10));
    };
    auto [lo_a, hi_a] = box(a);
    auto [lo_b, hi_b] = box(b);
    auto lo = torch::maximum(lo_a, lo_b), hi = torch::minimum(hi_a, hi_b);
    std::vector<torch::Tensor> axis;
    for (int d = 0; d < 3; ++d)
      axis.push_back((torch::arange(lo[d].item<double>(), hi[d].item<double>(), torch::kFloat64) + 0.5) * h);
    auto grid = torch::stack(torch::meshgrid(axis, "ij"), -1).reshape({-1, 3});  // [M,3]
    Capsules a1{a.start[0], a.end[0], a.radius}, b1{b.start[0], b.end[0], b.radius};
    int64_t inside = 0;
    for (auto part : grid.split(100'000))
      inside += ((capsule_sdf(part, a1) < 0) & (capsule_sdf(part, b1) < 0)).sum().item<int64_t>();
    return inside;
  };
  auto cells = [&](const Capsules& a, const Capsules& b) {
    return int64_t(std::llround(intersection_volume(a, b, h)[0].item<double>() / (h * h * h)));
  };
  for (double apart : {0.0, 0.1}) {
    auto a = body_capsules(standing(1, vec(0.013, 0.9, -0.021), 0.4, 5));
    auto b = body_capsules(standing(1, vec(0.013 + apart, 0.9, 0.004), 0.4, 6));
    const auto expected = brute(a, b);
    EXPECT_GT(expected, 300) << apart;
    EXPECT_EQ(cells(a, b), expected) << apart;
  }
  h = 0.02;
  // Off the lattice's exact ties (a centre at exactly a radius away counts as outside in one and
  // inside in the other: measure zero, but not in a test whose ends sit on the lattice).
  auto level = one(vec(-0.3031, 1.0017, 0.0113), vec(0.2977, 1.0017, 0.0113), 0.1207);
  auto upright = one(vec(0.0517, 0.7009, 0.0329), vec(0.0517, 1.3021, 0.0329), 0.1013);
  auto slanted = one(vec(-0.2, 0.8, -0.2), vec(0.25, 1.2, 0.15), 0.09);
  auto ball = one(vec(0.1011, 1.0203, 0.0027), vec(0.1011, 1.0203, 0.0027), 0.1493);
  for (auto [p, q] :
       {std::pair{level, upright}, {level, slanted}, {upright, slanted}, {ball, slanted}, {ball, level}}) {
    const auto expected = brute(p, q);
    EXPECT_GT(expected, 20);
    EXPECT_EQ(cells(p, q), expected);
    EXPECT_EQ(cells(q, p), expected);
  }
}

TEST(Intersection, BodiesInChunksAndBatchesGiveTheSameFrames) {
  auto a = standing(300, vec(0, 0, 0), 0.3, 2);
  auto shift = torch::linspace(0.25, 1.2, 300, torch::kFloat64).view({300, 1, 1}) * vec(0, 0, 1);
  auto b = standing(300, vec(0, 0, 0), 0.3, 3) + shift;  // walks away from a: overlap, then none
  auto A = body_capsules(a), B = body_capsules(b);
  auto iv = intersection_volume(A, B);
  auto hit = capsules_intersect(A, B);
  EXPECT_GT(iv[0].item<double>(), 1e-4);  // 0.25 m apart: more than 100 cm³
  EXPECT_EQ(iv[299].item<double>(), 0.0);
  EXPECT_FALSE(hit[299].item<bool>());
  EXPECT_TRUE(torch::equal(hit.logical_not(), hit.logical_not() & (iv == 0)));  // no volume without an intersection
  for (int64_t t : {0, 100, 255, 256, 299}) {
    Capsules a1{A.start.narrow(0, t, 1), A.end.narrow(0, t, 1), A.radius};
    Capsules b1{B.start.narrow(0, t, 1), B.end.narrow(0, t, 1), B.radius};
    EXPECT_EQ(intersection_volume(a1, b1)[0].item<double>(), iv[t].item<double>()) << t;
  }
}

TEST(PhysicalMetrics, IfAndIvOfPairsAndTheSkateOfASlidingFoot) {
  const int64_t T = 6;
  auto a = standing(T, vec(0, 0, 0), 0.0);
  auto far = standing(T, vec(3, 0, 0), 0.0);
  auto near = standing(T, vec(0.3, 0, 0.05), 0.0);  // side by side, the arms and shoulders overlapping
  auto m_far = physical_metrics(torch::stack({a, far}).unsqueeze(0));
  EXPECT_EQ(m_far.if_percent, 0.0);
  EXPECT_EQ(m_far.iv_cm3, 0.0);
  EXPECT_EQ(m_far.frames, T);
  EXPECT_EQ(m_far.skate_cm, 0.0);  // standing still
  // half the pairs overlap in every frame: IF 50 %, IV half the overlapping pair's volume
  auto both = torch::stack({torch::stack({a, far}), torch::stack({a, near})});
  auto m = physical_metrics(both);
  EXPECT_NEAR(m.if_percent, 50.0, 1e-9);
  auto alone = physical_metrics(torch::stack({a, near}).unsqueeze(0));
  EXPECT_NEAR(m.iv_cm3, alone.iv_cm3 / 2, 1e-6);
  EXPECT_GT(alone.iv_cm3, 10);
  // A person gliding 1 cm a frame along x with the feet on the floor: skate 1 cm. Lifted 10 cm
  // above the known person's floor for the whole clip: not in contact, no skate.
  auto glide = far + torch::arange(T, torch::kFloat64).view({T, 1, 1}) * vec(0.01, 0, 0);
  EXPECT_NEAR(physical_metrics(torch::stack({a, glide}).unsqueeze(0)).skate_cm, 1.0, 1e-9);
  auto lifted = glide + vec(0, 0.1, 0);
  EXPECT_EQ(physical_metrics(torch::stack({a, lifted}).unsqueeze(0)).skate_cm, 0.0);
  EXPECT_THROW(physical_metrics(a), std::exception);
}

// Jitter: 0 at rest and in uniform motion; an offset of +-d alternating from frame to frame gives
// second differences of length 4d; only the generated person (person 1) counts.
TEST(PhysicalMetrics, JitterIsZeroForUniformMotionAndFourTimesAnAlternatingOffset) {
  const int64_t T = 7;
  auto a = standing(T, vec(0, 0, 0), 0.0), far = standing(T, vec(3, 0, 0), 0.0);
  auto glide = far + torch::arange(T, torch::kFloat64).view({T, 1, 1}) * vec(0.01, 0, 0);
  EXPECT_EQ(physical_metrics(torch::stack({a, far}).unsqueeze(0)).jitter_mm, 0.0);
  EXPECT_NEAR(physical_metrics(torch::stack({a, glide}).unsqueeze(0)).jitter_mm, 0.0, 1e-9);
  const double d = 0.002;  // m
  auto sign = torch::tensor({1.0, -1.0, 1.0, -1.0, 1.0, -1.0, 1.0}, torch::kFloat64).view({T, 1, 1});
  auto shaking = glide + sign * vec(0, 0, d);
  EXPECT_NEAR(physical_metrics(torch::stack({a, shaking}).unsqueeze(0)).jitter_mm, 4 * d * 1000, 1e-9);
  EXPECT_EQ(physical_metrics(torch::stack({a + sign * vec(0, 0, d), glide}).unsqueeze(0)).jitter_mm,
            physical_metrics(torch::stack({a, glide}).unsqueeze(0)).jitter_mm);
}

// The per-sequence sums give, for any resample of the sequences (repeats included), the metrics of
// those sequences stacked and measured anew.
TEST(PhysicalMetrics, SumsOfASubsetAreTheMetricsOfThatSubset) {
  const int64_t T = 7;
  auto a = standing(T, vec(0, 0, 0), 0.0), far = standing(T, vec(3, 0, 0), 0.0);
  auto near = standing(T, vec(0.3, 0, 0.05), 0.0);
  auto glide = far + torch::arange(T, torch::kFloat64).view({T, 1, 1}) * vec(0.01, 0, 0);
  auto sign = torch::tensor({1.0, -1.0, 1.0, -1.0, 1.0, -1.0, 1.0}, torch::kFloat64).view({T, 1, 1});
  auto shaking = near + sign * vec(0, 0, 0.002);
  auto pairs = torch::stack({torch::stack({a, far}), torch::stack({a, near}), torch::stack({a, glide}),
                             torch::stack({a, shaking})});  // [4,2,T,55,3]
  const auto sums = physical_sums(pairs);
  for (const auto& rows : {std::vector<int64_t>{0, 1, 2, 3}, std::vector<int64_t>{1, 1, 3}, std::vector<int64_t>{2},
                           std::vector<int64_t>{0, 2, 2, 2}}) {
    auto index = torch::tensor(rows, torch::kLong);
    const auto subset = physical_metrics(sums, index), direct = physical_metrics(pairs.index_select(0, index));
    EXPECT_NEAR(subset.if_percent, direct.if_percent, 1e-9);
    EXPECT_NEAR(subset.iv_cm3, direct.iv_cm3, 1e-6);
    EXPECT_NEAR(subset.skate_cm, direct.skate_cm, 1e-9);
    EXPECT_NEAR(subset.jitter_mm, direct.jitter_mm, 1e-9);
    EXPECT_EQ(subset.frames, direct.frames);
  }
  // The subsets differ where their sequences do (the shaking pair alone has jitter 8 mm).
  EXPECT_GT(physical_metrics(sums, torch::tensor({3}, torch::kLong)).jitter_mm, 7.9);
  EXPECT_EQ(physical_metrics(sums, torch::tensor({0}, torch::kLong)).jitter_mm, 0.0);
}

// ---------------------------------------------------------------- guidance losses

namespace {

// Eq. 10 recomputed densely in float64: every point of the person against every collision capsule
// of the other, min, hinge, the documented weight.
double dense_penetration_loss(const torch::Tensor& joints, const torch::Tensor& other, double zeta) {
  auto j = joints.to(torch::kFloat64).reshape({-1, kNumJoints, 3}),
       o = other.to(torch::kFloat64).reshape({-1, kNumJoints, 3});
  auto pts = axis_points(collision_capsules(j), kPointsPerCapsule);
  auto sdf = capsule_sdf(pts.points, collision_capsules(o)) - pts.radius;  // [F,P]
  return torch::relu(zeta - sdf / kPenetrationUnit).sum().item<double>() / (pts.points.size(1) * kGuidanceFrames);
}

}  // namespace

// Up to 64 CPU frames are tested in plain loops (a stream step), more with LibTorch ops: the same
// frames either way, at distances from deep overlap to out of reach.
TEST(PenetrationFrames, TheLoopsOfAFewFramesEqualTheTensorOps) {
  auto a = standing(200, vec(0, 0, 0), 0.3, 3);
  auto b = standing(200, vec(0, 0, 0), 0.3, 4) +
           torch::linspace(0, 1.2, 200, torch::kFloat64).view({200, 1, 1}) * vec(1, 0, 0.2);
  for (auto type : {torch::kFloat64, torch::kFloat32}) {
    for (double zeta : {0.0, 0.5, 2.0}) {
      auto ops = penetration_frames(b.to(type), a.to(type), zeta);  // 200 frames
      ASSERT_TRUE(ops.any().item<bool>() && !ops.all().item<bool>()) << "the test should cross the boundary";
      for (int64_t first = 0; first < 200; first += 50) {
        auto loops = penetration_frames(b.narrow(0, first, 50).to(type), a.narrow(0, first, 50).to(type), zeta);
        EXPECT_TRUE(torch::equal(loops, ops.narrow(0, first, 50))) << "zeta " << zeta << " from frame " << first;
      }
    }
  }
}

TEST(PenetrationLoss, EqualsADenseFloat64RecomputeAndDependsOnTheOtherPerson) {
  auto a = standing(12, vec(0, 0, 0), 0.3, 7);
  for (double dx : {0.05, 0.25, 0.45, 3.0}) {
    auto b = standing(12, vec(dx, 0, 0.1), 0.3, 8);
    for (double zeta : {0.0, 0.5, 2.0}) {
      const double sparse = penetration_loss(b.to(torch::kFloat32), a.to(torch::kFloat32), zeta).item<double>();
      const double dense = dense_penetration_loss(b, a, zeta);
      EXPECT_NEAR(sparse, dense, 1e-5 * std::max(1.0, dense)) << dx << " " << zeta;
    }
  }
  // Moving only the other person changes it; far apart it is 0.
  auto b = standing(12, vec(0.2, 0, 0), 0.3, 8);
  const double close = penetration_loss(b, a, 0.5).item<double>();
  EXPECT_GT(close, 0);
  EXPECT_NE(penetration_loss(b, a + vec(0.05, 0, 0), 0.5).item<double>(), close);
  EXPECT_EQ(penetration_loss(b, a + vec(5, 0, 0), 0.5).item<double>(), 0.0);
  // zeta widens it: a margin of 0.2 m reaches points that 0 does not
  EXPECT_GT(penetration_loss(b, a, 2.0).item<double>(), penetration_loss(b, a, 0.0).item<double>());
}

// zeta_touch recomputed densely: each point's nearest capsule of the other decides, with the
// point's own capsule, which safe distance applies.
double dense_touch_loss(const torch::Tensor& joints, const torch::Tensor& other, double zeta, double zeta_touch) {
  auto j = joints.to(torch::kFloat64).reshape({-1, kNumJoints, 3}),
       o = other.to(torch::kFloat64).reshape({-1, kNumJoints, 3});
  auto mine = collision_capsules(j), theirs = collision_capsules(o);
  auto pts = axis_points(mine, kPointsPerCapsule);  // [F,P,3]
  auto d = point_segment_distance(pts.points.unsqueeze(2), theirs.start.unsqueeze(1), theirs.end.unsqueeze(1)) -
           theirs.radius - pts.radius.unsqueeze(-1);  // [F,P,C]
  auto [clearance, nearest] = d.min(-1);
  auto touch = touch_capsules();
  auto own = touch.repeat_interleave(kPointsPerCapsule).unsqueeze(0).expand_as(nearest);
  auto z = torch::where(own | touch.index_select(0, nearest.flatten()).view_as(nearest),
                        torch::full_like(clearance, zeta_touch), torch::full_like(clearance, zeta));
  return torch::relu(z - clearance / kPenetrationUnit).sum().item<double>() / (pts.points.size(1) * kGuidanceFrames);
}

TEST(PenetrationLoss, ZetaTouchAppliesWhereAForearmOrHandIsInvolved) {
  auto a = standing(6, vec(0, 0, 0), 0.3, 7);
  for (double dx : {0.05, 0.3, 0.6}) {
    auto b = standing(6, vec(dx, 0, 0.1), 0.3, 8);
    for (double touch : {0.0, 0.2, 1.0}) {
      const double sparse = penetration_loss(b.to(torch::kFloat32), a.to(torch::kFloat32), 0.5, touch).item<double>();
      EXPECT_NEAR(sparse, dense_touch_loss(b, a, 0.5, touch), 1e-5 * std::max(1.0, sparse)) << dx << " " << touch;
    }
    // -1 is the paper's one safe distance.
    EXPECT_EQ(penetration_loss(b, a, 0.5, -1).item<double>(), penetration_loss(b, a, 0.5).item<double>());
  }
  EXPECT_EQ(touch_capsules().sum().item<int64_t>(), 4);
  // A hand that rests 1-4 cm from the other's chest (the rest of its person far away): pushed with
  // the paper's zeta, not with zeta_touch 0.
  auto chest = a[0][joint_index("spine3")];
  bool found = false;
  for (double z = 0.05; z < 0.6 && !found; z += 0.005) {
    auto hand = torch::full_like(a, 10.0);
    hand.select(1, joint_index("right_elbow")).copy_(chest + vec(0, 0, z + 0.33));
    hand.select(1, joint_index("right_wrist")).copy_(chest + vec(0, 0, z + 0.09));
    hand.select(1, joint_index("right_middle1")).copy_(chest + vec(0, 0, z));
    auto mine = collision_capsules(hand), theirs = collision_capsules(a);
    auto pts = axis_points(mine, 64);  // the closest surfaces, sampled densely
    const double clearance =
        (point_segment_distance(pts.points.unsqueeze(2), theirs.start.unsqueeze(1), theirs.end.unsqueeze(1)) -
         theirs.radius - pts.radius.unsqueeze(-1))
            .min()
            .item<double>();
    if (clearance < 0.01 || clearance > 0.04) continue;
    found = true;
    EXPECT_GT(penetration_loss(hand, a, 0.5, -1).item<double>(), 0.0) << clearance;
    EXPECT_EQ(penetration_loss(hand, a, 0.5, 0.0).item<double>(), 0.0) << clearance;
  }
  EXPECT_TRUE(found);
}

TEST(PenetrationLoss, TheGradientInLoopsEqualsAutograd) {
  // Up to 64 CPU frames: by hand in loops (a stream step's RE-GUID); more: autograd. Deep overlap
  // to out of reach, with the paper's one zeta and with zeta_touch 0, float64 and float32.
  auto a = standing(100, vec(0, 0, 0), 0.3, 7);
  auto b = standing(100, vec(0, 0, 0), 0.3, 8) +
           torch::linspace(0, 1.0, 100, torch::kFloat64).view({100, 1, 1}) * vec(1, 0, 0.2);
  auto autograd = [](const torch::Tensor& mine, const torch::Tensor& theirs, double zeta, double touch) {
    auto j = mine.clone().requires_grad_(true);
    return torch::autograd::grad({penetration_loss(j, theirs, zeta, touch)}, {j})[0];
  };
  for (double touch : {-1.0, 0.0}) {
    auto expected = autograd(b, a, 0.5, touch);
    ASSERT_GT(expected.abs().amax({1, 2}).gt(0).sum().item<int64_t>(), 10) << "frames with a gradient";
    ASSERT_GT(expected.abs().amax({1, 2}).eq(0).sum().item<int64_t>(), 10) << "frames out of reach";
    auto many = penetration_loss_gradient(b, a, 0.5, touch);  // 100 frames: autograd
    EXPECT_LT(max_abs_diff(many, expected), 1e-15);
    for (int64_t first = 0; first < 100; first += 50) {
      auto loops = penetration_loss_gradient(b.narrow(0, first, 50), a.narrow(0, first, 50), 0.5, touch);
      EXPECT_LT(max_abs_diff(loops, expected.narrow(0, first, 50)), 1e-12) << touch << " " << first;
      auto loops32 = penetration_loss_gradient(b.narrow(0, first, 50).to(torch::kFloat32),
                                               a.narrow(0, first, 50).to(torch::kFloat32), 0.5, touch);
      EXPECT_EQ(loops32.scalar_type(), torch::kFloat32);
      EXPECT_LT(max_abs_diff(loops32, expected.narrow(0, first, 50)), 1e-5) << touch << " " << first;
    }
  }
  // Leading batch dimensions [2,5,55,3] keep their shape and their frames' gradients.
  auto batched = penetration_loss_gradient(b.narrow(0, 0, 10).view({2, 5, kNumJoints, 3}),
                                           a.narrow(0, 0, 10).view({2, 5, kNumJoints, 3}), 0.5);
  EXPECT_EQ(batched.sizes(), (std::vector<int64_t>{2, 5, kNumJoints, 3}));
  EXPECT_LT(max_abs_diff(batched.view({10, kNumJoints, 3}), autograd(b, a, 0.5, -1).narrow(0, 0, 10)), 1e-12);
  EXPECT_THROW(penetration_loss_gradient(b.narrow(0, 0, 3), a.narrow(0, 0, 4), 0.5), std::exception);
}

TEST(PenetrationLoss, GradientMatchesFiniteDifferencesAndPushesThePersonsApart) {
  auto a = standing(3, vec(0, 0, 0), 0.2, 9);
  auto t = torch::tensor({0.25, 0.0, 0.05}, torch::kFloat64).requires_grad_(true);  // the other's root translation
  auto b0 = standing(3, vec(0, 0, 0), 0.2, 10);
  auto loss = [&](const torch::Tensor& shift) { return penetration_loss(b0 + shift, a, 0.5); };
  auto g = torch::autograd::grad({loss(t)}, {t})[0];
  for (int k = 0; k < 3; ++k) {
    const double h = 1e-6;
    auto e = torch::zeros({3}, torch::kFloat64);
    e[k] = h;
    const double fd = (loss(t.detach() + e).item<double>() - loss(t.detach() - e).item<double>()) / (2 * h);
    EXPECT_NEAR(g[k].item<double>(), fd, 1e-5 * std::max(1.0, std::abs(fd))) << k;
  }
  EXPECT_LT(g[0].item<double>(), 0);  // b stands at +x of a: descending moves it further along +x
  // one descent step lowers it
  EXPECT_LT(loss(t.detach() - 0.05 * g).item<double>(), loss(t.detach()).item<double>());
}

TEST(FootSlideLoss, ContactFeetThatSlideArePenalisedLiftedOrStillOnesAreNot) {
  const int64_t T = 10;
  auto still = standing(T, vec(0, 0, 0), 0.0);
  auto floor = foot_floor(still, true);
  EXPECT_EQ(floor.sizes(), (std::vector<int64_t>{T, 4}));
  EXPECT_EQ(foot_floor(still).sizes(), (std::vector<int64_t>{1, 4}));
  EXPECT_TRUE(foot_contacts(still, floor).all().item<bool>());
  EXPECT_NEAR(foot_slide_loss(still, floor).item<double>(), 0.0, 1e-9);
  auto slide = (torch::arange(T, torch::kFloat64).view({T, 1, 1}) * vec(0.02, 0, 0)).requires_grad_(true);
  auto sliding = foot_slide_loss(still + slide, floor);
  // 9 frame pairs x 4 foot joints, each 0.02 m = 0.2 units, squared, / (104 x 60)
  EXPECT_NEAR(sliding.item<double>(), 9 * 4 * 0.04 / (104.0 * 60), 1e-12);
  auto g = torch::autograd::grad({sliding}, {slide})[0];
  EXPECT_GT(g.abs().sum().item<double>(), 0);
  EXPECT_EQ(foot_slide_loss(still + slide.detach() + vec(0, 0.2, 0), floor).item<double>(), 0.0);  // lifted: no contact
  // causal floor: a frame's floor never looks at later frames
  auto sinking = still - torch::arange(T, torch::kFloat64).view({T, 1, 1}) * vec(0, 0.01, 0);
  auto causal = foot_floor(sinking, true);
  EXPECT_TRUE(torch::equal(causal[3], foot_floor(sinking.narrow(0, 0, 4), true)[3]));
}

// ---------------------------------------------------------------- the capsule body

TEST(Body, SdfMatchesAFloat64LoopOverCapsules) {
  torch::manual_seed(4);
  auto joints = person_joints(Skeleton::default_adult(), random_person(1)[0]).to(torch::kFloat64);  // [55,3]
  auto points = joints[0] + torch::randn({200, 3}, torch::kFloat64) * 0.5;
  auto sdf = body_sdf(points, joints);
  auto J = joints.accessor<double, 2>();
  auto P = points.accessor<double, 2>();
  for (int i = 0; i < 200; ++i) {
    double best = 1e9;
    for (int j = 1; j < kNumJoints; ++j) {
      const int q = kParents[j];
      double ab[3], ap[3], dot = 0, len2 = 0;
      for (int k = 0; k < 3; ++k)
        ab[k] = J[j][k] - J[q][k], ap[k] = P[i][k] - J[q][k], dot += ab[k] * ap[k], len2 += ab[k] * ab[k];
      const double u = std::clamp(dot / len2, 0.0, 1.0);
      double d2 = 0;
      for (int k = 0; k < 3; ++k) d2 += std::pow(ap[k] - u * ab[k], 2);
      best = std::min(best, std::sqrt(d2) - kCapsuleRadius[j]);
    }
    EXPECT_NEAR(sdf[i].item<double>(), best, 1e-12);
  }
}

TEST(Body, LongClipsGoInChunksWithTheSameDepths) {
  torch::manual_seed(7);
  auto skeleton = Skeleton::default_adult();
  auto a = person_joints(skeleton, random_person(300));
  auto b = a + torch::rand({300, 1, 1}) * torch::tensor({1.5f, 0.0f, 0.0f});  // 0..1.5 m beside: some overlap
  auto depth = penetration_depth(a, b);                                       // 300 frames: three chunks
  ASSERT_EQ(depth.sizes(), (std::vector<int64_t>{300}));
  EXPECT_GT((depth > 0).sum().item<int64_t>(), 30);   // some frames overlap,
  EXPECT_GT((depth == 0).sum().item<int64_t>(), 30);  // some do not: the comparison below means something
  for (int64_t t : {0, 127, 128, 255, 256, 299})
    EXPECT_EQ(depth[t].item<float>(), penetration_depth(a.narrow(0, t, 1), b.narrow(0, t, 1))[0].item<float>()) << t;
  EXPECT_EQ(penetration_depth(a.view({3, 100, kNumJoints, 3}), b.view({3, 100, kNumJoints, 3})).sizes(),
            (std::vector<int64_t>{3, 100}));
}

TEST(Body, PenetrationIsZeroApartAndTheOverlapWhenMovedTogether) {
  auto skeleton = Skeleton::default_adult();
  auto rest = torch::zeros({1, kNumRows, 3});
  auto a = person_joints(skeleton, rest);  // [1,55,3]
  auto far = a + torch::tensor({3.0f, 0.0f, 0.0f});
  EXPECT_EQ(penetration_depth(a, far).item<float>(), 0.0f);
  // b 0.15 m in front of a: the chest capsules (spine2 -> spine3, radius 0.12, the thickest) are
  // parallel at the distance of the offset's part perpendicular to them, and overlap by 0.24 - that.
  const auto offset = torch::tensor({0.0, 0.0, 0.15}, torch::kFloat64);
  auto b = a + offset.to(torch::kFloat32);
  auto axis = skeleton.rest_joints[9].to(torch::kFloat64) - skeleton.rest_joints[6].to(torch::kFloat64);
  axis = axis / axis.norm();
  const double apart = (offset - offset.dot(axis) * axis).norm().item<double>();
  EXPECT_NEAR(penetration_depth(a, b).item<float>(), 0.24 - apart, 1e-4);
  EXPECT_NEAR(penetration_depth(b, a).item<float>(), 0.24 - apart, 1e-4);
}

// ---------------------------------------------------------------- the foot lock (foot_lock.h)

namespace {

// A person with both knees bent (so that a held foot is within the leg's reach), lowered until its
// ankles are 1 cm above the rest pose's (the floor of a known person standing in the rest pose),
// whose root slides `per_frame` m along x each frame: [T,56,3] float64.
torch::Tensor crouching_slide(int64_t T, double per_frame) {
  auto frame = torch::zeros({kNumRows, 3}, torch::kFloat64);
  for (int side = 0; side < 2; ++side) {
    frame[1 + side][0] = -0.5;  // hips flexed
    frame[4 + side][0] = 1.0;   // knees bent
    frame[7 + side][0] = -0.5;  // ankles back level
  }
  const auto skeleton = Skeleton::default_adult();
  const double rest = person_joints(skeleton, torch::zeros({kNumRows, 3}, torch::kFloat64))[7][1].item<double>();
  const double bent = person_joints(skeleton, frame)[7][1].item<double>();
  frame[kTranslationRow][1] = rest - bent + 0.01;
  auto person = frame.unsqueeze(0).repeat({T, 1, 1});
  person.select(1, kTranslationRow).select(1, 0).copy_(torch::arange(T, torch::kFloat64) * per_frame);
  return person;
}

// Joints of persons [B,T,56,3] -> [B,T,55,3].
torch::Tensor joints_of(const torch::Tensor& persons) { return person_joints(Skeleton::default_adult(), persons); }

torch::Tensor locked(const torch::Tensor& person, const torch::Tensor& known) {
  FootLockState fresh;
  return lock_feet(Skeleton::default_adult(), person.unsqueeze(0), known.unsqueeze(0), fresh)[0];
}

// Horizontal distance of each foot joint from its place in frame 0: [T,55,3] -> [T,4].
torch::Tensor foot_drift(const torch::Tensor& joints) {
  auto feet = joints.index_select(1, torch::tensor({7, 8, 10, 11}));
  auto d = feet - feet.narrow(0, 0, 1);
  return d.select(-1, 0).hypot(d.select(-1, 2));
}

}  // namespace

TEST(FootLock, APlantedFootStaysWhereItStoodAndOnlyTheLegsChange) {
  const int64_t T = 20;
  const auto person = crouching_slide(T, 0.01), known = torch::zeros({T, kNumRows, 3}, torch::kFloat64);
  const auto out = locked(person, known);
  // The feet of FK's joints of the output (not the lock's own bookkeeping) stay put; the input's slide.
  const auto joints = joints_of(out), before = joints_of(person);
  EXPECT_GT(foot_drift(before).max().item<double>(), 0.18);
  EXPECT_LT(foot_drift(joints).max().item<double>(), 1e-6);
  // Root, spine, arms and head as given, bit for bit; the ankles keep their world orientation.
  for (int64_t row = 0; row < kNumRows; ++row)
    if (row != 1 && row != 2 && row != 4 && row != 5 && row != 7 && row != 8)
      EXPECT_TRUE(torch::equal(out.select(1, row), person.select(1, row))) << "row " << row;
  auto world = [](const torch::Tensor& p) {
    auto parts = person_to_rotations(p);
    return forward_kinematics(Skeleton::default_adult(), parts.rotations, parts.translation).global_rotations;
  };
  EXPECT_LT(max_abs_diff(world(out).index_select(1, torch::tensor({7, 8, 10, 11})),
                         world(person).index_select(1, torch::tensor({7, 8, 10, 11}))),
            1e-9);
  // The skate metric sees the fix: pairs [1,2,T,55,3] with the known person standing still.
  auto pair = [&](const torch::Tensor& j) { return torch::stack({joints_of(known), j}).unsqueeze(0); };
  EXPECT_GT(physical_metrics(pair(before)).skate_cm, 0.9);
  EXPECT_LT(physical_metrics(pair(joints)).skate_cm, 1e-4);
}

TEST(FootLock, AHoldMovesAFootAtMostItsReachAndFadesWhenTheFootLifts) {
  const int64_t T = 40, lift = 30;
  auto person = crouching_slide(T, 0.015);
  const auto known = torch::zeros({T, kNumRows, 3}, torch::kFloat64);
  const auto out = locked(person, known);
  auto moved = (joints_of(out) - joints_of(person)).select(1, 7).norm(2, -1);  // [T] the left ankle
  EXPECT_LE(moved.max().item<double>(), kFootLockReach + 1e-9);
  EXPECT_NEAR(moved[lift - 1].item<double>(), kFootLockReach, 1e-6);  // 29 frames x 1.5 cm asked, 25 cm given
  // Lifted 20 cm from frame `lift` on (no contact): the offset fades by kFootLockRelease a frame.
  person.narrow(0, lift, T - lift).select(1, kTranslationRow).select(1, 1).add_(0.2);
  const auto lifted = (joints_of(locked(person, known)) - joints_of(person)).select(1, 7).norm(2, -1);
  for (int64_t t = lift; t < lift + 4; ++t)
    EXPECT_NEAR(lifted[t].item<double>(), kFootLockRelease * lifted[t - 1].item<double>(), 1e-6) << "frame " << t;
}

// A straight leg (G's knee on its hip-ankle line) bends forward when a hold shortens it, never
// backwards (the knee's side is taken from G's leg, not from the new hip-target line): both legs
// trail 15 degrees, straight, and the root moves back, so the held feet come under the body.
TEST(FootLock, AStraightLegHeldUnderTheBodyBendsItsKneeForward) {
  const int64_t T = 12;
  auto person = torch::zeros({T, kNumRows, 3}, torch::kFloat64);
  for (int hip : {1, 2}) person.select(1, hip).select(1, 0).fill_(0.26);  // thighs turned back, feet behind
  person.select(1, kTranslationRow).select(1, 2).copy_(torch::arange(T, torch::kFloat64) * -0.01);
  const auto known = torch::zeros({T, kNumRows, 3}, torch::kFloat64);
  const auto out = locked(person, known);
  const auto j = joints_of(out);
  for (int side = 0; side < 2; ++side) {
    auto hip = j.select(1, 1 + side), knee = j.select(1, 4 + side), ankle = j.select(1, 7 + side);
    auto line = (ankle - hip) / (ankle - hip).norm(2, -1, true);
    auto off = (knee - hip) - ((knee - hip) * line).sum(-1, true) * line;  // [T,3] the knee off the line
    const double last = off[T - 1][2].item<double>();                      // +z: the way the person faces
    EXPECT_GT(last, 0.01) << "side " << side;                              // bent, and forward
    EXPECT_GE(off.select(1, 2).min().item<double>(), -1e-9) << "side " << side;
  }
  EXPECT_LT(foot_drift(j).max().item<double>(), 1e-6);
}

TEST(FootLock, FrameByFrameEqualsTheWholeClipAndAFootInTheAirIsLeftAlone) {
  const int64_t T = 24;
  torch::manual_seed(3);
  auto person = crouching_slide(T, 0.008);
  person.narrow(1, 0, kNumJoints).add_(torch::randn({T, kNumJoints, 3}, torch::kFloat64) * 0.03);
  const auto known = torch::zeros({T, kNumRows, 3}, torch::kFloat64);
  const auto whole = locked(person, known);
  FootLockState state;
  std::vector<torch::Tensor> frames;
  for (int64_t t = 0; t < T; ++t) {
    const auto before = state.offset.defined() ? state.offset.clone() : torch::Tensor();
    const auto held = state.offset;
    frames.push_back(lock_feet(Skeleton::default_adult(), person.narrow(0, t, 1).unsqueeze(0),
                               known.narrow(0, t, 1).unsqueeze(0), state)[0]);
    if (held.defined()) EXPECT_TRUE(torch::equal(held, before)) << "the old state was written at frame " << t;
  }
  EXPECT_LT(max_abs_diff(torch::cat(frames), whole), 1e-9);
  EXPECT_GT(max_abs_diff(whole, person), 1e-3);  // it did hold something
  // Half a metre up, nothing is in contact: returned as given.
  auto flying = person.clone();
  flying.select(1, kTranslationRow).select(1, 1).add_(0.5);
  EXPECT_TRUE(torch::equal(locked(flying, known), flying));
}
