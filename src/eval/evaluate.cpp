#include "arflow/evaluate.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <functional>

#include <ATen/CPUGeneratorImpl.h>

#include "arflow/errors.h"
#include "arflow/metrics.h"
#include "arflow/npy.h"
#include "progress.h"

namespace arflow {

torch::Tensor first_pairs(const RawDataset& d, int64_t n, int64_t T, bool swap) {
  std::vector<torch::Tensor> out;
  for (int64_t i = 0; i < std::min<int64_t>(n, d.sequences.size()); ++i) {
    auto m = d.sequences[i].motion;
    if (m.size(0) >= T)
      m = m.narrow(0, 0, T);
    else
      m = torch::cat({m, m.narrow(0, m.size(0) - 1, 1).expand({T - m.size(0), kNumRows, 6})});
    if (swap) m = torch::cat({m.narrow(-1, 3, 3), m.narrow(-1, 0, 3)}, -1);
    out.push_back(m);
  }
  return torch::stack(out);
}

namespace {

// A partner model that reads nothing but the known person: the trivial baselines. rule: known
// features [B,T,56,6] in their clip frame -> the partner's [B,T,56,6], in the same frame.
class TrivialPartner : public PartnerModel {
 public:
  using Rule = std::function<torch::Tensor(const torch::Tensor&)>;
  TrivialPartner(const Config& config, std::string name, Rule rule)
      : config_(config), name_(std::move(name)), rule_(std::move(rule)) {
    config_.model.num_classes = 0;
  }
  const Config& config() const override { return config_; }
  int64_t step() const override { return 0; }
  torch::Tensor generate(const torch::Tensor& known, const torch::Tensor&, const GenerateOptions&) const override {
    const int64_t B = known.size(0), T = known.size(1);
    return rule_(known.reshape({B, T, kNumRows, 6})).reshape({B, T, kFeatureDim});
  }
  std::string describe() const override { return name_; }

 private:
  Config config_;
  std::string name_;
  Rule rule_;
};

// The partners of training pairs [N,T,56,6], in their known person's clip frame: [N,T,56,6].
torch::Tensor partner_features(const torch::Tensor& train_pairs) { return pair_to_features(train_pairs).reactor; }

}  // namespace

std::unique_ptr<PartnerModel> mirrored_partner(const Config& config, const torch::Tensor& train_pairs) {
  auto start =
      partner_features(train_pairs).select(1, 0).select(1, kNumRows - 1).mean(0);  // [6] mean root row, frame 0
  // The frame (o_x, 0, o_z, pi): the known person turned by pi about the vertical, then moved there.
  auto turn = torch::stack({start[0], torch::zeros({}), start[2], torch::full({}, M_PI)}).to(torch::kFloat32);
  return std::make_unique<TrivialPartner>(
      config, "baseline: mirrored known person", [turn](const torch::Tensor& known) {
        return features_from_clip_frame(known, turn.to(known.dtype()).expand({known.size(0), kClipFrameDim}));
      });
}

std::unique_ptr<PartnerModel> mean_partner(const Config& config, const torch::Tensor& train_pairs) {
  auto mean = partner_features(train_pairs).mean(0);  // [T,56,6]
  return std::make_unique<TrivialPartner>(config, "baseline: mean partner", [mean](const torch::Tensor& known) {
    const int64_t B = known.size(0), T = known.size(1), have = mean.size(0);
    auto m = T <= have ? mean.narrow(0, 0, T)
                       : torch::cat({mean, mean.narrow(0, have - 1, 1).expand({T - have, kNumRows, 6})});
    return m.to(known.dtype()).unsqueeze(0).expand({B, T, kNumRows, 6});
  });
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

namespace {

// Rows `rows` ([M] int64, repeats allowed) of x [N,...]; undefined rows: all of x.
torch::Tensor rows_of(const torch::Tensor& x, const torch::Tensor& rows) {
  return rows.defined() ? x.index_select(0, rows) : x;
}

// Per-sequence values of one row of evaluate_generation: what its metrics are means or ratios of.
struct JointRows {
  torch::Tensor errors;      // [N] reactor_errors against the truth
  torch::Tensor descriptor;  // [N,288] reaction_descriptor
  torch::Tensor contact;     // [N] bool hand_contact
  PhysicalSums physical;
};

JointRows joint_rows(const torch::Tensor& joints, const torch::Tensor& truth) {
  return {reactor_errors(joints, truth), reaction_descriptor(joints), hand_contact(joints), physical_sums(joints)};
}

// The row's metrics on sequences `rows` ([M] int64, repeats allowed; undefined: all) against the
// reference descriptors `ref`; touching [N] bool marks the contact classes' sequences. With spread
// also the diversity (its own seeded pairs, metrics.h; the half-samples skip it).
EvalRow measure_rows(const std::string& name, const JointRows& d, const torch::Tensor& rows, const torch::Tensor& ref,
                     const torch::Tensor& touching, bool spread) {
  auto pick = [&](const torch::Tensor& x) { return rows_of(x, rows); };
  const auto descriptor = pick(d.descriptor), touches = pick(touching);
  EvalRow out;
  out.name = name;
  out.mpjpe_m = pick(d.errors).mean().item<double>();
  out.frechet = frechet_distance(descriptor, ref);
  out.diversity = spread ? diversity(descriptor) : 0.0;
  out.physical = physical_metrics(d.physical, rows);
  const auto touching_count = touches.sum().item<int64_t>();
  if (touching_count > 0) out.contact_share = (pick(d.contact) & touches).sum().item<double>() / double(touching_count);
  return out;
}

// The metrics of a row that the half-samples bound, by their JSON keys.
const std::vector<std::pair<std::string, double (*)(const EvalRow&)>>& bounded_fields() {
  static const std::vector<std::pair<std::string, double (*)(const EvalRow&)>> fields = {
      {"mpjpe_m", [](const EvalRow& r) { return r.mpjpe_m; }},
      {"frechet", [](const EvalRow& r) { return r.frechet; }},
      {"if_percent", [](const EvalRow& r) { return r.physical.if_percent; }},
      {"iv_cm3", [](const EvalRow& r) { return r.physical.iv_cm3; }},
      {"skate_cm", [](const EvalRow& r) { return r.physical.skate_cm; }},
      {"jitter_mm", [](const EvalRow& r) { return r.physical.jitter_mm; }},
      {"contact_share", [](const EvalRow& r) { return r.contact_share; }}};
  return fields;
}

}  // namespace

EvalResult evaluate_generation(const PartnerModel& model, const RawDataset& test, const RawDataset& train,
                               const Skeleton& skeleton, const EvalOptions& o) {
  if (model.config().model.num_classes > 0)
    fail("eval", "label-conditioned models are not evaluated yet (the evaluation issue)");
  torch::manual_seed(o.seed);
  const int64_t T = model.config().train.clip_frames;
  const bool reverse = o.generate.reverse;
  auto test_pairs = first_pairs(test, o.samples, T, reverse);
  auto train_pairs = first_pairs(train, o.reference, T, reverse);
  const RawDataset& reference_set = o.reference_set ? *o.reference_set : train;
  auto reference_pairs = o.reference_set ? first_pairs(reference_set, o.reference, T, reverse) : train_pairs;
  const int64_t N = test_pairs.size(0);
  auto truth = canonical_joints(skeleton, test_pairs);
  const auto started = std::chrono::steady_clock::now();
  auto generated_pairs = generate_all(model, test_pairs, o);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  auto generated = canonical_joints(skeleton, generated_pairs);
  // The trivial baselines (mirrored_partner, mean_partner), seen as the model is (not smoothed).
  auto baseline_joints = [&](const PartnerModel& baseline) {
    auto known = test_pairs.narrow(-1, 0, 3).contiguous();
    return canonical_joints(skeleton,
                            torch::cat({known, generate_partners(baseline, known, unprocessed(o.generate))}, -1));
  };
  auto mirror = baseline_joints(*mirrored_partner(model.config(), train_pairs));
  auto mean = baseline_joints(*mean_partner(model.config(), train_pairs));
  auto ref = reaction_descriptor(canonical_joints(skeleton, reference_pairs));
  // The test pairs whose class touches (hand contact is scored on them).
  auto touching = torch::zeros({N}, torch::kBool);
  const auto contact = contact_classes(test.classes);
  for (int64_t i = 0; i < N; ++i) {
    const int label = test.sequences[i].label;
    if (label >= 0 && label < int(contact.size()) && contact[label]) touching[i] = true;
  }
  EvalResult r;
  r.sequences = N;
  r.frames = T;
  r.steps = o.generate.steps;
  r.reverse = reverse;
  r.model = model.describe();
  r.model_step = model.step();
  r.generate_seconds = seconds;
  r.guidance = describe_sampling(o.generate);
  r.reference = reference_set.path;
  r.test = test.path;
  r.halves = N >= 4 ? o.halves : 0;  // a half of fewer than 2 persons has no covariance
  const std::string who = reverse ? "actions" : "reactions";
  const std::vector<std::pair<std::string, JointRows>> rows = {
      {"real (test " + who + ")", joint_rows(truth, truth)},
      {model.describe(), joint_rows(generated, truth)},
      {"baseline: mirrored known person", joint_rows(mirror, truth)},
      {"baseline: mean partner", joint_rows(mean, truth)}};
  for (const auto& [name, d] : rows) r.rows.push_back(measure_rows(name, d, {}, ref, touching, true));
  // Half-samples of the test persons (one row each), for the bounds (half_of_persons).
  std::vector<std::vector<EvalRow>> resampled(rows.size());
  auto generator = at::make_generator<at::CPUGeneratorImpl>(o.seed + 0x5eed);
  const auto person_of_row = torch::arange(N, torch::kLong);
  for (int b = 0; b < r.halves; ++b) {
    check_interrupted();
    const auto resample = half_of_persons(person_of_row, N, generator);
    for (size_t k = 0; k < rows.size(); ++k)
      resampled[k].push_back(measure_rows(rows[k].first, rows[k].second, resample, ref, touching, false));
  }
  for (size_t k = 0; k < rows.size() && r.halves > 0; ++k)
    for (const auto& [key, field] : bounded_fields()) {
      std::vector<double> statistics;
      for (const auto& row : resampled[k]) statistics.push_back(field(row));
      percentile_bounds(statistics, field(r.rows[k]), r.rows[k].persons95[key]);
    }
  if (o.per_actor >= 2) {  // per_actor partners of every known person, side by side
    const int64_t K = o.per_actor;
    auto asked = generate_all(model, test_pairs.repeat_interleave(K, 0), o);    // [N*K,T,56,6]
    auto descriptors = reaction_descriptor(canonical_joints(skeleton, asked));  // [N*K,288]
    r.per_actor = o.per_actor;
    r.per_actor_diversity = per_actor_diversity(descriptors.reshape({N, K, descriptors.size(1)}));
  }
  return r;
}

nlohmann::json to_json(const EvalResult& r) {
  auto persons95 = [](const EvalRow& row) {  // {key: [lo, hi]} of the half-samples, null where undefined
    nlohmann::json j = nlohmann::json::object();
    for (const auto& [key, bounds] : row.persons95)
      j[key] = std::isnan(bounds.lo) ? nlohmann::json() : nlohmann::json::array({bounds.lo, bounds.hi});
    return j;
  };
  auto halves = [](const EvalRow& row) {  // {key: the statistic on each half}
    nlohmann::json j = nlohmann::json::object();
    for (const auto& [key, bounds] : row.persons95) j[key] = bounds.halves;
    return j;
  };
  nlohmann::json rows = nlohmann::json::array();
  for (const auto& row : r.rows)
    rows.push_back(
        {{"name", row.name},
         {"mpjpe_m", row.mpjpe_m},
         {"frechet", row.frechet},
         {"diversity", row.diversity},
         {"if_percent", row.physical.if_percent},
         {"iv_cm3", row.physical.iv_cm3},
         {"skate_cm", row.physical.skate_cm},
         {"jitter_mm", row.physical.jitter_mm},
         {"contact_share", std::isnan(row.contact_share) ? nlohmann::json() : nlohmann::json(row.contact_share)},
         {"persons95", persons95(row)},
         {"halves", halves(row)}});
  return {
      {"sequences", r.sequences},
      {"frames", r.frames},
      {"steps", r.steps},
      {"guidance", r.guidance},
      {"generate_seconds", r.generate_seconds},
      {"ms_per_step_per_sequence", 1e3 * r.generate_seconds / std::max(1, r.steps) / std::max<int64_t>(1, r.sequences)},
      {"direction", r.reverse ? "reverse" : "forward"},
      {"model", r.model},
      {"model_step", r.model_step},
      {"test", r.test},
      {"reference", r.reference},
      {"halves", r.halves},
      {"per_actor", r.per_actor},
      {"per_actor_diversity",
       std::isnan(r.per_actor_diversity) ? nlohmann::json() : nlohmann::json(r.per_actor_diversity)},
      {"rows", rows}};
}

}  // namespace arflow

// ---------------------------------------------------------------- the paper's protocol

namespace arflow {

namespace {

// `count` indices into n: concatenated random permutations (each index at most once per n drawn).
torch::Tensor draw_indices(int64_t n, int64_t count) {
  std::vector<torch::Tensor> parts;
  for (int64_t have = 0; have < count; have += n) parts.push_back(torch::randperm(n, torch::kLong));
  return torch::cat(parts).narrow(0, 0, count);
}

torch::Tensor labels_of(const RawDataset& d) {
  std::vector<int64_t> labels;
  for (const auto& s : d.sequences) labels.push_back(s.label);
  return torch::tensor(labels, torch::kLong);
}

// Swaps the persons of pairs [N,T,56,6] (the reactor's channels first).
torch::Tensor swap_persons(const torch::Tensor& pairs) {
  return torch::cat({pairs.narrow(-1, 3, 3), pairs.narrow(-1, 0, 3)}, -1);
}

// One row's metrics on one repeat's pairs (or on a half-sample of them).
struct RepeatMetrics {
  double fid = std::nan(""), fid_paired = std::nan(""), accuracy = 0, accuracy_alone = std::nan("");
  double diversity = 0, multimodality = 0;
  PhysicalMetrics physical;
};

// One row's pairs in one repeat, row-aligned with the repeat's drawn test sequences.
struct DrawnRows {
  Recognition recognised;      // features [N,W], logits [N,C]
  torch::Tensor alone_logits;  // [N,C]: the alone recognizer's; undefined without one
  PhysicalSums physical;       // [N] each
};

// What every row of a repeat is measured against.
struct RepeatTruth {
  torch::Tensor labels;         // [N] int64, the drawn test sequences' classes
  torch::Tensor real_features;  // [N,W]: the drawn real pairs' (ReGenNet's FID, fid_paired)
  torch::Tensor reference;      // [M,W]: the reference set's (the FID every row shares); undefined: none
  int64_t classes = 0;
};

// The metrics of rows `rows` ([M] int64, repeats allowed; undefined: all) of `d`. The FID against
// the reference, the paired FID (paired: false for the Real row, which is the truth it would be
// compared with), both accuracies and the physical metrics; with spread also diversity and
// multimodality, whose random pairs come from their own seeded generator (the half-samples skip them).
RepeatMetrics score_rows(const DrawnRows& d, const torch::Tensor& rows, const RepeatTruth& truth, bool paired,
                         bool spread) {
  auto pick = [&](const torch::Tensor& x) { return rows_of(x, rows); };
  const auto features = pick(d.recognised.features), labels = pick(truth.labels);
  RepeatMetrics m;
  if (truth.reference.defined()) m.fid = frechet_distance(truth.reference, features);
  if (paired) m.fid_paired = frechet_distance(pick(truth.real_features), features);
  m.accuracy = recognition_accuracy(pick(d.recognised.logits), labels);
  if (d.alone_logits.defined()) m.accuracy_alone = recognition_accuracy(pick(d.alone_logits), labels);
  if (spread) {
    m.diversity = diversity(features);
    m.multimodality = multimodality(features, labels, truth.classes);
  }
  m.physical = physical_metrics(d.physical, rows);
  return m;
}

// The fields of a row, by name, as summarise and the half-samples read them.
using Field = std::function<double(const RepeatMetrics&)>;
const std::vector<std::pair<Interval RecognitionRow::*, Field>>& row_fields() {
  static const std::vector<std::pair<Interval RecognitionRow::*, Field>> fields = {
      {&RecognitionRow::fid, [](const RepeatMetrics& m) { return m.fid; }},
      {&RecognitionRow::fid_paired, [](const RepeatMetrics& m) { return m.fid_paired; }},
      {&RecognitionRow::accuracy, [](const RepeatMetrics& m) { return m.accuracy; }},
      {&RecognitionRow::accuracy_alone, [](const RepeatMetrics& m) { return m.accuracy_alone; }},
      {&RecognitionRow::diversity, [](const RepeatMetrics& m) { return m.diversity; }},
      {&RecognitionRow::multimodality, [](const RepeatMetrics& m) { return m.multimodality; }},
      {&RecognitionRow::if_percent, [](const RepeatMetrics& m) { return m.physical.if_percent; }},
      {&RecognitionRow::iv_cm3, [](const RepeatMetrics& m) { return m.physical.iv_cm3; }},
      {&RecognitionRow::skate_cm, [](const RepeatMetrics& m) { return m.physical.skate_cm; }},
      {&RecognitionRow::jitter_mm, [](const RepeatMetrics& m) { return m.physical.jitter_mm; }}};
  return fields;
}

// The row: each field's mean and ± over the repeats, and the bounds of its half-samples (resampled
// metrics; empty: none drawn).
RecognitionRow summarise(const std::string& name, const std::vector<RepeatMetrics>& repeats,
                         const std::vector<RepeatMetrics>& resampled) {
  RecognitionRow row;
  row.name = name;
  for (const auto& [member, field] : row_fields()) {
    std::vector<double> values, statistics;
    for (const auto& r : repeats) values.push_back(field(r));
    for (const auto& r : resampled) statistics.push_back(field(r));
    Interval& interval = row.*member;
    interval = interval_of(values);
    percentile_bounds(statistics, interval.mean, interval);
  }
  row.has_fid = !std::isnan(row.fid.mean);
  row.has_fid_paired = !std::isnan(row.fid_paired.mean);
  row.has_accuracy_alone = !std::isnan(row.accuracy_alone.mean);
  return row;
}

// The recognizer fits the test set (its classes) and the model (its clip length T <= max_frames):
// returns T. UserError naming the field otherwise.
int64_t check_recognition_inputs(const PartnerModel& model, const Recognizer& recognizer, const RawDataset& test) {
  const int64_t classes = recognizer.num_classes();
  if (static_cast<int64_t>(test.classes.size()) != classes)
    fail_field("recognizer", "was trained on " + std::to_string(classes) + " classes, " + test.path + " has " +
                                 std::to_string(test.classes.size()));
  if (test.sequences.size() < 2) fail(test.path, "needs at least 2 test sequences");
  const int64_t T = recognizer.clip_frames();
  if (T > model.config().model.max_frames)
    fail_field("recognizer", "its clips of " + std::to_string(T) + " frames are longer than the model's max_frames (" +
                                 std::to_string(model.config().model.max_frames) + ")");
  return T;
}

// The generated pairs [N,T,56,6] (file layout, actor channels first) of the known persons of
// `pairs` [N,T,56,6] (the actor's channels, or with generate.reverse the reactor's), `batch` at a
// time; labels [N] are given to a label-conditioned model (undefined: none). after_batch(done)
// after each batch.
torch::Tensor generate_pairs(const PartnerModel& generator, const torch::Tensor& pairs, const torch::Tensor& labels,
                             const GenerateOptions& generate, int64_t batch,
                             const std::function<void(int64_t)>& after_batch) {
  const int64_t N = pairs.size(0);
  const bool reverse = generate.reverse;
  std::vector<torch::Tensor> generated;
  for (int64_t first = 0; first < N; first += batch) {
    check_interrupted();
    const int64_t b = std::min(batch, N - first);
    auto known = pairs.narrow(0, first, b).narrow(-1, reverse ? 3 : 0, 3).contiguous();  // [b,T,56,3]
    auto partner =
        generate_partners(generator, known, generate, labels.defined() ? labels.narrow(0, first, b) : torch::Tensor());
    generated.push_back(reverse ? torch::cat({partner, known}, -1) : torch::cat({known, partner}, -1));
    after_batch(first + b);
  }
  return torch::cat(generated);
}

// physical_sums of pairs [N,T,56,6] (file layout, actor channels first), seen from the known
// person (with reverse the reactor; skate and jitter are then the generated actor's).
PhysicalSums physics_of_pairs(const Skeleton& skeleton, const torch::Tensor& pairs, bool reverse) {
  return physical_sums(canonical_joints(skeleton, reverse ? swap_persons(pairs) : pairs));
}

// The recognizers of the protocol: the pair one (FID, Acc, Div, MModality) and, when given, the
// one that sees the generated person alone (Acc alone).
struct Recognizers {
  const Recognizer& pair;
  const Recognizer* alone;
};

// A row's pairs [N,T,56,6] (file layout) recognised and measured.
DrawnRows recognise_rows(const Recognizers& recognizers, const torch::Tensor& pairs, const Skeleton& skeleton,
                         bool reverse) {
  DrawnRows d;
  d.recognised = recognizers.pair.run(pairs);
  if (recognizers.alone) d.alone_logits = recognizers.alone->run(pairs).logits;
  d.physical = physics_of_pairs(skeleton, pairs, reverse);
  return d;
}

// Rows `index` [N] of rows computed on every test clip (the Real row's, a baseline's).
DrawnRows select_rows(const DrawnRows& all, const torch::Tensor& index) {
  auto pick = [&](const torch::Tensor& x) { return x.defined() ? x.index_select(0, index) : x; };
  const auto& p = all.physical;
  return {{pick(all.recognised.features), pick(all.recognised.logits)},
          pick(all.alone_logits),
          {pick(p.volume_m3), pick(p.intersecting), pick(p.slide_m), pick(p.contacts), pick(p.acceleration_m),
           pick(p.accelerations), p.frames_each}};
}

// features_dir's real.npy, generated.npy [R,N,W], labels.npy [R,N] and, with a reference set,
// reference.npy [M,W] (RecognitionEvalOptions).
void write_recognition_features(const std::string& dir, const std::vector<torch::Tensor>& real,
                                const std::vector<torch::Tensor>& generated, const std::vector<torch::Tensor>& labels,
                                const torch::Tensor& reference) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) fail(dir, "cannot create the folder (" + ec.message() + ")");
  write_npy(dir + "/real.npy", torch::stack(real).contiguous());
  write_npy(dir + "/generated.npy", torch::stack(generated).contiguous());
  write_npy(dir + "/labels.npy", torch::stack(labels).contiguous());
  if (reference.defined()) write_npy(dir + "/reference.npy", reference.contiguous());
}

// The alone recognizer reads the generated person (the reactor; with reverse the actor), on the
// pair recognizer's classes and clip length. UserError naming the field otherwise.
void check_alone_recognizer(const Recognizer* alone, const Recognizer& pair, bool reverse) {
  if (!alone) return;
  const std::string wanted = reverse ? "actor" : "reactor";
  if (alone->config().model.sees != wanted)
    fail_field("alone_recognizer", "sees '" + alone->config().model.sees + "'; the generated person is the " + wanted +
                                       " (a recognizer that sees the " + wanted + ")");
  if (alone->num_classes() != pair.num_classes() || alone->clip_frames() != pair.clip_frames())
    fail_field("alone_recognizer", "has " + std::to_string(alone->num_classes()) + " classes and " +
                                       std::to_string(alone->clip_frames()) + "-frame clips, the recognizer " +
                                       std::to_string(pair.num_classes()) + " and " +
                                       std::to_string(pair.clip_frames()));
}

// The result's description of the run (everything but the rows and the timing).
RecognitionEvalResult describe_recognition_run(const PartnerModel& model, const Recognizers& recognizers,
                                               const RecognitionEvalOptions& o, int64_t frames,
                                               int64_t test_sequences) {
  RecognitionEvalResult result;
  result.samples = o.samples;
  result.frames = frames;
  result.test_sequences = test_sequences;
  result.repeats = o.repeats;
  result.halves = test_sequences >= 4 ? o.halves : 0;
  result.steps = o.generate.steps;
  result.reverse = o.generate.reverse;
  result.model = model.describe();
  result.model_step = model.step();
  result.guidance = describe_sampling(o.generate);
  auto name = [](const Recognizer& r) {
    return "stgcn " + r.config().name + " (width " + std::to_string(r.config().model.d_model) + ", sees " +
           r.config().model.sees + ", step " + std::to_string(r.step()) + ")";
  };
  result.recognizer = name(recognizers.pair);
  result.recognizer_step = recognizers.pair.step();
  if (recognizers.alone) result.alone_recognizer = name(*recognizers.alone);
  return result;
}

}  // namespace

RecognitionEvalResult evaluate_recognition(const PartnerModel& model, const Recognizer& recognizer,
                                           const RawDataset& test, const RawDataset* train, const Skeleton& skeleton,
                                           const RecognitionEvalOptions& o) {
  const int64_t T = check_recognition_inputs(model, recognizer, test), classes = recognizer.num_classes();
  const bool reverse = o.generate.reverse, conditioned = model.config().model.num_classes > 0;
  check_alone_recognizer(o.alone_recognizer, recognizer, reverse);
  const Recognizers recognizers{recognizer, o.alone_recognizer};
  const int64_t n = test.sequences.size(), N = o.samples;
  auto pairs = first_pairs(test, n, T);  // [n,T,56,6] actor channels first
  auto labels = labels_of(test);
  // The one reference every row's FID is taken against: a real set that shares no person with the
  // test set (docs/evaluation.md, "One reference").
  const RawDataset* reference_set = o.reference ? o.reference : train;
  torch::Tensor reference;  // [M,W]
  if (reference_set)
    reference = recognizer.run(first_pairs(*reference_set, reference_set->sequences.size(), T)).features;

  // Rows that depend on the test clips alone, computed once on every clip: Real, then (with a
  // training set) the two trivial baselines; each repeat draws its rows from them.
  std::vector<std::string> fixed_names = {"Real"};
  std::vector<DrawnRows> fixed = {recognise_rows(recognizers, pairs, skeleton, reverse)};
  if (train) {
    auto train_pairs = first_pairs(*train, train->sequences.size(), T, reverse);  // known person first
    std::unique_ptr<PartnerModel> baselines[] = {mirrored_partner(model.config(), train_pairs),
                                                 mean_partner(model.config(), train_pairs)};
    for (const auto& b : baselines) {
      fixed_names.push_back(b->describe());
      fixed.push_back(recognise_rows(recognizers,
                                     generate_pairs(*b, pairs, {}, unprocessed(o.generate), o.batch, [](int64_t) {}),
                                     skeleton, reverse));
    }
  }
  // Row k of the table: 0 Real, 1 the model, 2.. the baselines (fixed[k - 1]).
  const size_t rows = fixed.size() + 1;
  std::vector<std::vector<DrawnRows>> drawn(rows);
  std::vector<std::vector<RepeatMetrics>> repeats(rows);
  std::vector<RepeatTruth> truths;
  std::vector<torch::Tensor> indices, real_features, generated_features, drawn_labels;
  double seconds = 0;
  Progress progress("eval", o.repeats * N);
  for (int r = 0; r < o.repeats; ++r) {
    torch::manual_seed(o.seed + r);
    auto index = draw_indices(n, N);
    auto chosen = pairs.index_select(0, index), chosen_labels = labels.index_select(0, index);
    const RepeatTruth truth{chosen_labels, fixed[0].recognised.features.index_select(0, index), reference, classes};
    drawn[0].push_back(select_rows(fixed[0], index));
    repeats[0].push_back(score_rows(drawn[0].back(), {}, truth, false, true));
    const auto started = std::chrono::steady_clock::now();
    auto generated_pairs = generate_pairs(model, chosen, conditioned ? chosen_labels : torch::Tensor(), o.generate,
                                          o.batch, [&](int64_t done) { progress.update(r * N + done); });
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    drawn[1].push_back(recognise_rows(recognizers, generated_pairs, skeleton, reverse));
    repeats[1].push_back(score_rows(drawn[1].back(), {}, truth, true, true));
    for (size_t k = 2; k < rows; ++k) {
      drawn[k].push_back(select_rows(fixed[k - 1], index));
      repeats[k].push_back(score_rows(drawn[k].back(), {}, truth, true, true));
    }
    truths.push_back(truth);
    indices.push_back(index);
    real_features.push_back(truth.real_features);
    generated_features.push_back(drawn[1].back().recognised.features);
    drawn_labels.push_back(chosen_labels);
  }
  progress.finish();
  // Half-samples of the test persons: sample b halves the persons of repeat b mod R, so that the
  // bounds cover which persons were drawn as well as the sampler's noise.
  std::vector<std::vector<RepeatMetrics>> resampled(rows);
  auto generator = at::make_generator<at::CPUGeneratorImpl>(o.seed + 0x5eed);
  const int halves = n >= 4 ? o.halves : 0;  // a half of fewer than 2 persons has no covariance
  Progress halving("halves", halves);
  for (int b = 0; b < halves; ++b) {
    check_interrupted();
    const int r = b % o.repeats;
    const auto resample = half_of_persons(indices[r], n, generator);
    for (size_t k = 0; k < rows; ++k)
      resampled[k].push_back(score_rows(drawn[k][r], resample, truths[r], k != 0, false));
    halving.update(b + 1);
  }
  halving.finish();
  if (!o.features_dir.empty())
    write_recognition_features(o.features_dir, real_features, generated_features, drawn_labels, reference);
  RecognitionEvalResult result = describe_recognition_run(model, recognizers, o, T, n);
  result.ms_per_frame = 1e3 * seconds / std::max(1, o.repeats) / double(N * T);
  result.reference = reference_set ? reference_set->path : "";
  result.test = test.path;
  result.reference_sequences = reference.defined() ? reference.size(0) : 0;
  for (size_t k = 0; k < rows; ++k)
    result.rows.push_back(summarise(k == 0   ? "Real"
                                    : k == 1 ? model.describe()
                                             : fixed_names[k - 1],
                                    repeats[k], resampled[k]));
  return result;
}

nlohmann::json to_json(const RecognitionEvalResult& r) {
  auto interval = [](const Interval& i, bool present) {
    if (!present) return nlohmann::json();
    nlohmann::json j{{"mean", i.mean}, {"ci95", i.ci95}, {"regennet_pm", i.regennet_pm}};
    j["persons95"] = std::isnan(i.lo) ? nlohmann::json() : nlohmann::json::array({i.lo, i.hi});
    if (!i.halves.empty()) j["halves"] = i.halves;
    return j;
  };
  nlohmann::json rows = nlohmann::json::array();
  for (const auto& row : r.rows)
    rows.push_back({{"name", row.name},
                    {"fid", interval(row.fid, row.has_fid)},
                    {"fid_paired", interval(row.fid_paired, row.has_fid_paired)},
                    {"accuracy", interval(row.accuracy, true)},
                    {"accuracy_alone", interval(row.accuracy_alone, row.has_accuracy_alone)},
                    {"diversity", interval(row.diversity, true)},
                    {"multimodality", interval(row.multimodality, true)},
                    {"if_percent", interval(row.if_percent, true)},
                    {"iv_cm3", interval(row.iv_cm3, true)},
                    {"skate_cm", interval(row.skate_cm, true)},
                    {"jitter_mm", interval(row.jitter_mm, true)}});
  return {{"samples", r.samples},
          {"repeats", r.repeats},
          {"halves", r.halves},
          {"frames", r.frames},
          {"test", r.test},
          {"test_sequences", r.test_sequences},
          {"reference", r.reference},
          {"reference_sequences", r.reference_sequences},
          {"steps", r.steps},
          {"direction", r.reverse ? "reverse" : "forward"},
          {"guidance", r.guidance},
          {"model", r.model},
          {"model_step", r.model_step},
          {"recognizer", r.recognizer},
          {"recognizer_step", r.recognizer_step},
          {"alone_recognizer", r.alone_recognizer},
          {"ms_per_frame", r.ms_per_frame},
          {"rows", rows}};
}

}  // namespace arflow
