#pragma once
// Role switching (paper App. B.5; docs/roles.md): one person is given, and which of the two acts
// changes over time. A role classifier tells from the given person's recent frames whether that
// person acts or reacts; ARFlow then runs forward (generate the reaction) or in reverse (generate
// the action) with the same model, and the generated partner is joined across a switch without a
// jump.
#include <cstdint>
#include <string>
#include <vector>

#include <torch/torch.h>

#include <nlohmann/json.hpp>

#include "arflow/dataset.h"
#include "arflow/physics.h"
#include "arflow/recognizer.h"
#include "arflow/skeleton.h"
#include "arflow/stream.h"

namespace arflow {

// Which person acts at each frame: [frames] int64, 0 = A (channels 0:3), 1 = B: first_actor until
// switches[0], then the other, and so on (switches ascending).
torch::Tensor acting_person(int first_actor, const std::vector<int64_t>& switches, int64_t frames);
// The same from a dataset sequence's attributes (first_actor, segments, switch_1 ..
// switch_<segments-1>: arflow synth --role-switching); UserError naming `where` when it has none.
torch::Tensor acting_person(const RawSequence& sequence, const std::string& where);

// The classifier's classes (the "classes" of its training windows): 0 acting, 1 reacting.
const std::vector<std::string>& role_class_names();

// The role classifier's training windows, causal: for each sequence, each person p and every
// `stride`-th frame h, the W = `window` frames h-W+1..h of person p alone (frames before 0 repeat
// frame 0), as a pair [W,56,6] with p in both channel halves, labelled 0 when p acts at frame h
// (the sequence's role annotation, acting_person in synth.h), 1 when it reacts. UserError for a
// sequence without annotation.
std::vector<RawSequence> role_windows(const RawDataset& data, int64_t window, int64_t stride);
// The window of frames h = 0, stride, 2·stride, ... of one person: person [T,56,3] ->
// [ceil(T / stride),W,56,6] (as role_windows; stride 1: every frame).
torch::Tensor person_windows(const torch::Tensor& person, int64_t window, int64_t stride = 1);

// A trained role classifier: an ST-GCN recognizer (arflow recognizer train --roles) on windows of
// its training window length, with REC/roles.json saying so.
class RoleClassifier {
 public:
  // UserError "<dir>/...: ..." for a missing or corrupt run, or a recognizer that is not one.
  static RoleClassifier load(const std::string& dir, const std::string& device = "cpu");
  // person: [T,56,3] -> [T] int64, the classifier's state at each frame (0 acting, 1 reacting),
  // from frames <= h only: the raw argmax, held (hold_roles) for `hold()` frames.
  torch::Tensor raw_roles(const torch::Tensor& person) const;
  torch::Tensor roles(const torch::Tensor& person) const;
  int64_t window() const { return recognizer_.clip_frames(); }
  int64_t hold() const { return hold_; }
  int64_t step() const { return recognizer_.step(); }

 private:
  explicit RoleClassifier(Recognizer r, int64_t hold) : recognizer_(std::move(r)), hold_(hold) {}
  Recognizer recognizer_;
  int64_t hold_;
};
// Writes RUN/roles.json (what makes a recognizer run a role classifier).
void write_role_classifier_marker(const std::string& dir, int64_t window, int64_t hold);

// How often a role classifier's state agrees with the annotation, summed over the persons added:
// raw [T] int64 (RoleClassifier::raw_roles), truth [T] int64 (0 acting, 1 reacting), the held
// state as hold_roles(raw, hold).
struct RoleAgreement {
  int64_t frames = 0, raw = 0, held = 0;  // frames seen, and those the raw / held state gets right
  void add(const torch::Tensor& raw_roles, const torch::Tensor& truth, int64_t hold);
  double raw_rate() const { return frames > 0 ? double(raw) / double(frames) : -1; }
  double held_rate() const { return frames > 0 ? double(held) / double(frames) : -1; }
};

// A causal debounce: the state changes to the other value only after `hold` consecutive frames of
// it. raw: [T] int64 -> [T] int64. hold <= 1 returns raw.
torch::Tensor hold_roles(const torch::Tensor& raw, int64_t hold);

// The partner of a given person whose role changes: person [T,56,3] (world coordinates), reverse
// [T] int64 (0: the person acts, generate the reaction; 1: it reacts, generate the action) ->
// [T,56,3] the partner. Two streaming sessions (stream.h) see every frame, forward and reverse
// (only those a direction of `reverse` needs); after a switch at frame s the output crossfades
// from the old direction's partner to the new one's over `blend` frames (6D rotations and
// translations mixed linearly, weight crossfade_weight(h - s + 1, blend)), so it does not jump.
// options.generate.reverse is ignored. A progress bar when `progress`.
torch::Tensor generate_with_roles(const std::shared_ptr<const StreamEngine>& engine, const torch::Tensor& person,
                                  const torch::Tensor& reverse, const StreamOptions& options, int64_t blend = 10,
                                  bool progress = true);

// The role flags of sample and eval checked against a run's config before anything is loaded:
// roles is auto, forward or reverse; a role classifier with auto and only then; no --reverse (the
// direction follows the roles); an ARFlow run without label conditioning, or, where
// `baseline_forward`, the conditional baseline with forward. UserError "--flag: ..." otherwise.
void check_role_request(const std::string& roles, bool has_classifier, bool reverse, const Config& run,
                        bool baseline_forward);

// A run for role switching, read once: the PartnerModel (describe, the baseline's generation)
// and, for an ARFlow run, the streaming engine on the same weights (null for the baseline).
struct RoleRun {
  std::unique_ptr<PartnerModel> model;
  std::shared_ptr<StreamEngine> engine;
};
RoleRun load_role_run(const std::string& dir, const std::string& device = "cpu");

// ---------------------------------------------------------------- Tab. B.6

// The partner's mean joint move per frame (Tab. B.6's jump column), split between the segment
// boundaries and the other frames, summed over the persons added: person [T,56,3]; frame h >= 1
// moves |joints(h) - joints(h-1)| averaged over the 55 joints; h is a boundary when it is a
// multiple of segment_frames.
struct SegmentSteps {
  double boundary_sum = 0, other_sum = 0;
  int64_t boundaries = 0, others = 0;
  void add(const Skeleton& skeleton, const torch::Tensor& person, int64_t segment_frames);
  double boundary_m() const { return boundaries > 0 ? boundary_sum / double(boundaries) : 0; }
  double other_m() const { return others > 0 ? other_sum / double(others) : 0; }
};

struct RoleEvalOptions {
  std::string roles = "auto";  // auto (needs the classifier), forward, reverse
  int64_t samples = 0;         // test sequences, the first N (0: all)
  StreamOptions stream;        // ARFlow: steps, guidance
  GenerateOptions generate;    // the baseline: steps
  int64_t blend = 10;          // generate_with_roles
};
struct RoleEvalRow {
  std::string name;
  bool has_fid = true;
  double fid = 0, accuracy = 0, diversity = 0, multimodality = 0;
  PhysicalMetrics physical;  // of the segment windows, person 0 the given person
  double boundary_step_m = 0;  // the partner's mean joint move from frame s-1 to s at the segment boundaries
  double other_step_m = 0;     // ... at every other frame
};
struct RoleEvalResult {
  int64_t sequences = 0, windows = 0, segment_frames = 0;
  std::string model, roles;
  double raw_role_accuracy = -1, role_accuracy = -1;  // per frame, vs the annotation (auto only)
  std::vector<RoleEvalRow> rows;  // Real, the model
};
// Tab. B.6's protocol on role-switching sequences (roles_test.h5): person A of each sequence is
// given; the model generates B over the whole sequence (an ARFlow run: generate_with_roles with the
// classifier's state (auto) or one direction; the conditional baseline: forward only, each segment
// on its own, since it has no reverse). Each segment is a window arranged by the true roles (the
// acting person in channels 0:3) and labelled with the segment's class; FID compares the
// recognizer's features of the real and generated windows (the Real row: the test windows vs the
// training windows when `train` is given); accuracy, diversity, multimodality, IF / IV / skate of
// the windows; the boundary jump of the partner. UserError for a baseline with auto or reverse,
// auto without a classifier (check_role_request), a recognizer of another class count.
RoleEvalResult evaluate_role_switching(const std::string& model_dir, const Recognizer& recognizer,
                                       const RoleClassifier* classifier, const RawDataset& test, const RawDataset* train,
                                       const Skeleton& skeleton, const RoleEvalOptions& options,
                                       const std::string& device = "cpu");
nlohmann::json to_json(const RoleEvalResult& result);

}  // namespace arflow
