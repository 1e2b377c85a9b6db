#pragma once
// The evaluation protocols. The paper's (section 4.1, App. H): the ST-GCN recognizer's FID,
// accuracy, diversity and multimodality of generated pairs over repeated seeds, with IF / IV /
// skate (evaluate_recognition). The recognizer-free one (evaluate_generation): joint errors to the
// truth and a Fréchet distance of joint descriptors, against two trivial baselines. The CLI only
// prints the results or writes them as JSON.
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "arflow/dataset.h"
#include "arflow/generate.h"
#include "arflow/metrics.h"
#include "arflow/physics.h"
#include "arflow/recognizer.h"
#include "arflow/skeleton.h"

namespace arflow {

struct EvalOptions {
  int64_t samples = 200;     // test sequences (the first N)
  int64_t reference = 1000;  // training sequences for the reference distribution and the baselines
  GenerateOptions generate;  // steps, direction (reverse: the known person is the reactor), x0 source, hook
  int64_t batch = 64;        // sequences generated at once
  int per_actor = 0;         // >= 2: also generate this many partners of every known person, for their spread
  uint64_t seed = 0;         // torch's default generator is seeded with it first (beta's noise)
  // The real set the Fréchet distance of every row is taken against (its first `reference`
  // sequences); null: the training set. It must share no person with the test set.
  const RawDataset* reference_set = nullptr;
  int halves = 200;  // half-samples of the test persons for each row's persons95 bounds (0: none; none below 4 persons)
};

struct EvalRow {
  std::string name;
  double mpjpe_m = 0;    // mean per-joint position error of the generated person, metres
  double frechet = 0;    // Fréchet distance of reaction descriptors to the reference set's
  double diversity = 0;  // mean distance between the descriptors of random pairs of sequences (Guo et al. 2020's Div,
                         // on our descriptor)
  PhysicalMetrics physical;  // IV / IF of the pair, skate of the generated (or real) person
  // The share of the contact classes' pairs with hand contact (metrics.h hand_contact); NaN when
  // the test set has no contact class.
  double contact_share = std::nan("");
  // Half-samples of the test persons: lo / hi (Interval's; mean and ci95 unused) of each metric, by
  // its JSON key (mpjpe_m, frechet, if_percent, iv_cm3, skate_cm, jitter_mm, contact_share).
  std::map<std::string, Interval> persons95;
};

struct EvalResult {
  int64_t sequences = 0, frames = 0;
  int steps = 0;
  bool reverse = false;
  std::string model;  // PartnerModel::describe()
  int64_t model_step = 0;
  double generate_seconds = 0;  // wall time of generating the N partners (batched)
  std::string guidance;         // "none", "re-guid ...", "traditional ..." with its parameters
  std::string test, reference;  // the paths of the test set and of the set the Fréchet distances are taken against
  int halves = 0;               // EvalOptions::halves, or 0 below 4 test persons
  std::vector<EvalRow> rows;    // real, the model, mirrored-actor baseline, mean-reaction baseline
  int per_actor = 0;            // EvalOptions::per_actor
  // The model's per_actor_diversity (metrics.h) of per_actor partners of each known person, on the
  // reaction descriptors; NaN unless per_actor >= 2.
  double per_actor_diversity = std::nan("");
};

// Clips of T frames of the first n sequences, padded with the last frame: [N,T,56,6] pairs;
// swap = the reactor's channels first.
torch::Tensor first_pairs(const RawDataset& data, int64_t n, int64_t T, bool swap = false);

// The two trivial baselines as partner models, built from the training pairs [N,T,56,6] (actor
// channels first; swapped for reverse) in the known person's clip frame:
//  - "mirrored known person": the known person's own motion turned by pi about the vertical and put
//    where partners start on average (the mean partner root translation at frame 0, y from itself);
//  - "mean partner": the training partners' mean features, frame by frame (the 6D decoded by
//    Gram-Schmidt), the same motion for every known person.
// Their generate ignores the sampling options. A model that loses to them has learnt nothing.
std::unique_ptr<PartnerModel> mirrored_partner(const Config& config, const torch::Tensor& train_pairs);
std::unique_ptr<PartnerModel> mean_partner(const Config& config, const torch::Tensor& train_pairs);

// Runs the protocol. Every pair is seen from the known person (forward: the actor; reverse: the
// reactor): canonical_joints puts it at the origin facing +z, and the errors are the generated
// person's. Shows a progress bar; Ctrl-C stops it (Interrupted).
EvalResult evaluate_generation(const PartnerModel& model, const RawDataset& test, const RawDataset& train,
                               const Skeleton& skeleton, const EvalOptions& options);

nlohmann::json to_json(const EvalResult& result);

// ---------------------------------------------------------------- the paper's protocol

struct RecognitionEvalOptions {
  int64_t samples = 1000;  // generated pairs per repeat, from test sequences drawn without
                           // replacement (a test set smaller than this is cycled through)
  int repeats = 20;        // seeds seed, seed+1, ...
  uint64_t seed = 0;
  GenerateOptions generate;  // steps, direction, guidance
  int64_t batch = 64;        // sequences generated at once
  // When set: real.npy, generated.npy [R,N,W] float32, labels.npy [R,N] int64 and, with a
  // reference, reference.npy [M,W].
  std::string features_dir;
  // The real set every row's FID is taken against (one reference, shared by Real, the model and
  // the baselines; it must share no person with the test set); null: the training set; neither:
  // no FID, only ReGenNet's paired one.
  const RawDataset* reference = nullptr;
  // A recognizer that sees the generated person alone (model.sees reactor; actor with reverse):
  // the accuracy of the generated person alone. Null: that column is unset.
  const Recognizer* alone_recognizer = nullptr;
  int halves = 200;  // half-samples of the test persons for each Interval's lo / hi (0: none; none below 4 persons)
};

// One row of the table: each metric over the repeats (Interval: mean, ± over the repeats, and
// lo / hi over half-samples of the test persons).
//  - fid: against the one reference (has_fid false without one);
//  - fid_paired: ReGenNet's, against the real pairs of the same drawn test clips, whose known
//    persons the model was given (has_fid_paired false for the Real row);
//  - accuracy: the pair recognizer's (the known person is real, so it reads the class off it);
//    accuracy_alone: the alone recognizer's, from the generated person alone.
struct RecognitionRow {
  std::string name;
  bool has_fid = true, has_fid_paired = true, has_accuracy_alone = false;
  Interval fid, fid_paired, accuracy, accuracy_alone, diversity, multimodality, if_percent, iv_cm3, skate_cm, jitter_mm;
};

struct RecognitionEvalResult {
  int64_t samples = 0, frames = 0, test_sequences = 0, reference_sequences = 0;
  int repeats = 0, steps = 0, halves = 0;  // halves: the half-samples drawn (0 below 4 test persons)
  bool reverse = false;
  std::string model, guidance, recognizer, alone_recognizer;
  std::string test, reference;  // the paths of the test set and of the reference set
  int64_t model_step = 0, recognizer_step = 0;
  double ms_per_frame = 0;           // generation wall time per generated frame (batched), mean over repeats
  std::vector<RecognitionRow> rows;  // "Real", the model, then (with a training set) the two baselines
};

// The paper's protocol: per repeat r (seed + r), `samples` test clips (the first T frames, T the
// recognizer's clip length) are drawn; the model generates the partner of each known person (the
// actor; with reverse, the reactor), a generated pair being the known person with the generated
// one. Every row (Real, the model, the baselines) is scored on the same drawn clips: its FID
// against the one reference (options.reference, else `train`), its paired FID (ReGenNet's)
// against the real pairs of those clips, accuracy, diversity and multimodality of its pairs, and
// IF / IV / skate / jitter (physical_metrics, of the generated person). With `train`, the trivial
// baselines (mirrored_partner, mean_partner of its pairs) get rows of their own: the floor under
// every model. Real's and a baseline's pairs depend on the test clip alone, so they are
// recognised and measured once on every clip, and each repeat draws its rows from that. Then
// options.halves half-samples of the test persons (half_of_persons, the repeats in turn) give
// each metric's lo / hi (not diversity's and multimodality's). Progress bar; Ctrl-C stops it.
// UserError when the recognizer was trained on another class count than the test set, or the
// alone recognizer does not see the generated person.
RecognitionEvalResult evaluate_recognition(const PartnerModel& model, const Recognizer& recognizer,
                                           const RawDataset& test, const RawDataset* train, const Skeleton& skeleton,
                                           const RecognitionEvalOptions& options);
nlohmann::json to_json(const RecognitionEvalResult& result);

}  // namespace arflow
