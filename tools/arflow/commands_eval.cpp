// Subcommands of the evaluation: recognizer train, eval.
#include <cmath>
#include <filesystem>
#include <iostream>

#include "arflow/checkpoint.h"
#include "arflow/dataset.h"
#include "arflow/errors.h"
#include "arflow/evaluate.h"
#include "arflow/generate.h"
#include "arflow/metrics.h"
#include "arflow/motion_file.h"
#include "arflow/recognizer.h"
#include "arflow/train.h"
#include "commands.h"
#include "files.h"
#include "flags.h"
#include "role_annotation.h"
#include "role_classifier.h"
#include "role_eval.h"
#include "role_switching.h"
#include "stgcn.h"

namespace arflow::cli {

namespace {

struct RecognizerFlags {
  std::string data, test, out, config, device = "cpu";  // config: empty when not given (paper, or a resumed run's)
  std::string sees;                                     // empty: the config's (pair)
  int64_t steps = 0, batch = 0, save_every = 0, window = 20, hold = 5;
  double lr = 0;
  uint64_t seed = 0;
  bool resume = false, skip_bad = false, roles = false;
  DistributedFlags distributed;
};

// --roles: the role classifier trains on OUT/role_windows.h5, the causal windows of --data's
// role-switching sequences (role_windows), written once (a resume reuses them).
std::string write_role_windows(const RecognizerFlags& f, Config& config) {
  const std::string path = f.out + "/role_windows.h5";
  if (!(f.resume && std::filesystem::exists(path))) {
    std::error_code ec;
    std::filesystem::create_directories(f.out, ec);
    if (ec) fail(f.out, "cannot create the folder (" + ec.message() + ")");
    const int64_t stride = std::max<int64_t>(1, f.window / 2);  // half-overlapping windows
    const auto windows = role_windows(read_dataset(f.data, Flavour::Auto, f.skip_bad), f.window, stride);
    write_dataset(path, role_class_names(), windows);
    std::cerr << "arflow: wrote " << path << " (" << windows.size() << " windows of " << f.window << " frames, every "
              << stride << "th frame of both persons)\n";
  }
  config.model.num_classes = 2;
  config.train.clip_frames = static_cast<int>(f.window);
  return path;
}

// The role classifier's per-frame accuracy on a role-switching split, both persons given in turn.
void print_role_accuracy(const RecognizerFlags& f) {
  const auto classifier = RoleClassifier::load(f.out, f.device);
  const std::string split = f.test.empty() ? f.data : f.test;
  const auto data = read_dataset(split, Flavour::Auto, f.skip_bad);
  RoleAgreement agreement;
  for (const auto& seq : data.sequences) {
    const auto acting = acting_person(seq, split + "[" + seq.key + "]");
    for (int p = 0; p < 2; ++p) {
      const auto truth = (acting != p).to(torch::kLong);  // 0: p acts
      agreement.add(classifier.raw_roles(seq.motion.narrow(-1, 3 * p, 3).contiguous()), truth, classifier.hold());
    }
  }
  std::printf(
      "%s per-frame role accuracy on %s (%zu sequences x 2 persons, %lld-frame causal windows): %.4f raw, "
      "%.4f held for %lld frames\n",
      f.test.empty() ? "training-set" : "held-out", split.c_str(), data.sequences.size(), (long long)f.window,
      agreement.raw_rate(), agreement.held_rate(), (long long)classifier.hold());
}

void run_recognizer_train(const RecognizerFlags& f) {
  TrainOptions o;
  o.distributed = distributed_or_launch(f.distributed);
  if (f.roles && o.distributed.world_size > 1) fail("--roles", "trains in one process (no --nproc)");
  // A resumed run trains on with its own config.json (the --lr, --batch it was started with need not
  // be given again); a --config given there is checked against the run's model.
  o.config = recognizer_preset(f.config.empty() ? "paper" : f.config);
  if (const auto run = config_to_resume(f.out, f.resume, true)) {
    o.config.train = run->train;
    if (f.config.empty()) {
      o.config.name = run->name;
      o.config.model = run->model;
    }
  }
  o.data = f.data;
  if (f.roles)
    o.data = write_role_windows(f, o.config);
  else
    o.config.model.num_classes =
        static_cast<int>(read_dataset_structure(f.data, Flavour::Auto, f.skip_bad).classes.size());
  if (f.steps > 0) o.config.train.steps = static_cast<int>(f.steps);
  if (f.batch > 0) o.config.train.batch = static_cast<int>(f.batch);
  if (f.save_every > 0) o.config.train.save_every = static_cast<int>(f.save_every);
  if (f.lr > 0) o.config.train.lr = f.lr;
  if (!f.sees.empty()) {
    if (f.resume && f.sees != o.config.model.sees)
      fail("--sees", "the run reads '" + o.config.model.sees + "'; a resumed run keeps what it sees");
    if (f.roles && f.sees != "pair") fail("--sees", "the role classifier reads one person's windows already");
    o.config.model.sees = f.sees;
  }
  o.out = f.out;
  o.resume = f.resume;
  o.device = f.device;
  o.seed = f.seed;
  o.skip_bad = f.skip_bad;
  if (!f.test.empty()) require_readable(f.test);  // before training, not after
  const STGCN probe = make_stgcn(o.config.model);
  if (o.distributed.rank == 0)
    std::cerr << "arflow: training the ST-GCN recognizer " << o.config.name << " (" << probe->parameter_count()
              << " parameters, width " << o.config.model.d_model << ", " << o.config.model.num_classes << " classes, "
              << o.config.train.clip_frames << "-frame clips, sees " << o.config.model.sees << ") on " << f.data
              << " for " << o.config.train.steps << " steps -> " << f.out << (f.roles ? " (role classifier)" : "")
              << "\n";
  const bool trained = train(o);
  if (o.distributed.rank != 0) return;  // rank 0 reports the held-out accuracy
  if (trained) std::cerr << "arflow: wrote " << f.out << "/model.pt, log.jsonl, loss.html\n";
  if (f.roles) {
    write_role_classifier_marker(f.out, f.window, f.hold);
    return print_role_accuracy(f);
  }
  const auto recognizer = Recognizer::load(f.out, f.device);
  const std::string split = f.test.empty() ? f.data : f.test;
  const auto data = read_dataset(split, Flavour::Auto, f.skip_bad);
  if (static_cast<int>(data.classes.size()) != recognizer.num_classes())
    fail(split, "has " + std::to_string(data.classes.size()) + " classes, the recognizer " +
                    std::to_string(recognizer.num_classes()));
  std::vector<int64_t> labels;
  for (const auto& s : data.sequences) labels.push_back(s.label);
  auto out = recognizer.run(first_pairs(data, data.sequences.size(), recognizer.clip_frames()));
  std::printf("%s accuracy on %s (%zu sequences, the first %d frames): %.4f\n",
              f.test.empty() ? "training-set" : "held-out", split.c_str(), data.sequences.size(),
              recognizer.clip_frames(), recognition_accuracy(out.logits, torch::tensor(labels, torch::kLong)));
  if (f.test.empty()) std::printf("(give --test TEST.h5 for the held-out accuracy)\n");
}

struct EvalFlags {
  std::string model, data, train_data, recognizer, json, features, device = "cpu", smplx, roles, role_classifier;
  std::string reference, alone_recognizer;
  SamplingFlags sampling;
  int samples = 0, repeats = 20, per_actor = 0, halves = 200;
  bool reverse = false;
  uint64_t seed = 0;
  bool skip_bad = false;
};

// --json: the table as JSON, with the model folder it was given (the tables of docs/ name it).
void write_eval_json(const EvalFlags& f, nlohmann::json j) {
  if (f.json.empty()) return;
  j["model_folder"] = f.model;
  write_file_atomic(f.json, j.dump(1) + "\n");
}

std::string cell(const Interval& i, int decimals) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f ±%.*f", decimals, i.mean, decimals, i.ci95);
  return text;
}

std::string bounds(const Interval& i, int decimals) {
  if (std::isnan(i.lo)) return "-";
  char text[64];
  std::snprintf(text, sizeof text, "[%.*f, %.*f]", decimals, i.lo, decimals, i.hi);
  return text;
}

// The paper's table (Tab. 1 layout): Real first, then the model, then the baselines; then each
// row's bounds over half-samples of the test persons.
void print_recognition(const RecognitionEvalResult& r, const std::string& model_dir) {
  std::printf(
      "%lld pairs x %d repeats from %lld test sequences, %lld frames, %d sampling steps, %s, model %s (step %lld)\n"
      "sampling: %s; recognizer: %s%s%s; generation %.3f ms per frame (batched)\n"
      "FID: against the reference %s (%lld real pairs, no person of the test set); FID paired: ReGenNet's, "
      "against the real pairs of the same clips\n"
      "± is the 95%% interval of the mean over the repeats\n",
      (long long)r.samples, r.repeats, (long long)r.test_sequences, (long long)r.frames, r.steps,
      r.reverse ? "reverse: generated actors" : "forward: generated reactors", model_dir.c_str(),
      (long long)r.model_step, r.guidance.c_str(), r.recognizer.c_str(),
      r.alone_recognizer.empty() ? "" : "; alone: ", r.alone_recognizer.c_str(), r.ms_per_frame,
      r.reference.empty() ? "(none: give --reference or --train-data)" : r.reference.c_str(),
      (long long)r.reference_sequences);
  auto optional = [](bool present, const Interval& i, int decimals) { return present ? cell(i, decimals) : "-"; };
  std::printf("%-40s %18s %18s %16s %16s %16s %16s %14s %16s %14s %14s\n", "", "FID", "FID paired", "Acc", "Acc alone",
              "Div", "MModality", "IF %", "IV cm3", "Skate cm", "Jitter mm");
  for (const auto& row : r.rows)
    std::printf("%-40s %18s %18s %16s %16s %16s %16s %14s %16s %14s %14s\n", row.name.c_str(),
                optional(row.has_fid, row.fid, 3).c_str(), optional(row.has_fid_paired, row.fid_paired, 3).c_str(),
                cell(row.accuracy, 3).c_str(), optional(row.has_accuracy_alone, row.accuracy_alone, 3).c_str(),
                cell(row.diversity, 3).c_str(), cell(row.multimodality, 3).c_str(), cell(row.if_percent, 2).c_str(),
                cell(row.iv_cm3, 1).c_str(), cell(row.skate_cm, 3).c_str(), cell(row.jitter_mm, 2).c_str());
  std::printf(
      "Acc alone: the class recognised from the generated person alone (--alone-recognizer); Jitter: the mean length "
      "of a joint's acceleration (second difference over adjacent frames) of the generated person, mm/frame^2\n");
  if (r.halves == 0) return;
  std::printf("95%% intervals over halves of the test persons (%d half-samples, the repeats in turn):\n", r.halves);
  std::printf("%-40s %18s %18s %16s %16s %16s %16s %16s %16s\n", "", "FID", "FID paired", "Acc", "Acc alone", "IF %",
              "IV cm3", "Skate cm", "Jitter mm");
  for (const auto& row : r.rows)
    std::printf("%-40s %18s %18s %16s %16s %16s %16s %16s %16s\n", row.name.c_str(), bounds(row.fid, 3).c_str(),
                bounds(row.fid_paired, 3).c_str(), bounds(row.accuracy, 3).c_str(),
                bounds(row.accuracy_alone, 3).c_str(), bounds(row.if_percent, 2).c_str(), bounds(row.iv_cm3, 1).c_str(),
                bounds(row.skate_cm, 3).c_str(), bounds(row.jitter_mm, 2).c_str());
}

void run_recognizer_free(const EvalFlags& f, const PartnerModel& model, const GenerateOptions& g,
                         const Skeleton& skeleton) {
  if (f.train_data.empty())
    fail("--train-data", "is required without --recognizer (the reference distribution and the baselines)");
  EvalOptions o;
  if (f.samples > 0) o.samples = f.samples;  // else EvalOptions' default
  o.generate = g;
  o.per_actor = f.per_actor;
  o.seed = f.seed;
  o.halves = f.halves;
  std::unique_ptr<RawDataset> reference;
  if (!f.reference.empty()) {
    reference = std::make_unique<RawDataset>(read_dataset(f.reference, Flavour::Auto, f.skip_bad));
    o.reference_set = reference.get();
  }
  auto r = evaluate_generation(model, read_dataset(f.data, Flavour::Auto, f.skip_bad),
                               read_dataset(f.train_data, Flavour::Auto, f.skip_bad), skeleton, o);
  std::printf(
      "%d test %s, %d sampling steps (ARFlow: Euler; the diffusion baseline: its schedule respaced), %s, model %s "
      "(step %lld)\nsampling: %s, %.3f ms per step per sequence\n",
      int(r.sequences), f.reverse ? "reactors" : "actors", r.steps,
      f.reverse ? "reverse: generated actors" : "forward: generated reactors", f.model.c_str(), (long long)r.model_step,
      r.guidance.c_str(), 1e3 * r.generate_seconds / r.steps / r.sequences);
  std::printf("%-44s %9s %10s %9s %8s %10s %9s %10s %8s\n", "", "MPJPE m", "Frechet", "Div.", "IF %", "IV cm3",
              "Skate cm", "Jitter mm", "Contact");
  for (const auto& row : r.rows) {
    char contact[16] = "-";
    if (!std::isnan(row.contact_share)) std::snprintf(contact, sizeof contact, "%.3f", row.contact_share);
    std::printf("%-44s %9.4f %10.4f %9.4f %8.2f %10.2f %9.3f %10.2f %8s\n", row.name.c_str(), row.mpjpe_m, row.frechet,
                row.diversity, row.physical.if_percent, row.physical.iv_cm3, row.physical.skate_cm,
                row.physical.jitter_mm, contact);
  }
  std::printf(
      "Contact: the share of the contact classes' pairs (push, handshake, hug, high five, hand over) where a hand "
      "comes within 6 cm of the other person's joints; Jitter: the mean length of a joint's acceleration (second "
      "difference over adjacent frames) of the generated person, mm/frame^2\n");
  if (r.halves > 0) {
    std::printf("95%% intervals over halves of the test persons (%d half-samples; Frechet against %s):\n", r.halves,
                r.reference.c_str());
    std::printf("%-44s %18s %18s %16s %18s %16s %16s %16s\n", "", "MPJPE m", "Frechet", "IF %", "IV cm3", "Skate cm",
                "Jitter mm", "Contact");
    for (const auto& row : r.rows) {
      auto b = [&](const char* key, int decimals) {
        const auto found = row.persons95.find(key);
        return found == row.persons95.end() ? std::string("-") : bounds(found->second, decimals);
      };
      std::printf("%-44s %18s %18s %16s %18s %16s %16s %16s\n", row.name.c_str(), b("mpjpe_m", 4).c_str(),
                  b("frechet", 4).c_str(), b("if_percent", 2).c_str(), b("iv_cm3", 2).c_str(), b("skate_cm", 3).c_str(),
                  b("jitter_mm", 2).c_str(), b("contact_share", 3).c_str());
    }
  }
  if (r.per_actor >= 2)
    std::printf(
        "per-actor diversity (%d %s of each of the %lld known persons, mean descriptor distance within each): %.4f\n",
        r.per_actor, f.reverse ? "actions" : "reactions", (long long)r.sequences, r.per_actor_diversity);
  write_eval_json(f, to_json(r));
}

// Tab. B.6 (--roles): Real, then the model, on role-switching sequences.
void run_role_eval(const EvalFlags& f, GenerateOptions g, const Skeleton& skeleton) {
  const Config run_config = read_run_config(f.model);
  fit_sampling_to_model(g, f.sampling, run_config, f.model);
  check_role_request(f.roles, !f.role_classifier.empty(), f.reverse, run_config, true);
  if (f.recognizer.empty()) fail("--roles", "needs --recognizer (FID of the segment windows)");
  const auto recognizer = Recognizer::load(f.recognizer, f.device);
  std::unique_ptr<RoleClassifier> classifier;
  if (!f.role_classifier.empty())
    classifier = std::make_unique<RoleClassifier>(RoleClassifier::load(f.role_classifier, f.device));
  RoleEvalOptions o;
  o.roles = f.roles;
  o.samples = f.samples;
  o.generate = g;
  o.stream.generate = g;
  o.stream.seed = f.seed;
  const auto test = read_dataset(f.data, Flavour::Auto, f.skip_bad);
  std::unique_ptr<RawDataset> train;
  if (!f.train_data.empty())
    train = std::make_unique<RawDataset>(read_dataset(f.train_data, Flavour::Auto, f.skip_bad));
  const auto r =
      evaluate_role_switching(f.model, recognizer, classifier.get(), test, train.get(), skeleton, o, f.device);
  std::printf(
      "role switching: %lld test sequences, person A given, %lld segment windows of %lld frames; model %s (%s); "
      "roles %s\n",
      (long long)r.sequences, (long long)r.windows, (long long)r.segment_frames, f.model.c_str(), r.model.c_str(),
      r.roles.c_str());
  if (r.role_accuracy >= 0)
    std::printf("role classifier per-frame accuracy (person A): %.4f raw, %.4f held\n", r.raw_role_accuracy,
                r.role_accuracy);
  std::printf("%-34s %10s %7s %8s %10s %7s %8s %9s %12s %12s\n", "", "FID", "Acc", "Div", "MModality", "IF %", "IV cm3",
              "Skate cm", "jump m/frm", "other m/frm");
  for (const auto& row : r.rows) {
    char fid[32] = "-";
    if (row.has_fid) std::snprintf(fid, sizeof fid, "%.3f", row.fid);
    std::printf("%-34s %10s %7.3f %8.3f %10.3f %7.2f %8.1f %9.3f %12.4f %12.4f\n", row.name.c_str(), fid, row.accuracy,
                row.diversity, row.multimodality, row.physical.if_percent, row.physical.iv_cm3, row.physical.skate_cm,
                row.boundary_step_m, row.other_step_m);
  }
  write_eval_json(f, to_json(r));
}

void run_eval(const EvalFlags& f) {
  auto g = generate_options(f.sampling, f.reverse);
  const auto skeleton = load_skeleton(f.smplx);
  g.skeleton = skeleton;
  if (f.per_actor == 1) fail("--per-actor", "needs 2 or more partners of each person to measure their spread (0: off)");
  if (f.per_actor > 0 && (!f.recognizer.empty() || !f.roles.empty()))
    fail("--per-actor", "is measured on the joint descriptors: use it without --recognizer and --roles");
  if (!f.roles.empty() && f.sampling.weights != "fp32") fail("--weights", "int8 is not available with --roles yet");
  if (!f.roles.empty()) return run_role_eval(f, g, skeleton);
  if (!f.role_classifier.empty()) fail("--role-classifier", "needs --roles auto");
  auto model = load_model(f.model, f.device, parse_weight_format(f.sampling.weights));
  fit_sampling_to_model(g, f.sampling, model->config(), f.model);
  if (f.recognizer.empty()) {
    if (!f.features.empty()) fail("--features", "needs --recognizer (the features are the recognizer's)");
    return run_recognizer_free(f, *model, g, skeleton);
  }
  const auto recognizer = Recognizer::load(f.recognizer, f.device);
  RecognitionEvalOptions o;
  if (f.samples > 0) o.samples = f.samples;  // else RecognitionEvalOptions' default
  o.repeats = f.repeats;
  o.seed = f.seed;
  o.generate = g;
  o.features_dir = f.features;
  o.halves = f.halves;
  std::unique_ptr<Recognizer> alone;
  if (!f.alone_recognizer.empty()) {
    alone = std::make_unique<Recognizer>(Recognizer::load(f.alone_recognizer, f.device));
    o.alone_recognizer = alone.get();
  }
  const auto test = read_dataset(f.data, Flavour::Auto, f.skip_bad);
  std::unique_ptr<RawDataset> train, reference;
  if (!f.train_data.empty())
    train = std::make_unique<RawDataset>(read_dataset(f.train_data, Flavour::Auto, f.skip_bad));
  if (!f.reference.empty()) {
    reference = std::make_unique<RawDataset>(read_dataset(f.reference, Flavour::Auto, f.skip_bad));
    o.reference = reference.get();
  }
  auto r = evaluate_recognition(*model, recognizer, test, train.get(), skeleton, o);
  print_recognition(r, f.model);
  write_eval_json(f, to_json(r));
  if (!f.features.empty())
    std::cerr << "arflow: wrote " << f.features << "/real.npy, generated.npy [repeats,pairs,"
              << recognizer.config().model.d_model << "] and labels.npy\n";
}

}  // namespace

void register_eval_commands(CLI::App& app, Commands& commands) {
  {
    auto* group = app.add_subcommand("recognizer",
                                     "The ST-GCN action recognizer of the paper's evaluation (ReGenNet's evaluator)");
    group->require_subcommand(1);
    auto f = std::make_shared<RecognizerFlags>();
    auto* sub = group->add_subcommand(
        "train", "Train the recognizer on labelled pairs (actor and reactor) with the shared training loop");
    sub->add_option("--data", f->data, "training dataset .h5 (labels from its keys)")->required();
    sub->add_option("--out", f->out, "run folder: config.json, model.pt, log.jsonl, loss.html")->required();
    sub->add_option("--test", f->test, "test dataset .h5: its accuracy is printed at the end (held out)");
    sub->add_option(
        "--config", f->config,
        "tiny (tests), small (width 64, CPU budgets), paper (ReGenNet's: width 256, AdamW lr 1e-4, batch "
        "64; the default), or a JSON file; with --resume not needed (the run's config.json), and if given it "
        "must have the run's architecture");
    sub->add_option("--steps", f->steps, "training steps (0 = the config's; with --resume the run's own end)")
        ->check(CLI::NonNegativeNumber);
    sub->add_option("--batch", f->batch, "batch size (0 = the config's)")->check(CLI::NonNegativeNumber);
    sub->add_option("--lr", f->lr, "learning rate, AdamW (0 = the config's)")->check(CLI::NonNegativeNumber);
    sub->add_option("--save-every", f->save_every, "checkpoint every N steps (0 = the config's)")
        ->check(CLI::NonNegativeNumber);
    add_device_flag(sub, f->device);
    add_seed_flag(sub, f->seed, "fixes initialisation and data order");
    sub->add_flag("--resume", f->resume,
                  "continue OUT/model.pt exactly where it stopped, with OUT/config.json's settings (the flags it "
                  "was started with need not be given again); a flag given changes its setting");
    add_skip_bad_flag(sub, f->skip_bad, "--data and --test");
    auto* roles =
        sub->add_flag("--roles", f->roles,
                      "train the role classifier instead (paper App. B.5): --data is role-switching sequences (arflow "
                      "synth --role-switching); it learns from causal windows of one person whether that person acts "
                      "or reacts (written to OUT/role_windows.h5); prints the per-frame accuracy on --test");
    sub->add_option("--window", f->window,
                    "with --roles: frames of a window (the person's recent past, frame h included)")
        ->check(CLI::Range(1, 1000))
        ->needs(roles);
    sub->add_option("--hold", f->hold,
                    "with --roles: frames the other state must last before the classifier's state switches (a causal "
                    "debounce; 1 = none)")
        ->check(CLI::Range(1, 1000))
        ->needs(roles);
    sub->add_option("--sees", f->sees,
                    "which persons the recognizer reads: pair (both, ReGenNet's; the default), or actor / reactor "
                    "alone, the other person's features replaced by zeros; eval --alone-recognizer takes a reactor "
                    "one (an actor one with --reverse) for the accuracy of the generated person alone")
        ->check(CLI::IsMember({"pair", "actor", "reactor"}));
    add_distributed_flags(sub, f->distributed);
    commands.push_back({sub, [f] { run_recognizer_train(*f); }});
  }
  {
    auto f = std::make_shared<EvalFlags>();
    auto* sub = app.add_subcommand("eval",
                                   "Evaluate a model as the paper does: with --recognizer, FID / Acc / Div / MModality "
                                   "(±95% interval over --repeats seeds), IF / IV / Skate and latency; without, joint "
                                   "errors and a Frechet distance on joint descriptors against two trivial baselines");
    sub->add_option("--model", f->model, "run folder")->required();
    sub->add_option("--data", f->data, "test dataset .h5 (labelled)")->required();
    sub->add_option("--recognizer", f->recognizer,
                    "recognizer run folder (arflow recognizer train), trained on the same classes");
    sub->add_option("--train-data", f->train_data,
                    "training dataset .h5: the rows of the two trivial baselines (mirrored known person, mean "
                    "partner) and, without --reference, the reference every row's FID (Frechet without "
                    "--recognizer) is taken against; required without --recognizer");
    sub->add_option("--reference", f->reference,
                    "real dataset .h5 that shares no person with --data (e.g. a development split of another seed): "
                    "the one reference every row's FID / Frechet is taken against, Real's included (default: "
                    "--train-data)");
    sub->add_option("--alone-recognizer", f->alone_recognizer,
                    "with --recognizer: a recognizer that sees the generated person alone (recognizer train --sees "
                    "reactor; --sees actor with --reverse): the Acc alone column, whose ceiling is Real's");
    sub->add_option("--halves", f->halves,
                    "random halves of the test persons (delete-half jackknife) for the 95% intervals that cover which "
                    "persons were drawn as well as the sampler's noise (0: none; docs/evaluation.md)")
        ->check(CLI::Range(0, 100000));
    sub->add_option("--samples", f->samples,
                    "pairs generated per repeat (default 1000 with --recognizer; without: test sequences, the first N, "
                    "default 200)")
        ->check(CLI::Range(0, 1000000));
    sub->add_option("--per-actor", f->per_actor,
                    "without --recognizer: also generate K partners of every known person and print their spread, the "
                    "per-actor diversity (what --beta is for; 0 = off, else 2 or more)")
        ->check(CLI::Range(0, 1000));
    sub->add_option("--repeats", f->repeats,
                    "with --recognizer: evaluations with seeds seed, seed+1, ... (the paper: 20)")
        ->check(CLI::Range(1, 1000));
    sub->add_flag("--reverse", f->reverse,
                  "evaluate reverse generation: each test reactor (placed at its own start; the actor is never read) "
                  "-> a generated actor");
    add_sampling_flags(sub, f->sampling);
    sub->add_option("--json", f->json, "also write the table as JSON (each metric: mean, ci95, regennet_pm)");
    sub->add_option("--features", f->features,
                    "with --recognizer: a folder for real.npy and generated.npy (the recognizer's features, "
                    "[repeats,pairs,width]) and labels.npy, to recompute FID elsewhere");
    add_device_flag(sub, f->device);
    add_seed_flag(sub, f->seed);
    add_skip_bad_flag(sub, f->skip_bad, "--data and --train-data");
    add_smplx_flag(sub, f->smplx, "for the FK of guidance and of the metrics");
    add_role_flags(sub, f->roles, f->role_classifier,
                   "Tab. B.6 on role-switching sequences (--data roles_test.h5): person A given, its partner "
                   "generated with the direction of the role classifier's state (auto), or forward / reverse only "
                   "(the baseline: forward only); --samples = test sequences (default all)");
    commands.push_back({sub, [f] { run_eval(*f); }});
  }
}

}  // namespace arflow::cli
