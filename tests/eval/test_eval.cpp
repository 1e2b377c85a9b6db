// src/eval: the Fréchet distance against closed forms, the recognizer metrics, the evaluator's sanity
// with a trained recognizer, and the role classifier's measures.
#include <ATen/CPUGeneratorImpl.h>
#include <set>

#include "arflow/errors.h"
#include "arflow/evaluate.h"
#include "arflow/metrics.h"
#include "arflow/recognizer.h"
#include "arflow/skeleton.h"
#include "arflow/train.h"  // recognizer_preset
#include "test_helpers.h"
#if defined(ARFLOW_WITH_SYNTH) && defined(ARFLOW_WITH_HDF5)
#include "synth.h"
#endif

using namespace arflow;

namespace {
// n points in d dims whose sample mean is exactly 0 and sample covariance exactly I (whitened).
torch::Tensor whitened(int64_t n, int64_t d, uint64_t seed) {
  torch::manual_seed(seed);
  auto z = torch::randn({n, d}, torch::kFloat64);
  z = z - z.mean(0);
  auto cov = torch::matmul(z.t(), z) / (n - 1);
  auto L = torch::linalg::cholesky(cov);
  return torch::matmul(z, torch::inverse(L).t());  // cov = L^-1 C L^-T = I
}
}  // namespace

TEST(Frechet, MatchesTheClosedFormForGaussiansWithCommutingCovariances) {
  const int64_t n = 500, d = 4;
  // A random rotation Q: covariances Q diag(la) Q^T and Q diag(lb) Q^T commute, and then
  // FD = |mu_a - mu_b|^2 + sum_i (sqrt(la_i) - sqrt(lb_i))^2.
  auto Q = std::get<0>(torch::linalg::qr(torch::randn({d, d}, torch::kFloat64)));
  auto la = torch::tensor({4.0, 1.0, 0.25, 2.0}, torch::kFloat64),
       lb = torch::tensor({1.0, 1.0, 1.0, 0.5}, torch::kFloat64);
  auto mu_a = torch::tensor({1.0, 0.0, -2.0, 0.5}, torch::kFloat64),
       mu_b = torch::tensor({0.0, 0.5, -1.0, 0.5}, torch::kFloat64);
  auto A = torch::matmul(whitened(n, d, 1) * la.sqrt(), Q.t()) + mu_a;
  auto B = torch::matmul(whitened(n + 77, d, 2) * lb.sqrt(), Q.t()) + mu_b;
  const double closed = ((mu_a - mu_b).pow(2).sum() + (la.sqrt() - lb.sqrt()).pow(2).sum()).item<double>();
  EXPECT_NEAR(frechet_distance(A, B), closed, 1e-9);
  EXPECT_NEAR(frechet_distance(A, A), 0.0, 1e-9);
  // 1-D: (mu_a - mu_b)^2 + (sigma_a - sigma_b)^2.
  auto a1 = whitened(300, 1, 3) * 2.0 + 1.0, b1 = whitened(200, 1, 4) * 0.5 - 1.0;
  EXPECT_NEAR(frechet_distance(a1, b1), 4.0 + 2.25, 1e-9);
  // It depends on the means and on the spreads separately.
  EXPECT_NEAR(frechet_distance(A + torch::tensor({0.5, 0.0, 0.0, 0.0}, torch::kFloat64), A), 0.25, 1e-9);
  EXPECT_THROW(frechet_distance(A.narrow(0, 0, 1), B), UserError);
}

TEST(Diversity, ZeroForIdenticalRowsAndScalesWithTheSpread) {
  auto same = torch::ones({20, 5}, torch::kFloat64);
  EXPECT_EQ(diversity(same), 0.0);
  torch::manual_seed(2);
  auto spread = torch::randn({200, 5}, torch::kFloat64);
  torch::manual_seed(3);
  const double d = diversity(spread);
  EXPECT_GT(d, 1.0);  // E|a - b| for 5-d standard normals is about 3
  torch::manual_seed(3);
  EXPECT_NEAR(diversity(spread * 2), 2 * d, 1e-12);  // same pairs, twice the distances
  EXPECT_THROW(diversity(torch::ones({1, 5})), std::exception);
}

TEST(Diversity, PerActorIsTheMeanPairDistanceWithinEachPersonsReactions) {
  // Closed form: person 0's two reactions are 3 apart, person 1's three lie on a line at 0, 1, 3
  // (pair distances 1, 3, 2: mean 2); the mean over persons is (3 + 2) / 2. The K = 3 person is
  // given K = 3 rows; person 0 is padded to K = 3 by a repeat, so it is checked on its own.
  auto two = torch::tensor({{{0.0, 0.0}, {3.0, 0.0}}}, torch::kFloat64);  // [1,2,2]
  EXPECT_NEAR(per_actor_diversity(two), 3.0, 1e-12);
  auto three = torch::tensor({{{0.0, 0.0}, {0.0, 1.0}, {0.0, 3.0}}}, torch::kFloat64);  // [1,3,2]
  EXPECT_NEAR(per_actor_diversity(three), 2.0, 1e-12);
  auto both = torch::cat({torch::tensor({{{0.0, 0.0}, {3.0, 0.0}, {3.0, 0.0}}}, torch::kFloat64), three});  // [2,3,2]
  EXPECT_NEAR(per_actor_diversity(both), (2.0 + 2.0) / 2, 1e-12);  // person 0: pairs 3, 3, 0
  // What it depends on: the spread within a person, not the distance between persons.
  auto moved = both.clone();
  moved[1] += 100.0;
  EXPECT_NEAR(per_actor_diversity(moved), per_actor_diversity(both), 1e-9);
  EXPECT_NEAR(per_actor_diversity(both * 2), 2 * per_actor_diversity(both), 1e-12);
  EXPECT_EQ(per_actor_diversity(torch::ones({4, 5, 3})), 0.0);  // one reaction, however often asked
  EXPECT_THROW(per_actor_diversity(torch::ones({4, 1, 3})), UserError);
  EXPECT_THROW(per_actor_diversity(torch::ones({4, 3})), UserError);
}

// ---------------------------------------------------------------- recognizer metrics

TEST(Frechet, MatchesTheClosedFormOfATwoByTwoNonCommutingCase) {
  // For 2x2 SPD A, B: tr sqrt(A^1/2 B A^1/2) = sqrt(tr(AB) + 2 sqrt(det(AB))) (the eigenvalues of
  // A^1/2 B A^1/2 are those of AB). The covariances are recomputed here in float64 by hand.
  torch::manual_seed(5);
  auto a = torch::randn({400, 2}, torch::kFloat64), b = torch::randn({300, 2}, torch::kFloat64);
  b = torch::matmul(b, torch::tensor({{2.0, 0.7}, {0.0, 0.5}}, torch::kFloat64)) + 0.3;  // correlated, not commuting
  auto moments = [](const torch::Tensor& x, double mean[2], double cov[2][2]) {
    auto acc = x.accessor<double, 2>();
    const int64_t n = x.size(0);
    mean[0] = mean[1] = 0;
    for (int64_t i = 0; i < n; ++i)
      for (int j = 0; j < 2; ++j) mean[j] += acc[i][j] / n;
    for (int j = 0; j < 2; ++j)
      for (int k = 0; k < 2; ++k) {
        double s = 0;
        for (int64_t i = 0; i < n; ++i) s += (acc[i][j] - mean[j]) * (acc[i][k] - mean[k]);
        cov[j][k] = s / (n - 1);  // np.cov's unbiased estimate
      }
  };
  double ma[2], mb[2], A[2][2], B[2][2];
  moments(a, ma, A);
  moments(b, mb, B);
  const double AB[2][2] = {{A[0][0] * B[0][0] + A[0][1] * B[1][0], A[0][0] * B[0][1] + A[0][1] * B[1][1]},
                           {A[1][0] * B[0][0] + A[1][1] * B[1][0], A[1][0] * B[0][1] + A[1][1] * B[1][1]}};
  const double tr_root = std::sqrt(AB[0][0] + AB[1][1] + 2 * std::sqrt(AB[0][0] * AB[1][1] - AB[0][1] * AB[1][0]));
  const double closed = (ma[0] - mb[0]) * (ma[0] - mb[0]) + (ma[1] - mb[1]) * (ma[1] - mb[1]) + A[0][0] + A[1][1] +
                        B[0][0] + B[1][1] - 2 * tr_root;
  EXPECT_NEAR(frechet_distance(a, b), closed, 1e-10);
  EXPECT_NEAR(frechet_distance(b, a), closed, 1e-10);
}

TEST(Frechet, StaysFiniteForSingularCovariances) {
  // Fewer samples than features (as 200 pairs of 256-d features): rank-deficient covariances.
  torch::manual_seed(6);
  auto a = torch::randn({20, 64}), b = torch::randn({20, 64}) + 0.1;
  const double d = frechet_distance(a, b);
  EXPECT_TRUE(std::isfinite(d));
  EXPECT_GT(d, 0);
  EXPECT_NEAR(frechet_distance(a, a), 0.0, 1e-7 * 2 * 64);  // float64 round-off of the rank-deficient root
}

TEST(Multimodality, MeasuresSpreadWithinClassesOnlyAndDividesByEveryClass) {
  // Class 0: two distinct rows; class 1: one row; class 2 absent.
  auto features = torch::tensor({{0.0, 0.0}, {3.0, 4.0}, {10.0, 10.0}}, torch::kFloat64);
  auto labels = torch::tensor({0, 0, 1}, torch::kLong);
  torch::manual_seed(1);
  const double m = multimodality(features, labels, 3, 20);
  // Each class-0 pair is at distance 0 or 5; class 1 contributes 0; the sum is over 20 pairs,
  // divided by 20 x 3 classes: a multiple of 5/60, at most 20 x 5 / 60.
  EXPECT_GT(m, 0);
  EXPECT_LE(m, 100.0 / 60 + 1e-12);
  EXPECT_NEAR(std::fmod(m * 60 / 5, 1.0), 0.0, 1e-9);
  auto moved = features.clone();
  moved[2] = torch::tensor({-50.0, 7.0}, torch::kFloat64);  // a class with one row: no spread
  torch::manual_seed(1);
  EXPECT_DOUBLE_EQ(multimodality(moved, labels, 3, 20), m);
  torch::manual_seed(1);
  EXPECT_NEAR(multimodality(features * 2, labels, 3, 20), 2 * m, 1e-12);
  torch::manual_seed(1);
  EXPECT_NEAR(multimodality(features, labels, 6, 20), m / 2, 1e-12);  // ReGenNet: all classes in the divisor
  EXPECT_EQ(multimodality(torch::ones({4, 3}), torch::tensor({0, 0, 1, 1}), 2, 20), 0.0);
}

// The pairs are the seed's alone: what torch's global generator drew before (a sampling's noise)
// changes nothing, and another seed draws other pairs.
TEST(Diversity, ThePairsDependOnTheSeedAloneNotOnWhatWasDrawnBefore) {
  torch::manual_seed(2);
  auto spread = torch::randn({200, 5}, torch::kFloat64);
  auto labels = torch::randint(3, {200}, torch::kLong);
  const double d = diversity(spread), m = multimodality(spread, labels, 3);
  torch::randn({1000});  // the global generator moves on
  EXPECT_EQ(diversity(spread), d);
  EXPECT_EQ(multimodality(spread, labels, 3), m);
  EXPECT_NE(diversity(spread, 200, 1), d);
  EXPECT_NE(multimodality(spread, labels, 3, 20, 1), m);
}

TEST(Diversity, DrawsPairsWithReplacement) {
  // Two rows: a pair is the same row twice half the time, so the mean is about half the distance.
  auto f = torch::tensor({{0.0}, {1.0}}, torch::kFloat64);
  torch::manual_seed(0);
  const double d = diversity(f, 4000);
  EXPECT_NEAR(d, 0.5, 0.03);
}

// MPJPE against a hand computation: one joint of four moved by a 3-4-5 triangle (5 m) gives 1.25 m;
// the reactor's error reads person 1 alone, so moving the actor changes nothing.
TEST(JointError, IsTheMeanDistanceOfMatchingJointsAndTheReactorsReadsPerson1) {
  auto a = torch::zeros({2, 2, 3}, torch::kFloat64), b = a.clone();
  b[1][0] = torch::tensor({3.0, 4.0, 0.0}, torch::kFloat64);
  EXPECT_DOUBLE_EQ(mean_joint_error(a, b), 1.25);
  auto pair_a = torch::zeros({1, 2, 2, kNumJoints, 3}, torch::kFloat64), pair_b = pair_a.clone();
  pair_b[0][0].fill_(7.0);  // the actor moved: no reactor error
  EXPECT_DOUBLE_EQ(reactor_mpjpe(pair_a, pair_b), 0.0);
  pair_b[0][1].select(-1, 2).fill_(0.5);  // the reactor 0.5 m along z
  EXPECT_DOUBLE_EQ(reactor_mpjpe(pair_a, pair_b), 0.5);
}

// A hand within 6 cm of the other person's joints in one frame is contact; 7 cm is not; a hand of
// either person counts, and so does any joint of the other; a foot does not count as a hand.
TEST(HandContact, IsAHandWithinReachOfTheOtherPersonInSomeFrame) {
  auto joints = torch::zeros({4, 2, 3, kNumJoints, 3}, torch::kFloat64);
  joints.select(1, 1).select(-1, 0).fill_(5.0);                            // the second person stands 5 m away
  joints[0][0][1][21] = torch::tensor({4.95, 0.0, 0.0}, torch::kFloat64);  // actor's right wrist, 5 cm
  joints[1][0][2][40] = torch::tensor({4.93, 0.0, 0.0}, torch::kFloat64);  // actor's finger, 7 cm
  joints[2][1][0][30] = torch::tensor({0.04, 0.0, 0.0}, torch::kFloat64);  // the other's finger, 4 cm
  joints[3][0][1][10] = torch::tensor({4.99, 0.0, 0.0}, torch::kFloat64);  // a foot, 1 cm from the other's
  joints[3][1].narrow(1, 20, 2).select(-1, 0).fill_(8.0);                  // body: not a hand (the other's
  joints[3][1].narrow(1, 25, 30).select(-1, 0).fill_(8.0);                 // hands are 3 m away)
  auto contact = hand_contact(joints);
  ASSERT_EQ(contact.sizes(), (std::vector<int64_t>{4}));
  EXPECT_TRUE(contact[0].item<bool>());
  EXPECT_FALSE(contact[1].item<bool>());
  EXPECT_TRUE(contact[2].item<bool>());
  EXPECT_FALSE(contact[3].item<bool>());
  EXPECT_TRUE(hand_contact(joints, 0.08)[1].item<bool>());
  EXPECT_EQ(contact_classes({"push", "wave", "hug", "bow"}), (std::vector<bool>{true, false, true, false}));
}

TEST(Accuracy, CountsArgmaxHits) {
  auto logits = torch::tensor({{0.1, 0.9}, {2.0, 1.0}, {0.0, 3.0}, {5.0, -1.0}});
  EXPECT_DOUBLE_EQ(recognition_accuracy(logits, torch::tensor({1, 0, 0, 1})), 0.5);
  EXPECT_DOUBLE_EQ(recognition_accuracy(logits, torch::tensor({1, 0, 1, 0})), 1.0);
  EXPECT_THROW(recognition_accuracy(logits, torch::tensor({1, 0})), UserError);
}

// A half-sample draws persons, not rows: half of them (floor), each once, each with every row
// that was generated from it; a person with no rows brings none.
TEST(Halves, DrawHalfThePersonsWithAllTheirRows) {
  auto generator = at::make_generator<at::CPUGeneratorImpl>(3);
  const auto person_of_row = torch::tensor({0, 1, 2, 0, 1, 2, 0, 1, 2, 3}, torch::kLong);  // person 3: one row
  std::set<std::vector<int64_t>> seen;
  for (int draw = 0; draw < 50; ++draw) {
    auto rows = half_of_persons(person_of_row, 5, generator);  // person 4 has no row
    auto times = torch::bincount(person_of_row.index_select(0, rows), {}, 5);
    std::vector<int64_t> persons;
    for (int p = 0; p < 5; ++p)
      if (times[p].item<int64_t>() > 0) persons.push_back(p);
    for (int p = 0; p < 3; ++p) EXPECT_TRUE(times[p].item<int64_t>() % 3 == 0) << "person " << p;
    EXPECT_LE(persons.size(), 2u);  // 2 of the 5 persons (person 4 brings no row)
    EXPECT_EQ(std::get<0>(torch::unique_consecutive(rows)).size(0), rows.size(0));  // no row twice
    seen.insert(persons);
  }
  EXPECT_GE(seen.size(), 5u);  // different halves
  EXPECT_EQ(half_of_persons(torch::arange(7, torch::kLong), 7, generator).size(0), 3);
  EXPECT_THROW(half_of_persons(torch::zeros({3}, torch::kLong), 1, generator), UserError);
}

// For a mean, the half-samples' spread is the standard error of the mean of all the persons
// (half the persons double the variance, the finite-population correction halves it).
TEST(Halves, TheSpreadOfAMeanIsItsStandardError) {
  torch::manual_seed(8);
  const int64_t n = 400;
  auto values = torch::randn({n}, torch::kFloat64) * 3 + 1;
  auto generator = at::make_generator<at::CPUGeneratorImpl>(2);
  std::vector<double> means;
  for (int b = 0; b < 2000; ++b)
    means.push_back(values.index_select(0, half_of_persons(torch::arange(n), n, generator)).mean().item<double>());
  const double standard_error = values.std().item<double>() / std::sqrt(double(n));
  const double spread = torch::tensor(means, torch::kFloat64).std().item<double>();
  EXPECT_NEAR(spread / standard_error, 1.0, 0.08);
}

// The bounds are numpy.percentile's 2.5 / 97.5 of the statistics, moved by estimate - their mean.
TEST(Halves, BoundsArePercentilesAroundTheEstimate) {
  std::vector<double> statistics;
  for (int i = 0; i <= 100; ++i) statistics.push_back(i);  // mean 50
  statistics.push_back(std::nan(""));                      // dropped
  Interval unbiased;
  percentile_bounds(statistics, 50, unbiased);
  EXPECT_NEAR(unbiased.lo, 2.5, 1e-12);  // numpy.percentile(range(101), 2.5) = 2.5
  EXPECT_NEAR(unbiased.hi, 97.5, 1e-12);
  Interval biased;  // the estimate sits 10 below the resamples' mean: the bounds move down by 10
  percentile_bounds(statistics, 40, biased);
  EXPECT_EQ(biased.lo, 0.0);  // -7.5: below 0, which no metric of the tables reaches
  EXPECT_NEAR(biased.hi, 87.5, 1e-12);
  Interval none;
  percentile_bounds({std::nan("")}, 1, none);
  EXPECT_TRUE(std::isnan(none.lo));
  // numpy.percentile([1, 2, 4], 2.5) = 1.05: position 0.05 between 1 and 2.
  Interval three;
  percentile_bounds({4, 1, 2}, 7.0 / 3, three);
  EXPECT_NEAR(three.lo, 1.05, 1e-12);
  EXPECT_NEAR(three.hi, 3.9, 1e-12);
}

// The bounds of a Fréchet distance follow the spread of the persons: persons whose features vary
// more give wider bounds.
TEST(Halves, FrechetBoundsWidenWithThePersonsSpread) {
  torch::manual_seed(5);
  auto reference = torch::randn({400, 3}, torch::kFloat64);
  auto width = [&](double spread) {
    auto features = torch::randn({60, 3}, torch::kFloat64) * spread;
    auto generator = at::make_generator<at::CPUGeneratorImpl>(1);
    std::vector<double> statistics;
    for (int b = 0; b < 200; ++b)
      statistics.push_back(
          frechet_distance(reference, features.index_select(0, half_of_persons(torch::arange(60), 60, generator))));
    Interval i;
    percentile_bounds(statistics, frechet_distance(reference, features), i);
    return i.hi - i.lo;
  };
  EXPECT_GT(width(3.0), 4 * width(1.0));
}

TEST(Interval, IsTheNormalIntervalOfTheMeanAndReGenNetsVarianceBand) {
  auto i = interval_of({1.0, 2.0, 3.0});
  EXPECT_DOUBLE_EQ(i.mean, 2.0);
  EXPECT_NEAR(i.ci95, 1.96 * 1.0 / std::sqrt(3.0), 1e-12);  // sample std 1
  EXPECT_NEAR(i.regennet_pm, 1.96 * 2.0 / 3.0, 1e-12);      // 1.96 x np.var
  auto one = interval_of({4.0});
  EXPECT_EQ(one.mean, 4.0);
  EXPECT_EQ(one.ci95, 0.0);
}

// ---------------------------------------------------------------- sanity of the evaluator
// Does the trained recognizer rank pairs the way a viewer would? A near-perfect generator (the
// real reactor with millimetre jitter) must score like the real data, a reactor of another class
// worse, and more jitter worse still (issue #27; docs/evaluation.md, "Sanity of the evaluator").

#if defined(ARFLOW_WITH_SYNTH) && defined(ARFLOW_WITH_HDF5)
namespace {
// Real pairs [N,T,56,6] with the reactor jittered in every frame: each joint rotation turned by
// `radians` about a random axis, the translation moved `metres` in a random direction.
torch::Tensor jitter_reactors(const torch::Tensor& pairs, double metres, double radians, uint64_t seed) {
  torch::manual_seed(seed);
  auto out = pairs.clone();
  auto reactor = out.narrow(-1, 3, 3);  // [N,T,56,3]
  auto unit = [](torch::Tensor v) { return v / v.norm(2, -1, true); };
  auto rotations = reactor.narrow(-2, 0, kNumRows - 1);
  auto turn = axis_angle_to_matrix(unit(torch::randn(rotations.sizes())) * radians);
  rotations.copy_(matrix_to_axis_angle(torch::matmul(axis_angle_to_matrix(rotations.clone()), turn)));
  auto translation = reactor.select(-2, kNumRows - 1);
  translation.add_(unit(torch::randn(translation.sizes())) * metres);
  return out;
}

// Each test pair's reactor replaced by the next pair's of another class: [N,T,56,6].
torch::Tensor reactors_of_another_class(const torch::Tensor& pairs, const torch::Tensor& labels) {
  const int64_t n = pairs.size(0);
  auto out = pairs.clone();
  for (int64_t i = 0; i < n; ++i) {
    int64_t j = (i + 1) % n;
    while (labels[j].item<int64_t>() == labels[i].item<int64_t>()) j = (j + 1) % n;
    out[i].narrow(-1, 3, 3).copy_(pairs[j].narrow(-1, 3, 3));
  }
  return out;
}

// One recognizer for the suite, trained as `arflow recognizer train --config tiny --steps 450 --lr
// 3e-3` on a small synthetic benchmark (400 training pairs); its Real row (test against train).
class EvaluatorSanity : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new arflow::testing::TempDir();
    SynthOptions synth;
    synth.seed = 3;
    write_synth_dataset(dir_->path().string(), 400, 100, synth);
    TrainOptions o;
    o.data = *dir_ / "synth_train.h5";
    o.out = *dir_ / "rec";
    o.config = recognizer_preset("tiny");
    o.config.model.num_classes = static_cast<int>(synth_class_names().size());
    o.config.train.steps = 450;
    o.config.train.lr = 3e-3;
    // ARFLOW_TEST_VARIANCE_FLOOR=1e-5 trains ReGenNet's input normalisation: the first test fails.
    if (const char* floor = std::getenv("ARFLOW_TEST_VARIANCE_FLOOR"))
      o.config.model.input_variance_floor = std::atof(floor);
    o.config.train.log_every = 1000;
    o.seed = 1;
    train(o);
    recognizer_ = new Recognizer(Recognizer::load(o.out));
    const int64_t T = recognizer_->clip_frames();
    const auto test = read_dataset(*dir_ / "synth_test.h5"), train_set = read_dataset(o.data);
    test_pairs_ = new torch::Tensor(first_pairs(test, test.sequences.size(), T));
    std::vector<int64_t> labels;
    for (const auto& s : test.sequences) labels.push_back(s.label);
    labels_ = new torch::Tensor(torch::tensor(labels, torch::kLong));
    real_ = new Recognition(recognizer_->run(*test_pairs_));
    auto train_features = recognizer_->run(first_pairs(train_set, test.sequences.size(), T)).features;
    real_fid_ = frechet_distance(real_->features, train_features);
  }
  static void TearDownTestSuite() {
    delete real_;
    delete labels_;
    delete test_pairs_;
    delete recognizer_;
    delete dir_;
  }
  struct Score {
    double fid, accuracy;
  };
  // FID of generated pairs [N,T,56,6] against the real test pairs, and their accuracy.
  static Score score(const torch::Tensor& generated) {
    auto g = recognizer_->run(generated);
    return {frechet_distance(real_->features, g.features), recognition_accuracy(g.logits, *labels_)};
  }
  static inline arflow::testing::TempDir* dir_ = nullptr;
  static inline Recognizer* recognizer_ = nullptr;
  static inline torch::Tensor *test_pairs_ = nullptr, *labels_ = nullptr;
  static inline Recognition* real_ = nullptr;
  static inline double real_fid_ = 0;
};
}  // namespace

// The three checks share the one trained recognizer, which is most of their time; ctest runs each
// TEST in a process of its own, so they are one TEST with a trace per check, to train it once.
TEST_F(EvaluatorSanity, JitterScoresLikeRealAnotherClassWorseMoreJitterWorse) {
  {
    SCOPED_TRACE("real pairs with millimetre jitter score like the real data");
    const double real_accuracy = recognition_accuracy(real_->logits, *labels_);
    const auto jittered = score(jitter_reactors(*test_pairs_, 0.005, 0.005, 1));
    std::printf("real: FID %.4g Acc %.3f; jittered 5 mm / 0.005 rad: FID %.4g Acc %.3f\n", real_fid_, real_accuracy,
                jittered.fid, jittered.accuracy);
    EXPECT_GE(real_accuracy, 0.9);
    EXPECT_LE(jittered.fid, 2 * real_fid_);
    EXPECT_GE(jittered.accuracy, 0.9);
  }
  {
    SCOPED_TRACE("a reactor of another class scores worse than its own");
    const auto own = score(*test_pairs_), swapped = score(reactors_of_another_class(*test_pairs_, *labels_));
    std::printf("own reactor: FID %.4g Acc %.3f; another class's: FID %.4g Acc %.3f\n", own.fid, own.accuracy,
                swapped.fid, swapped.accuracy);
    EXPECT_GT(swapped.fid, real_fid_);
    EXPECT_LT(swapped.accuracy, own.accuracy - 0.3);
  }
  {
    SCOPED_TRACE("FID grows with the jitter");
    std::vector<double> fid;
    for (double scale : {1.0, 4.0, 16.0}) {
      fid.push_back(score(jitter_reactors(*test_pairs_, 0.005 * scale, 0.005 * scale, 2)).fid);
      std::printf("jitter %.0f mm / %.3f rad: FID %.4g\n", 5 * scale, 0.005 * scale, fid.back());
    }
    EXPECT_LT(fid[0], fid[1]);
    EXPECT_LT(fid[1], fid[2]);
  }
}
#endif

// ---------------------------------------------------------------- the trivial baselines

TEST(Baselines, TheMirroredPartnerIsTheKnownPersonTurnedAndPutWherePartnersStart) {
  torch::manual_seed(5);
  const int64_t T = 4;
  auto train_pairs = torch::randn({3, T, kNumRows, 6}) * 0.3;  // partners start at these root rows
  auto known = torch::randn({2, T, kNumRows, 3}) * 0.3;
  auto mirror = mirrored_partner(config_preset("tiny"), train_pairs);
  auto partner = generate_partners(*mirror, known, GenerateOptions{});
  // In the known person's clip frame the partner's first root faces -z and stands at the mean start.
  auto frame = clip_frame_of(known);
  auto seen = person_to_features(partner, frame), known_seen = person_to_features(known, frame);
  auto start = pair_to_features(train_pairs).reactor.select(1, 0).select(1, kNumRows - 1).mean(0);
  EXPECT_NEAR(seen[0][0][kNumRows - 1][0].item<float>(), start[0].item<float>(), 1e-4);
  EXPECT_NEAR(seen[1][0][kNumRows - 1][2].item<float>(), start[2].item<float>(), 1e-4);
  EXPECT_NEAR(seen[0][0][kNumRows - 1][1].item<float>(), known_seen[0][0][kNumRows - 1][1].item<float>(),
              1e-5);                                                    // own height
  auto facing = rotation_6d_to_matrix(seen.select(2, 0).select(1, 0));  // [2,3,3] first-frame root
  EXPECT_NEAR(facing[0][2][2].item<float>(), -std::hypot(facing[0][0][2].item<float>(), facing[0][2][2].item<float>()),
              1e-4);
  // Every other joint moves as the known person's does.
  EXPECT_LT(arflow::testing::max_abs_diff(seen.narrow(2, 1, kNumRows - 2), known_seen.narrow(2, 1, kNumRows - 2)),
            1e-4);
}

TEST(Baselines, TheMeanPartnerIgnoresTheKnownPersonButFollowsTheTrainingPartners) {
  torch::manual_seed(6);
  const int64_t T = 5;
  auto train_pairs = torch::randn({4, T, kNumRows, 6}) * 0.3;
  auto a = torch::randn({1, T, kNumRows, 3}) * 0.3, b = torch::randn({1, T, kNumRows, 3}) * 0.3;
  auto mean = mean_partner(config_preset("tiny"), train_pairs);
  // The same motion in each known person's clip frame, whoever that person is.
  auto seen = [&](const torch::Tensor& known) {
    return person_to_features(generate_partners(*mean, known, GenerateOptions{}), clip_frame_of(known));
  };
  EXPECT_LT(arflow::testing::max_abs_diff(seen(a).select(-2, kNumRows - 1), seen(b).select(-2, kNumRows - 1)), 1e-4);
  auto other = train_pairs.clone();
  other.narrow(-1, 3, 3).select(-2, kNumRows - 1).add_(0.5);  // partners half a metre away
  auto moved = person_to_features(generate_partners(*mean_partner(config_preset("tiny"), other), a, GenerateOptions{}),
                                  clip_frame_of(a));
  EXPECT_GT(arflow::testing::max_abs_diff(moved.select(-2, kNumRows - 1), seen(a).select(-2, kNumRows - 1)), 0.1);
}

// ---------------------------------------------------------------- the role classifier and Tab. B.6's measures

#include "role_classifier.h"
#include "role_eval.h"

TEST(Roles, HoldSwitchesOnlyAfterHoldFramesOfTheOtherState) {
  auto raw = torch::tensor({0, 0, 1, 0, 1, 1, 1, 0, 1, 1}, torch::kLong);
  // hold 2: the lone 1 at frame 2 is ignored; 1s from frame 4 switch at frame 5; the lone 0 at 7 is ignored
  EXPECT_TRUE(torch::equal(hold_roles(raw, 2), torch::tensor({0, 0, 0, 0, 0, 1, 1, 1, 1, 1}, torch::kLong)));
  EXPECT_TRUE(torch::equal(hold_roles(raw, 1), raw));
  EXPECT_TRUE(torch::equal(hold_roles(raw, 4), torch::zeros({10}, torch::kLong)));
}

TEST(Roles, AgreementCountsRawAndHeldFramesThatMatchTheAnnotation) {
  const auto raw = torch::tensor({0, 0, 1, 0, 1, 1, 1, 0, 1, 1}, torch::kLong);
  const auto truth = torch::tensor({0, 0, 0, 0, 1, 1, 1, 1, 1, 1}, torch::kLong);
  RoleAgreement a;
  a.add(raw, truth, 2);  // raw wrong at frames 2 and 7; held (0,0,0,0,0,1,1,1,1,1) wrong at frame 4
  EXPECT_EQ(a.frames, 10);
  EXPECT_EQ(a.raw, 8);
  EXPECT_EQ(a.held, 9);
  a.add(raw, 1 - truth, 2);  // the opposite annotation: right exactly where it was wrong
  EXPECT_EQ(a.frames, 20);
  EXPECT_DOUBLE_EQ(a.raw_rate(), 10.0 / 20);
  EXPECT_DOUBLE_EQ(a.held_rate(), 10.0 / 20);
  EXPECT_EQ(RoleAgreement{}.held_rate(), -1);
  EXPECT_THROW(a.add(raw, truth.narrow(0, 0, 9), 2), UserError);
}

TEST(Roles, SegmentStepsSeeAJumpOnlyWhereItHappens) {
  const auto skeleton = Skeleton::default_adult();
  const int64_t T = 30, L = 10;
  // Rest pose; the root jumps 0.3 m in x at frame `jump`, then walks 0.01 m a frame from 25 on:
  // every joint moves as the root does.
  auto person_with_jump_at = [&](int64_t jump) {
    auto person = torch::zeros({T, kNumRows, 3});
    for (int64_t h = 0; h < T; ++h)
      person[h][kTranslationRow][0] = (h >= jump ? 0.3 : 0.0) + (h >= 25 ? 0.01 * double(h - 25) : 0.0);
    return person;
  };
  SegmentSteps at_boundary;
  at_boundary.add(skeleton, person_with_jump_at(10), L);  // boundaries at frames 10 and 20
  EXPECT_EQ(at_boundary.boundaries, 2);
  EXPECT_EQ(at_boundary.others, 27);
  EXPECT_NEAR(at_boundary.boundary_m(), 0.3 / 2, 1e-5);
  EXPECT_NEAR(at_boundary.other_m(), 4 * 0.01 / 27, 1e-5);
  SegmentSteps inside;
  inside.add(skeleton, person_with_jump_at(15), L);
  EXPECT_NEAR(inside.boundary_m(), 0.0, 1e-5);
  EXPECT_NEAR(inside.other_m(), (0.3 + 4 * 0.01) / 27, 1e-5);
  inside.add(skeleton, person_with_jump_at(10), L);  // sums over persons
  EXPECT_NEAR(inside.boundary_m(), 0.3 / 4, 1e-5);
}
