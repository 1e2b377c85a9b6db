#pragma once
// Simple, recognizer-free reaction metrics (the ST-GCN metrics come with the evaluation issue):
// joint-position error to the ground truth and a Fréchet distance between feature distributions.
#include <cmath>
#include <vector>

#include <ATen/core/Generator.h>
#include <torch/torch.h>

#include "arflow/skeleton.h"

namespace arflow {

// Joint positions of both persons of pairs [N,T,56,6] in each pair's actor frame at frame 0 (origin
// under the actor's pelvis, actor facing +z): [N,2,T,55,3] float64.
torch::Tensor canonical_joints(const Skeleton& skeleton, const torch::Tensor& pairs);

// Mean Euclidean distance between matching joints (MPJPE), metres: a, b: [..., 3], one shape.
double mean_joint_error(const torch::Tensor& a, const torch::Tensor& b);

// Mean per-joint position error of the reactor (person 1), metres: a, b: [N,2,T,55,3].
double reactor_mpjpe(const torch::Tensor& a, const torch::Tensor& b);
// The same per sequence: [N] float64 (every sequence has T frames, so reactor_mpjpe is its mean).
torch::Tensor reactor_errors(const torch::Tensor& a, const torch::Tensor& b);

// A per-sequence descriptor of the reactor in the actor's frame: 12 body joints x 8 evenly spaced
// frames x 3 -> [N,288]. joints: [N,2,T,55,3].
torch::Tensor reaction_descriptor(const torch::Tensor& joints);

// Contact: whether, in some frame, a hand joint (wrist or finger) of either person comes within
// `reach` metres of any joint of the other: joints [N,2,T,55,3] -> [N] bool. Pushing bodies apart
// (RE-GUID) must not cost the touch that a hug or a handshake needs; eval reports the share.
torch::Tensor hand_contact(const torch::Tensor& joints, double reach = 0.06);
// The classes where the persons touch, by the synthetic benchmark's names (push, handshake, hug,
// high_five, hand_over): class index -> true. classes: a dataset's class names.
std::vector<bool> contact_classes(const std::vector<std::string>& classes);

// Diversity (App. H, as ACTOR's / ReGenNet's evaluator): the mean distance between the features
// [N,F] of `times` pairs of rows drawn independently with replacement (S_d = 200). The pairs come
// from a generator of their own, seeded `seed`: a row's diversity does not depend on how many
// numbers anything drew before it (a sampling's noise moved the Real row's 3.75 to 4.25). N >= 2.
double diversity(const torch::Tensor& features, int64_t times = 200, uint64_t seed = 0);

// Per-actor diversity (the spread that the paper's stochastic sampling, Eq. 16-17 and Tab. C.1,
// is for): features [N,K,F] of K >= 2 generated partners of each of N known persons -> the mean
// over the N persons of the mean distance between their K features, over all K(K-1)/2 pairs.
// 0 when every person gets one reaction however often asked; deterministic (no random pairs).
double per_actor_diversity(const torch::Tensor& features);

// Multimodality (App. H, as ReGenNet's evaluator): for every class present in labels [N] (int64,
// 0..num_classes-1), `times` pairs (S_l = 20) of rows of that class drawn with replacement; the
// sum of their feature distances divided by times x num_classes (ReGenNet divides by all the
// classes, present or not). features: [N,F]. The pairs from a generator of their own, seeded `seed`.
double multimodality(const torch::Tensor& features, const torch::Tensor& labels, int64_t num_classes,
                     int64_t times = 20, uint64_t seed = 0);

// Recognition accuracy: the share of rows whose largest logit is the label. logits [N,C], labels [N].
double recognition_accuracy(const torch::Tensor& logits, const torch::Tensor& labels);

// A metric over repeated evaluations (seeds): mean, the 95% interval half-width of the mean
// (1.96 s / sqrt(n), s the sample standard deviation; 0 for one value), and the "±" ReGenNet's
// tables print (eval/easy_table.py: 1.96 x the population variance).
// lo, hi: the 95% interval over the test persons (percentile_bounds of the statistics of
// half_of_persons' samples; NaN when none was drawn), which covers which persons were drawn as
// well as the sampler's noise (docs/evaluation.md, "Intervals").
// halves: the statistic on each half-sample, in the order drawn. Two rows of one run, or two runs
// on the same test set with the same seed, samples and repeats, were scored on the same halves, so
// their differences half by half give the interval of a difference (scripts/tables.py).
struct Interval {
  double mean = 0, ci95 = 0, regennet_pm = 0;
  double lo = std::nan(""), hi = std::nan("");
  std::vector<double> halves;
};
Interval interval_of(const std::vector<double>& values);

// One sample of the delete-half jackknife over known persons (Shao & Wu 1989, d = n/2): half of
// the persons (floor), drawn without replacement (generator g), each with every row generated from
// it. A statistic of n/2 persons drawn so varies about as much as the statistic of all n (for a
// mean exactly: the finite-population correction halves the variance that half the persons
// double). Not a bootstrap: a resample with replacement repeats rows, which makes a Fréchet
// distance's covariances near singular (docs/evaluation.md, "Intervals"). person_of_row: [R] int64
// in 0..persons-1 (the test sequence each row's known person came from), persons >= 2 -> row
// indices [M] int64, ascending.
torch::Tensor half_of_persons(const torch::Tensor& person_of_row, int64_t persons, at::Generator& g);
// The 95% bounds of such samples, into interval.lo / hi (and the statistics, as drawn, into
// interval.halves): estimate + the 2.5th and 97.5th
// percentiles of the statistics (linear interpolation between order statistics, numpy's default)
// - their mean. Half the persons move a Fréchet distance up (its finite-sample bias); the spread
// is kept and put around the estimate; a lower bound below 0 is 0 (every metric of the tables is
// a distance, a share or a mean length). NaN statistics are dropped; none left: lo / hi unchanged.
void percentile_bounds(std::vector<double> statistics, double estimate, Interval& interval);

// Fréchet distance between Gaussians fitted to two feature sets [N,F] and [M,F] (as FID):
// |mu_a - mu_b|^2 + tr(S_a + S_b - 2 (S_a^1/2 S_b S_a^1/2)^1/2), in float64.
double frechet_distance(const torch::Tensor& a, const torch::Tensor& b);

}  // namespace arflow
