#pragma once
// Tab. B.6: role switching evaluated (paper App. B.5; docs/roles.md).
#include <cstdint>
#include <string>
#include <vector>

#include <torch/torch.h>

#include <nlohmann/json.hpp>

#include "arflow/dataset.h"
#include "arflow/physics.h"
#include "arflow/recognizer.h"
#include "arflow/skeleton.h"
#include "role_classifier.h"
#include "role_switching.h"

namespace arflow {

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
  PhysicalMetrics physical;    // of the segment windows, person 0 the given person
  double boundary_step_m = 0;  // the partner's mean joint move from frame s-1 to s at the segment boundaries
  double other_step_m = 0;     // ... at every other frame
};
struct RoleEvalResult {
  int64_t sequences = 0, windows = 0, segment_frames = 0;
  std::string model, roles;
  double raw_role_accuracy = -1, role_accuracy = -1;  // per frame, vs the annotation (auto only)
  std::vector<RoleEvalRow> rows;                      // Real, the model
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
                                       const RoleClassifier* classifier, const RawDataset& test,
                                       const RawDataset* train, const Skeleton& skeleton,
                                       const RoleEvalOptions& options, const std::string& device = "cpu");
nlohmann::json to_json(const RoleEvalResult& result);

}  // namespace arflow
