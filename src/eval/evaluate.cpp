#include "arflow/evaluate.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <functional>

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

EvalResult evaluate_generation(const PartnerModel& model, const RawDataset& test, const RawDataset& train,
                               const Skeleton& skeleton, const EvalOptions& o) {
  if (model.config().model.num_classes > 0)
    fail("eval", "label-conditioned models are not evaluated yet (the evaluation issue)");
  torch::manual_seed(o.seed);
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
  // The trivial baselines (mirrored_partner, mean_partner), seen as the model is.
  auto baseline_joints = [&](const PartnerModel& baseline) {
    auto known = test_pairs.narrow(-1, 0, 3).contiguous();
    return canonical_joints(skeleton, torch::cat({known, generate_partners(baseline, known, o.generate)}, -1));
  };
  auto mirror = baseline_joints(*mirrored_partner(model.config(), train_pairs));
  auto mean = baseline_joints(*mean_partner(model.config(), train_pairs));
  auto ref = reaction_descriptor(train_joints);
  // The rows of the test pairs whose class touches (hand contact is scored on them).
  std::vector<int64_t> touching;
  const auto contact = contact_classes(test.classes);
  for (int64_t i = 0; i < N; ++i) {
    const int label = test.sequences[i].label;
    if (label >= 0 && label < int(contact.size()) && contact[label]) touching.push_back(i);
  }
  const auto touching_rows = torch::tensor(touching, torch::kLong);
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
    EvalRow out{name, reactor_mpjpe(joints, truth), frechet_distance(descriptor, ref), diversity(descriptor),
                physical_metrics(joints)};
    if (!touching.empty())
      out.contact_share = hand_contact(joints.index_select(0, touching_rows)).to(torch::kFloat64).mean().item<double>();
    return out;
  };
  r.generate_seconds = seconds;
  r.guidance = describe(o.generate.guidance);
  r.rows = {row("real (test " + who + ")", truth), row(model.describe(), generated),
            row("baseline: mirrored known person", mirror), row("baseline: mean partner", mean)};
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
         {"contact_share", std::isnan(row.contact_share) ? nlohmann::json() : nlohmann::json(row.contact_share)}});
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

struct RepeatMetrics {
  double fid = 0, accuracy = 0, diversity = 0, multimodality = 0;
  PhysicalMetrics physical;
};

RepeatMetrics recognition_metrics(const Recognition& r, const torch::Tensor& labels, int64_t classes) {
  RepeatMetrics m;
  m.accuracy = recognition_accuracy(r.logits, labels);
  m.diversity = diversity(r.features);
  m.multimodality = multimodality(r.features, labels, classes);
  return m;
}

RecognitionRow summarise(const std::string& name, const std::vector<RepeatMetrics>& repeats, bool has_fid) {
  auto over = [&](auto field) {
    std::vector<double> values;
    for (const auto& r : repeats) values.push_back(field(r));
    return interval_of(values);
  };
  RecognitionRow row;
  row.name = name;
  row.has_fid = has_fid;
  row.fid = over([](const RepeatMetrics& r) { return r.fid; });
  row.accuracy = over([](const RepeatMetrics& r) { return r.accuracy; });
  row.diversity = over([](const RepeatMetrics& r) { return r.diversity; });
  row.multimodality = over([](const RepeatMetrics& r) { return r.multimodality; });
  row.if_percent = over([](const RepeatMetrics& r) { return r.physical.if_percent; });
  row.iv_cm3 = over([](const RepeatMetrics& r) { return r.physical.iv_cm3; });
  row.skate_cm = over([](const RepeatMetrics& r) { return r.physical.skate_cm; });
  row.jitter_mm = over([](const RepeatMetrics& r) { return r.physical.jitter_mm; });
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

// One repeat's metrics of generated pairs [N,T,56,6] against the real pairs' recognizer features
// [N,W] (FID), with the recognizer's features of the generated pairs [N,W].
struct ScoredRepeat {
  RepeatMetrics metrics;
  torch::Tensor features;
};
// physical_metrics of pairs [N,T,56,6] (file layout, actor channels first), seen from the known
// person (with reverse the reactor; skate is then the generated actor's).
PhysicalMetrics physics_of_pairs(const Skeleton& skeleton, const torch::Tensor& pairs, bool reverse) {
  return physical_metrics(canonical_joints(skeleton, reverse ? swap_persons(pairs) : pairs));
}

// The recognition metrics of the recognizer's output on generated pairs (features [N,W], logits
// [N,C]) against the real pairs' features [N,W].
RepeatMetrics recognised_metrics(const Recognition& recognised, const torch::Tensor& real_features,
                                 const torch::Tensor& labels, int64_t classes) {
  RepeatMetrics g = recognition_metrics(recognised, labels, classes);
  g.fid = frechet_distance(real_features, recognised.features);
  return g;
}

ScoredRepeat score_generated(const Recognizer& recognizer, const torch::Tensor& generated_pairs,
                             const torch::Tensor& real_features, const torch::Tensor& labels, const Skeleton& skeleton,
                             bool reverse) {
  auto recognised = recognizer.run(generated_pairs);
  RepeatMetrics g = recognised_metrics(recognised, real_features, labels, recognizer.num_classes());
  g.physical = physics_of_pairs(skeleton, generated_pairs, reverse);
  return {g, recognised.features};
}

// A trivial baseline's partner is a function of the known person alone, so its pairs, their
// recognizer output and their physical metrics are computed once, on every test clip; a repeat
// draws its rows (the physics, as the Real row's, stays that of the test clips).
struct FixedRow {
  Recognition recognised;  // features [n,W], logits [n,C]
  PhysicalMetrics physical;
};
FixedRow score_fixed(const PartnerModel& baseline, const Recognizer& recognizer, const torch::Tensor& pairs,
                     const GenerateOptions& generate, int64_t batch, const Skeleton& skeleton) {
  auto generated = generate_pairs(baseline, pairs, {}, generate, batch, [](int64_t) {});
  return {recognizer.run(generated), physics_of_pairs(skeleton, generated, generate.reverse)};
}

// features_dir's real.npy, generated.npy [R,N,W] and labels.npy [R,N] (RecognitionEvalOptions).
void write_recognition_features(const std::string& dir, const std::vector<torch::Tensor>& real,
                                const std::vector<torch::Tensor>& generated, const std::vector<torch::Tensor>& labels) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) fail(dir, "cannot create the folder (" + ec.message() + ")");
  write_npy(dir + "/real.npy", torch::stack(real).contiguous());
  write_npy(dir + "/generated.npy", torch::stack(generated).contiguous());
  write_npy(dir + "/labels.npy", torch::stack(labels).contiguous());
}

// The result's description of the run (everything but the rows and the timing).
RecognitionEvalResult describe_recognition_run(const PartnerModel& model, const Recognizer& recognizer,
                                               const RecognitionEvalOptions& o, int64_t frames,
                                               int64_t test_sequences) {
  RecognitionEvalResult result;
  result.samples = o.samples;
  result.frames = frames;
  result.test_sequences = test_sequences;
  result.repeats = o.repeats;
  result.steps = o.generate.steps;
  result.reverse = o.generate.reverse;
  result.model = model.describe();
  result.model_step = model.step();
  result.guidance = describe(o.generate.guidance);
  result.recognizer =
      "stgcn " + recognizer.config().name + " (width " + std::to_string(recognizer.config().model.d_model) + ")";
  result.recognizer_step = recognizer.step();
  return result;
}

}  // namespace

RecognitionEvalResult evaluate_recognition(const PartnerModel& model, const Recognizer& recognizer,
                                           const RawDataset& test, const RawDataset* train, const Skeleton& skeleton,
                                           const RecognitionEvalOptions& o) {
  const int64_t T = check_recognition_inputs(model, recognizer, test), classes = recognizer.num_classes();
  const bool reverse = o.generate.reverse, conditioned = model.config().model.num_classes > 0;
  const int64_t n = test.sequences.size(), N = o.samples;
  auto pairs = first_pairs(test, n, T);  // [n,T,56,6] actor channels first
  auto labels = labels_of(test);
  auto real = recognizer.run(pairs);
  Recognition train_real;
  if (train) train_real = recognizer.run(first_pairs(*train, train->sequences.size(), T));
  // The real pairs' physical metrics, seen from the known person (skate: of the other one).
  const auto real_physical = physics_of_pairs(skeleton, pairs, reverse);

  // The model, then (with a training set) the two baselines, each on the same drawn clips.
  std::vector<std::unique_ptr<PartnerModel>> baselines;
  if (train) {
    auto train_pairs = first_pairs(*train, train->sequences.size(), T, reverse);  // known person first
    baselines.push_back(mirrored_partner(model.config(), train_pairs));
    baselines.push_back(mean_partner(model.config(), train_pairs));
  }
  std::vector<FixedRow> fixed;  // the baselines', on every test clip
  for (const auto& b : baselines) fixed.push_back(score_fixed(*b, recognizer, pairs, o.generate, o.batch, skeleton));

  std::vector<RepeatMetrics> real_rows;
  std::vector<std::vector<RepeatMetrics>> generated_rows(1 + baselines.size());
  std::vector<torch::Tensor> real_features, generated_features, drawn_labels;
  double seconds = 0;
  Progress progress("eval", o.repeats * N);
  for (int r = 0; r < o.repeats; ++r) {
    torch::manual_seed(o.seed + r);
    auto index = draw_indices(n, N);
    auto chosen = pairs.index_select(0, index), chosen_labels = labels.index_select(0, index);
    // The Real row first: its random draws (diversity's pairs, the train set's FID sample) then
    // depend on the seed alone, not on how many numbers the generation below drew.
    const Recognition real_r{real.features.index_select(0, index), real.logits.index_select(0, index)};
    RepeatMetrics t = recognition_metrics(real_r, chosen_labels, classes);
    if (train) {
      auto drawn = draw_indices(train_real.features.size(0), N);
      t.fid = frechet_distance(real_r.features, train_real.features.index_select(0, drawn));
    }
    t.physical = real_physical;
    real_rows.push_back(t);
    const auto started = std::chrono::steady_clock::now();
    auto generated_pairs = generate_pairs(model, chosen, conditioned ? chosen_labels : torch::Tensor(), o.generate,
                                          o.batch, [&](int64_t done) { progress.update(r * N + done); });
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    auto scored = score_generated(recognizer, generated_pairs, real_r.features, chosen_labels, skeleton, reverse);
    generated_rows[0].push_back(scored.metrics);
    generated_features.push_back(scored.features);
    for (size_t b = 0; b < fixed.size(); ++b) {
      const Recognition drawn{fixed[b].recognised.features.index_select(0, index),
                              fixed[b].recognised.logits.index_select(0, index)};
      RepeatMetrics g = recognised_metrics(drawn, real_r.features, chosen_labels, classes);
      g.physical = fixed[b].physical;
      generated_rows[1 + b].push_back(g);
    }
    real_features.push_back(real_r.features);
    drawn_labels.push_back(chosen_labels);
  }
  progress.finish();
  if (!o.features_dir.empty())
    write_recognition_features(o.features_dir, real_features, generated_features, drawn_labels);
  RecognitionEvalResult result = describe_recognition_run(model, recognizer, o, T, n);
  result.ms_per_frame = 1e3 * seconds / std::max(1, o.repeats) / double(N * T);
  result.rows = {summarise("Real", real_rows, train != nullptr)};
  result.rows.push_back(summarise(model.describe(), generated_rows[0], true));
  for (size_t b = 0; b < baselines.size(); ++b)
    result.rows.push_back(summarise(baselines[b]->describe(), generated_rows[1 + b], true));
  return result;
}

nlohmann::json to_json(const RecognitionEvalResult& r) {
  auto interval = [](const Interval& i) {
    return nlohmann::json{{"mean", i.mean}, {"ci95", i.ci95}, {"regennet_pm", i.regennet_pm}};
  };
  nlohmann::json rows = nlohmann::json::array();
  for (const auto& row : r.rows)
    rows.push_back({{"name", row.name},
                    {"fid", row.has_fid ? interval(row.fid) : nlohmann::json()},
                    {"accuracy", interval(row.accuracy)},
                    {"diversity", interval(row.diversity)},
                    {"multimodality", interval(row.multimodality)},
                    {"if", interval(row.if_percent)},
                    {"iv", interval(row.iv_cm3)},
                    {"skate", interval(row.skate_cm)},
                    {"jitter", interval(row.jitter_mm)}});
  return {{"samples", r.samples},
          {"repeats", r.repeats},
          {"frames", r.frames},
          {"test_sequences", r.test_sequences},
          {"steps", r.steps},
          {"direction", r.reverse ? "reverse" : "forward"},
          {"guidance", r.guidance},
          {"model", r.model},
          {"model_step", r.model_step},
          {"recognizer", r.recognizer},
          {"recognizer_step", r.recognizer_step},
          {"ms_per_frame", r.ms_per_frame},
          {"units", {{"if", "% of frames"}, {"iv", "cm^3 per frame"}, {"skate", "cm"}, {"jitter", "mm/frame^2"}}},
          {"rows", rows}};
}

}  // namespace arflow
