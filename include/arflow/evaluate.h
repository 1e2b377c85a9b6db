#pragma once
// The evaluation protocol (interim, recognizer-free; the ST-GCN table comes with the evaluation
// issue): generate the partner of each test sequence's known person, then compare with the truth
// and with two trivial baselines. The CLI only prints the result or writes it as JSON.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "arflow/dataset.h"
#include "arflow/generate.h"
#include "arflow/physics.h"
#include "arflow/skeleton.h"

namespace arflow {

struct EvalOptions {
  int64_t samples = 200;   // test sequences (the first N)
  int64_t reference = 1000;  // training sequences for the reference distribution and the baselines
  GenerateOptions generate;  // steps, direction (reverse: the known person is the reactor), x0 source, hook
  int64_t batch = 64;      // sequences generated at once
};

struct EvalRow {
  std::string name;
  double mpjpe_m;   // mean per-joint position error of the generated person, metres
  double frechet;   // Fréchet distance of reaction descriptors to the training set's
  double diversity; // mean distance between the descriptors of random pairs of sequences (Guo et al. 2020's Div, on our descriptor)
  PhysicalMetrics physical;  // IV / IF of the pair, skate of the generated (or real) person
};

struct EvalResult {
  int64_t sequences = 0, frames = 0;
  int steps = 0;
  bool reverse = false;
  std::string model;  // PartnerModel::describe()
  int64_t model_step = 0;
  double generate_seconds = 0;  // wall time of generating the N partners (batched)
  std::string guidance;  // "none", "re-guid ...", "traditional ..." with its parameters
  std::vector<EvalRow> rows;  // real, the model, mirrored-actor baseline, mean-reaction baseline
};

// Clips of T frames of the first n sequences, padded with the last frame: [N,T,56,6] pairs;
// swap = the reactor's channels first.
torch::Tensor first_pairs(const RawDataset& data, int64_t n, int64_t T, bool swap = false);

// Runs the protocol. Every pair is seen from the known person (forward: the actor; reverse: the
// reactor): canonical_joints puts it at the origin facing +z, and the errors are the generated
// person's. Shows a progress bar; Ctrl-C stops it (Interrupted).
EvalResult evaluate_generation(const PartnerModel& model, const RawDataset& test, const RawDataset& train,
                               const Skeleton& skeleton, const EvalOptions& options);

nlohmann::json to_json(const EvalResult& result);

}  // namespace arflow
