// Role switching (roles.h, docs/roles.md): the role classifier's windows, its inference, and the
// generation that switches direction with the given person's role.
#include "arflow/roles.h"

#include <cstdio>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "arflow/checkpoint.h"
#include "arflow/errors.h"
#include "arflow/files.h"
#include "arflow/pair_layout.h"
#include "arflow/progress.h"

namespace arflow {

const std::vector<std::string>& role_class_names() {
  static const std::vector<std::string> names = {"acting", "reacting"};
  return names;
}

torch::Tensor acting_person(int first_actor, const std::vector<int64_t>& switches, int64_t frames) {
  auto out = torch::full({frames}, first_actor, torch::kLong);
  for (int64_t from : switches)
    if (from < frames) {
      auto after = out.narrow(0, from, frames - from);
      after.copy_(1 - after);  // the other person from here on
    }
  return out;
}

torch::Tensor acting_person(const RawSequence& sequence, const std::string& where) {
  auto value = [&](const std::string& name) {
    const auto it = sequence.attributes.find(name);
    if (it == sequence.attributes.end())
      fail(where, "has no role annotation (attribute " + name + ": arflow synth --role-switching)");
    if (!(it->second >= 0) || it->second != std::floor(it->second) || it->second > 1e9)
      fail(where, "role annotation " + name + " is not a whole number >= 0");
    return static_cast<int64_t>(it->second);
  };
  const int64_t first = value("first_actor"), segments = value("segments");
  if (first > 1) fail(where, "role annotation first_actor must be 0 or 1");
  std::vector<int64_t> switches;
  for (int64_t s = 1; s < segments; ++s) {
    switches.push_back(value("switch_" + std::to_string(s)));
    if (switches.size() > 1 && switches.back() <= switches[switches.size() - 2])
      fail(where, "role annotation switch_" + std::to_string(s) + " is not after the previous switch");
  }
  return acting_person(static_cast<int>(first), switches, sequence.motion.size(0));
}

torch::Tensor person_windows(const torch::Tensor& person, int64_t window, int64_t stride) {
  const auto ends = torch::arange(0, person.size(0), stride, torch::kLong);  // the windows' frames h
  // frame index of window h's slot i: h - W + 1 + i, clamped at 0
  auto index = (ends.unsqueeze(1) + torch::arange(window, torch::kLong).unsqueeze(0) - (window - 1)).clamp_min(0);
  auto frames = person.index_select(0, index.flatten()).view({ends.size(0), window, kNumRows, 3});
  return torch::cat({frames, frames}, -1);  // the person in both channel halves
}

std::vector<RawSequence> role_windows(const RawDataset& data, int64_t window, int64_t stride) {
  if (window < 1 || stride < 1) fail("--roles", "the window and the stride must be at least 1 frame");
  std::vector<RawSequence> out;
  for (const auto& seq : data.sequences) {
    const auto acting = acting_person(seq, data.path + "[" + seq.key + "]");
    const size_t kept = 2 * size_t((seq.motion.size(0) + stride - 1) / stride);  // both persons' windows
    if (out.size() + kept > 999999) fail(data.path, "more than 999,999 role windows: use a larger --window or fewer sequences");
    for (int p = 0; p < 2; ++p) {
      const auto windows = person_windows(seq.motion.narrow(-1, 3 * p, 3), window, stride);
      for (int64_t h = 0; h < seq.motion.size(0); h += stride) {
        const int label = acting[h].item<int64_t>() == p ? 0 : 1;
        char key[64];
        std::snprintf(key, sizeof key, "N%06zuA%03d", out.size(), label + 1);
        out.push_back({key, windows[h / stride].contiguous(), label,
                       {{"person", double(p)}, {"frame", double(h)}}});
      }
    }
  }
  return out;
}

torch::Tensor hold_roles(const torch::Tensor& raw, int64_t hold) {
  if (hold <= 1 || raw.size(0) == 0) return raw.clone();
  auto r = raw.to(torch::kLong).contiguous();
  auto out = torch::empty_like(r);
  const int64_t* in = r.data_ptr<int64_t>();
  int64_t* o = out.data_ptr<int64_t>();
  int64_t state = in[0], run = 0;
  for (int64_t h = 0; h < r.size(0); ++h) {
    run = in[h] != state ? run + 1 : 0;
    if (run >= hold) state = in[h], run = 0;
    o[h] = state;
  }
  return out;
}

void RoleAgreement::add(const torch::Tensor& raw_roles, const torch::Tensor& truth, int64_t hold) {
  if (raw_roles.numel() != truth.numel()) fail("roles", "one annotated role per frame is needed");
  frames += truth.numel();
  raw += (raw_roles == truth).sum().item<int64_t>();
  held += (hold_roles(raw_roles, hold) == truth).sum().item<int64_t>();
}

void write_role_classifier_marker(const std::string& dir, int64_t window, int64_t hold) {
  nlohmann::json j = {{"window", window}, {"hold", hold}, {"classes", role_class_names()}};
  write_file_atomic(dir + "/roles.json", j.dump(2) + "\n");
}

RoleClassifier RoleClassifier::load(const std::string& dir, const std::string& device) {
  const std::string marker = dir + "/roles.json";
  if (!std::filesystem::exists(marker))
    fail(marker, "missing: not a role classifier (train one with arflow recognizer train --roles)");
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(read_file_bytes(marker));
  } catch (const nlohmann::json::exception& e) {
    fail(marker, std::string("not JSON: ") + e.what());
  }
  if (!j.contains("hold") || !j["hold"].is_number_integer() || j["hold"].get<int64_t>() < 0)
    fail(marker, "needs \"hold\": a whole number of frames >= 0");
  auto recognizer = Recognizer::load(dir, device);
  if (recognizer.num_classes() != 2) fail(dir, "is a recognizer of " + std::to_string(recognizer.num_classes()) + " classes, not a role classifier (2)");
  return RoleClassifier(std::move(recognizer), j["hold"].get<int64_t>());
}

torch::Tensor RoleClassifier::raw_roles(const torch::Tensor& person) const {
  return recognizer_.run(person_windows(person, window())).logits.argmax(-1);
}

torch::Tensor RoleClassifier::roles(const torch::Tensor& person) const { return hold_roles(raw_roles(person), hold_); }

void check_role_request(const std::string& roles, bool has_classifier, bool reverse, const Config& run,
                        bool baseline_forward) {
  if (roles != "auto" && roles != "forward" && roles != "reverse")
    fail("--roles", "must be auto, forward or reverse, not '" + roles + "'");
  if (reverse) fail("--reverse", "does not go with --roles (the direction follows the roles)");
  if (roles == "auto" && !has_classifier) fail("--role-classifier", "is needed with --roles auto");
  if (roles != "auto" && has_classifier) fail("--role-classifier", "is used only with --roles auto");
  if (run.method != "arflow" && !(baseline_forward && roles == "forward"))
    fail("--roles", "the " + run.method + " baseline is conditional: it generates only forward and cannot switch roles" +
                        (baseline_forward ? " (--roles forward)" : ""));
  if (run.method == "arflow" && run.model.num_classes > 0)
    fail("--roles", "needs an unconstrained model (no --condition label)");
}

RoleRun load_role_run(const std::string& dir, const std::string& device) {
  if (read_run_config(dir).method != "arflow") return {load_model(dir, device), nullptr};
  auto run = load_arflow_run(dir, device);
  auto model = make_arflow_model(run.config, run.net, run.stats, run.step, run.device);
  return {std::move(model), std::make_shared<StreamEngine>(std::move(run))};
}

torch::Tensor generate_with_roles(const std::shared_ptr<const StreamEngine>& engine, const torch::Tensor& person,
                                  const torch::Tensor& reverse, const StreamOptions& options, int64_t blend,
                                  bool progress) {
  const int64_t T = person.size(0);
  if (reverse.numel() != T) fail("--roles", "one direction per frame is needed");
  auto direction = reverse.to(torch::kLong).contiguous();
  if (T > 0 && (direction.min().item<int64_t>() < 0 || direction.max().item<int64_t>() > 1))
    fail("--roles", "a direction is 0 (forward) or 1 (reverse)");
  const int64_t* dir = direction.data_ptr<int64_t>();
  const bool any[2] = {(direction == 0).any().item<bool>(), (direction == 1).any().item<bool>()};
  std::unique_ptr<Reactor> sessions[2];
  for (int d = 0; d < 2; ++d) {
    if (!any[d]) continue;
    StreamOptions o = options;
    o.generate.reverse = d == 1;
    o.seed = options.seed + uint64_t(d);
    sessions[d] = std::make_unique<Reactor>(engine, o);
  }
  auto out = torch::empty({T, kNumRows, 3});
  std::unique_ptr<Progress> bar;
  if (progress) bar = std::make_unique<Progress>("roles", T);
  int64_t switched_at = -1;
  for (int64_t h = 0; h < T; ++h) {
    check_interrupted();
    torch::Tensor partner[2];
    for (int d = 0; d < 2; ++d)
      if (sessions[d]) partner[d] = sessions[d]->push(person[h]);
    const int64_t now = dir[h];
    if (h > 0 && now != dir[h - 1]) switched_at = h;
    torch::Tensor frame = partner[now];
    if (switched_at >= 0 && h - switched_at + 1 < blend) {
      const double w = crossfade_weight(h - switched_at + 1, blend);
      // Both partners as features in one frame (at the given person's translation now), mixed.
      const auto at = translation_frame(person[h][kTranslationRow]);
      const auto old_features = person_to_features(partner[1 - now].unsqueeze(0), at);
      const auto new_features = person_to_features(partner[now].unsqueeze(0), at);
      frame = features_to_person((1 - w) * old_features + w * new_features, at)[0];
    }
    out[h] = frame;
    if (bar) bar->update(h + 1);
  }
  if (bar) bar->finish();
  return out;
}

}  // namespace arflow

// ---------------------------------------------------------------- Tab. B.6

#include "arflow/generate.h"
#include "arflow/metrics.h"

namespace arflow {

namespace {

struct Segmented {
  torch::Tensor acting;   // [T] int64, per frame (acting_person)
  int first_actor = 0;    // segment k's actor: (first_actor + k) mod 2
  int64_t length = 0;     // L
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
    if (c == seq.attributes.end()) fail(where, "has no attribute class_" + std::to_string(k) + " (each segment's class)");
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
  std::vector<torch::Tensor> pairs;  // [S,L,56,6] per sequence, by role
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

RoleEvalRow score(const std::string& name, const Windows& w, const Recognizer& recognizer, const torch::Tensor& reference,
                  const Skeleton& skeleton) {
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
                                       const RoleClassifier* classifier, const RawDataset& test, const RawDataset* train,
                                       const Skeleton& skeleton, const RoleEvalOptions& options, const std::string& device) {
  check_role_request(options.roles, classifier != nullptr, false, read_run_config(model_dir), true);
  if (static_cast<int>(test.classes.size()) != recognizer.num_classes())
    fail(test.path, "has " + std::to_string(test.classes.size()) + " classes, the recognizer " + std::to_string(recognizer.num_classes()));
  const auto [model, engine] = load_role_run(model_dir, device);
  const bool arflow = engine != nullptr;
  const int64_t n = options.samples > 0 ? std::min<int64_t>(options.samples, test.sequences.size()) : test.sequences.size();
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
        reverse = hold_roles(raw, classifier->hold());  // A reacting -> generate the actor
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
        partner = torch::cat({partner, partner[-1].unsqueeze(0).expand({given.size(0) - partner.size(0), kNumRows, 3})});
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
    for (const auto& seq : train->sequences) train_windows.add(skeleton, seq.motion, segments_of(seq, train->path + "[" + seq.key + "]"));
    reference = recognizer.run(torch::cat(train_windows.pairs)).features;
  }
  const auto real_features = recognizer.run(torch::cat(real.pairs)).features;
  result.windows = real_features.size(0);
  // Diversity and multimodality draw their pairs from torch's global generator: seeded here, the
  // rows depend on the seed alone, not on how many numbers the generation above drew (the
  // baseline's noise), so the Real row is the same in every eval --roles of a test set.
  torch::manual_seed(options.stream.seed);
  result.rows.push_back(score("Real", real, recognizer, reference, skeleton));
  const std::string name = arflow ? (options.roles == "auto" ? "ARFlow, role switching" : "ARFlow, " + options.roles + " only")
                                  : "ReGenNet baseline, forward only";
  result.rows.push_back(score(name, generated, recognizer, real_features, skeleton));
  return result;
}

nlohmann::json to_json(const RoleEvalResult& r) {
  nlohmann::json rows = nlohmann::json::array();
  for (const auto& row : r.rows) {
    nlohmann::json j = {{"name", row.name}, {"accuracy", row.accuracy}, {"diversity", row.diversity},
                        {"multimodality", row.multimodality}, {"if", row.physical.if_percent},
                        {"iv", row.physical.iv_cm3}, {"skate", row.physical.skate_cm},
                        {"jitter", row.physical.jitter_mm},
                        {"boundary_step_m", row.boundary_step_m}, {"other_step_m", row.other_step_m}};
    j["fid"] = row.has_fid ? nlohmann::json(row.fid) : nlohmann::json(nullptr);
    rows.push_back(j);
  }
  nlohmann::json j = {{"sequences", r.sequences}, {"windows", r.windows}, {"segment_frames", r.segment_frames},
                      {"model", r.model}, {"roles", r.roles}, {"rows", rows}};
  if (r.role_accuracy >= 0) j["role_accuracy"] = {{"raw", r.raw_role_accuracy}, {"held", r.role_accuracy}};
  return j;
}

}  // namespace arflow
