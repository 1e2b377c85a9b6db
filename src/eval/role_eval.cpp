// Tab. B.6: role switching evaluated (role_eval.h).
#include "role_eval.h"

#include "arflow/checkpoint.h"
#include "arflow/errors.h"
#include "arflow/generate.h"
#include "arflow/metrics.h"
#include "arflow/pair_layout.h"
#include "progress.h"
#include "role_annotation.h"

namespace arflow {

namespace {

struct Segmented {
  torch::Tensor acting;  // [T] int64, per frame (acting_person)
  int first_actor = 0;   // segment k's actor: (first_actor + k) mod 2
  int64_t length = 0;    // L
  std::vector<int64_t> classes;
};

Segmented segments_of(const RawSequence& seq, const std::string& where) {
  const auto acting = acting_person(seq, where);  // checks first_actor
  const auto length = seq.attributes.find("segment_frames");
  if (length == seq.attributes.end() || !(length->second >= 1) || length->second != std::floor(length->second))
    fail(where, "needs the attribute segment_frames (a whole number >= 1)");
  Segmented s{acting, static_cast<int>(seq.attributes.at("first_actor")), static_cast<int64_t>(length->second), {}};
  for (int64_t k = 0; k * s.length < seq.motion.size(0); ++k) {
    const auto c = seq.attributes.find("class_" + std::to_string(k));
    if (c == seq.attributes.end())
      fail(where, "has no attribute class_" + std::to_string(k) + " (each segment's class)");
    s.classes.push_back(static_cast<int64_t>(c->second));
  }
  return s;
}

// pair [T,56,6] (A 0:3, B 3:6) -> [S,L,56,6], the whole segments; by_role: each with the segment's
// actor in channels 0:3 (otherwise A, B).
torch::Tensor segment_windows(const torch::Tensor& pair, const Segmented& s, bool by_role) {
  std::vector<torch::Tensor> windows;
  for (size_t k = 0; k < s.classes.size() && int64_t(k + 1) * s.length <= pair.size(0); ++k) {
    auto w = pair.narrow(0, int64_t(k) * s.length, s.length);
    if (by_role && (s.first_actor + k) % 2 == 1)  // B acts in segment k
      w = torch::cat({w.narrow(-1, 3, 3), w.narrow(-1, 0, 3)}, -1);
    windows.push_back(w);
  }
  return torch::stack(windows);
}

struct Windows {
  std::vector<torch::Tensor> pairs;        // [S,L,56,6] per sequence, by role
  std::vector<torch::Tensor> given_first;  // the same, A (the given person) in channels 0:3
  std::vector<int64_t> labels;
  SegmentSteps steps;  // the partner's
  void add(const Skeleton& skeleton, const torch::Tensor& pair, const Segmented& s) {
    auto w = segment_windows(pair, s, true);
    pairs.push_back(w);
    given_first.push_back(segment_windows(pair, s, false));
    labels.insert(labels.end(), s.classes.begin(), s.classes.begin() + w.size(0));
    steps.add(skeleton, pair.narrow(-1, 3, 3).contiguous(), s.length);
  }
};

RoleEvalRow score(const std::string& name, const Windows& w, const Recognizer& recognizer,
                  const torch::Tensor& reference, const Skeleton& skeleton) {
  auto pairs = torch::cat(w.pairs);  // [N,L,56,6]
  auto out = recognizer.run(pairs);
  auto labels = torch::tensor(w.labels, torch::kLong);
  RoleEvalRow row;
  row.name = name;
  row.has_fid = reference.defined();
  if (row.has_fid) row.fid = frechet_distance(reference, out.features);
  row.accuracy = recognition_accuracy(out.logits, labels);
  row.diversity = diversity(out.features);
  row.multimodality = multimodality(out.features, labels, recognizer.num_classes());
  row.boundary_step_m = w.steps.boundary_m();
  row.other_step_m = w.steps.other_m();
  // the physics with person 0 the given person A (the floor and the skate's person are B's)
  row.physical = physical_metrics(pair_joints(skeleton, torch::cat(w.given_first)).transpose(1, 2));
  return row;
}

}  // namespace

void SegmentSteps::add(const Skeleton& skeleton, const torch::Tensor& person, int64_t segment_frames) {
  if (segment_frames < 1) fail("roles", "segments are at least 1 frame long");
  const auto joints = person_joints(skeleton, person).to(torch::kDouble);  // [T,55,3]
  const int64_t T = joints.size(0);
  if (T < 2) return;
  const auto moves = (joints.narrow(0, 1, T - 1) - joints.narrow(0, 0, T - 1)).norm(2, -1).mean(-1);  // [T-1]: h-1 -> h
  const auto a = moves.accessor<double, 1>();
  for (int64_t h = 1; h < T; ++h) {
    const bool boundary = h % segment_frames == 0;
    (boundary ? boundary_sum : other_sum) += a[h - 1];
    ++(boundary ? boundaries : others);
  }
}

RoleEvalResult evaluate_role_switching(const std::string& model_dir, const Recognizer& recognizer,
                                       const RoleClassifier* classifier, const RawDataset& test,
                                       const RawDataset* train, const Skeleton& skeleton,
                                       const RoleEvalOptions& options, const std::string& device) {
  check_role_request(options.roles, classifier != nullptr, false, read_run_config(model_dir), true);
  if (static_cast<int>(test.classes.size()) != recognizer.num_classes())
    fail(test.path, "has " + std::to_string(test.classes.size()) + " classes, the recognizer " +
                        std::to_string(recognizer.num_classes()));
  const auto [model, engine] = load_role_run(model_dir, device);
  const bool arflow = engine != nullptr;
  const int64_t n =
      options.samples > 0 ? std::min<int64_t>(options.samples, test.sequences.size()) : test.sequences.size();
  RoleEvalResult result;
  result.sequences = n;
  result.roles = options.roles;
  result.model = model->describe();
  Windows real, generated;
  RoleAgreement agreement;
  Progress progress("eval roles", n);
  for (int64_t i = 0; i < n; ++i) {
    check_interrupted();
    const auto& seq = test.sequences[i];
    const auto s = segments_of(seq, test.path + "[" + seq.key + "]");
    result.segment_frames = s.length;
    const auto given = seq.motion.narrow(-1, 0, 3).contiguous();  // person A
    torch::Tensor partner;
    if (arflow) {
      torch::Tensor reverse = torch::full({given.size(0)}, options.roles == "reverse" ? 1 : 0, torch::kLong);
      if (options.roles == "auto") {
        const auto raw = classifier->raw_roles(given);
        reverse = hold_roles(raw, classifier->hold());     // A reacting -> generate the actor
        agreement.add(raw, s.acting, classifier->hold());  // A reacts where B acts
      }
      partner = generate_with_roles(engine, given, reverse, options.stream, options.blend, false);
    } else {  // each segment forward, on its own
      const int64_t S = given.size(0) / s.length;
      auto persons = given.narrow(0, 0, S * s.length).view({S, s.length, kNumRows, 3});
      GenerateOptions g = options.generate;
      g.reverse = false;
      partner = generate_partners(*model, persons, g).reshape({S * s.length, kNumRows, 3});
      if (partner.size(0) < given.size(0))  // a last partial segment: not scored, repeat the last frame
        partner =
            torch::cat({partner, partner[-1].unsqueeze(0).expand({given.size(0) - partner.size(0), kNumRows, 3})});
    }
    real.add(skeleton, seq.motion, s);
    generated.add(skeleton, torch::cat({given, partner}, -1), s);
    progress.update(i + 1);
  }
  progress.finish();
  result.raw_role_accuracy = agreement.raw_rate();
  result.role_accuracy = agreement.held_rate();
  torch::Tensor reference;
  if (train) {
    Windows train_windows;
    for (const auto& seq : train->sequences)
      train_windows.add(skeleton, seq.motion, segments_of(seq, train->path + "[" + seq.key + "]"));
    reference = recognizer.run(torch::cat(train_windows.pairs)).features;
  }
  const auto real_features = recognizer.run(torch::cat(real.pairs)).features;
  result.windows = real_features.size(0);
  // Diversity and multimodality draw their pairs from their own generator (metrics.h): the Real
  // row is the same in every eval --roles of a test set, whatever the generation above drew.
  result.rows.push_back(score("Real", real, recognizer, reference, skeleton));
  const std::string name =
      arflow ? (options.roles == "auto" ? "ARFlow, role switching" : "ARFlow, " + options.roles + " only")
             : "ReGenNet baseline, forward only";
  result.rows.push_back(score(name, generated, recognizer, real_features, skeleton));
  return result;
}

nlohmann::json to_json(const RoleEvalResult& r) {
  nlohmann::json rows = nlohmann::json::array();
  for (const auto& row : r.rows) {
    nlohmann::json j = {{"name", row.name},
                        {"accuracy", row.accuracy},
                        {"diversity", row.diversity},
                        {"multimodality", row.multimodality},
                        {"if_percent", row.physical.if_percent},
                        {"iv_cm3", row.physical.iv_cm3},
                        {"skate_cm", row.physical.skate_cm},
                        {"jitter_mm", row.physical.jitter_mm},
                        {"boundary_step_m", row.boundary_step_m},
                        {"other_step_m", row.other_step_m}};
    j["fid"] = row.has_fid ? nlohmann::json(row.fid) : nlohmann::json(nullptr);
    rows.push_back(j);
  }
  nlohmann::json j = {{"sequences", r.sequences}, {"windows", r.windows}, {"segment_frames", r.segment_frames},
                      {"model", r.model},         {"roles", r.roles},     {"rows", rows}};
  if (r.role_accuracy >= 0) j["role_accuracy"] = {{"raw", r.raw_role_accuracy}, {"held", r.role_accuracy}};
  return j;
}

}  // namespace arflow
