#include "arflow/evaluate.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "arflow/errors.h"
#include "arflow/metrics.h"
#include "arflow/progress.h"
#include "arflow/rotation.h"

namespace arflow {

torch::Tensor first_pairs(const RawDataset& d, int64_t n, int64_t T, bool swap) {
  std::vector<torch::Tensor> out;
  for (int64_t i = 0; i < std::min<int64_t>(n, d.sequences.size()); ++i) {
    auto m = d.sequences[i].motion;
    if (m.size(0) >= T) m = m.narrow(0, 0, T);
    else m = torch::cat({m, m.narrow(0, m.size(0) - 1, 1).expand({T - m.size(0), kNumRows, 6})});
    if (swap) m = torch::cat({m.narrow(-1, 3, 3), m.narrow(-1, 0, 3)}, -1);
    out.push_back(m);
  }
  return torch::stack(out);
}

namespace {

// The generated partner of every known person (channels 0:3 of pairs [N,T,56,6]) -> pairs
// [N,T,56,6] of the known person and the generated one; batched, each clip at its own origin.
torch::Tensor generate_all(const PartnerModel& model, const torch::Tensor& pairs, const EvalOptions& o) {
  const int64_t N = pairs.size(0);
  std::vector<torch::Tensor> out;
  Progress progress("eval", N);
  for (int64_t first = 0; first < N; first += o.batch) {
    check_interrupted();
    auto known = pairs.narrow(0, first, std::min(o.batch, N - first)).narrow(-1, 0, 3).contiguous();  // [b,T,56,3]
    out.push_back(torch::cat({known, generate_partners(model, known, o.generate)}, -1));
    progress.update(first + known.size(0));
  }
  progress.finish();
  return torch::cat(out);
}

}  // namespace

EvalResult evaluate_generation(const PartnerModel& model, const RawDataset& test, const RawDataset& train,
                               const Skeleton& skeleton, const EvalOptions& o) {
  if (model.config().model.num_classes > 0)
    fail("eval", "label-conditioned models are not evaluated yet (the evaluation issue)");
  const int64_t T = model.config().train.clip_frames;
  const bool reverse = o.generate.reverse;
  auto test_pairs = first_pairs(test, o.samples, T, reverse);
  auto train_pairs = first_pairs(train, o.reference, T, reverse);
  const int64_t N = test_pairs.size(0);
  auto truth = canonical_joints(skeleton, test_pairs);
  const auto started = std::chrono::steady_clock::now();
  auto generated_pairs = generate_all(model, test_pairs, o);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  auto generated = canonical_joints(skeleton, generated_pairs);
  auto train_joints = canonical_joints(skeleton, train_pairs);
  // Baseline 1: the known person's own motion turned around and put where partners stand on average.
  auto mirror = truth.clone();
  auto turn = axis_angle_to_matrix(torch::tensor({0.0, M_PI, 0.0}, torch::kFloat64));
  auto where = train_joints.select(1, 1).select(1, 0).select(1, 0).mean(0);  // mean partner pelvis at frame 0
  where[1] = 0;
  mirror.select(1, 1).copy_(torch::matmul(truth.select(1, 0), turn.t()) + where);
  // Baseline 2: the training set's mean partner motion, frame by frame.
  auto mean = truth.clone();
  mean.select(1, 1).copy_(train_joints.select(1, 1).mean(0).unsqueeze(0).expand_as(mean.select(1, 1)));
  auto ref = reaction_descriptor(train_joints);
  EvalResult r;
  r.sequences = N;
  r.frames = T;
  r.steps = o.generate.steps;
  r.reverse = reverse;
  r.model = model.describe();
  r.model_step = model.step();
  const std::string who = reverse ? "actions" : "reactions";
  auto row = [&](const std::string& name, const torch::Tensor& joints) {
    auto descriptor = reaction_descriptor(joints);
    return EvalRow{name, reactor_mpjpe(joints, truth), frechet_distance(descriptor, ref), diversity(descriptor),
                   physical_metrics(joints)};
  };
  r.generate_seconds = seconds;
  r.guidance = describe(o.generate.guidance);
  r.rows = {row("real (test " + who + ")", truth), row(model.describe(), generated),
            row("baseline: mirrored known person", mirror), row("baseline: mean partner", mean)};
  return r;
}

nlohmann::json to_json(const EvalResult& r) {
  nlohmann::json rows = nlohmann::json::array();
  for (const auto& row : r.rows)
    rows.push_back({{"name", row.name}, {"mpjpe_m", row.mpjpe_m}, {"frechet", row.frechet}, {"diversity", row.diversity},
                    {"if_percent", row.physical.if_percent}, {"iv_cm3", row.physical.iv_cm3},
                    {"skate_cm", row.physical.skate_cm}});
  return {{"sequences", r.sequences}, {"frames", r.frames}, {"steps", r.steps}, {"guidance", r.guidance},
          {"generate_seconds", r.generate_seconds},
          {"ms_per_step_per_sequence", 1e3 * r.generate_seconds / std::max(1, r.steps) / std::max<int64_t>(1, r.sequences)},
          {"direction", r.reverse ? "reverse" : "forward"}, {"model", r.model}, {"model_step", r.model_step},
          {"rows", rows}};
}

}  // namespace arflow
