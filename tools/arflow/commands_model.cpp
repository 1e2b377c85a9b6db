// Subcommands that train and use models: train, sample.
#include <iostream>

#include "arflow/dataset.h"
#include "arflow/errors.h"
#include "arflow/files.h"
#include "arflow/metrics.h"
#include "arflow/progress.h"
#include "arflow/rotation.h"
#include "arflow/npy.h"
#include "arflow/pair_layout.h"
#include "arflow/train.h"
#include "commands.h"

namespace arflow::cli {

namespace {

struct TrainFlags {
  std::string data, out, config = "small", method = "arflow", setting = "online", prediction = "x1",
              condition = "none", device = "cpu", smplx;
  int64_t steps = 0, batch = 0, save_every = 0;
  double lr = 0;
  uint64_t seed = 0;
  bool resume = false, skip_nonfinite = false, skip_bad = false;
};

void run_train(const TrainFlags& f) {
  TrainOptions o;
  o.config = config_preset(f.config);
  o.config.method = f.method;
  o.config.model.causal = f.setting == "online";
  o.config.model.predict_v = f.prediction == "v";
  if (f.steps > 0) o.config.train.steps = static_cast<int>(f.steps);
  if (f.batch > 0) o.config.train.batch = static_cast<int>(f.batch);
  if (f.save_every > 0) o.config.train.save_every = static_cast<int>(f.save_every);
  if (f.lr > 0) o.config.train.lr = f.lr;
  if (f.condition == "label") {
    o.config.model.num_classes = read_dataset(f.data).classes.size();
  }
  o.data = f.data;
  o.out = f.out;
  o.resume = f.resume;
  o.device = f.device;
  o.seed = f.seed;
  o.skip_nonfinite = f.skip_nonfinite;
  o.skip_bad = f.skip_bad;
  o.smplx = f.smplx;
  const ARFlowNet probe(o.config.model);
  std::cerr << "arflow: training " << o.config.name << " (" << probe->parameter_count() << " parameters, "
            << (o.config.model.causal ? "online" : "offline") << ", " << f.prediction << "-prediction) on "
            << f.data << " for " << o.config.train.steps << " steps -> " << f.out << "\n";
  train(o);
  std::cerr << "arflow: wrote " << f.out << "/model.pt, log.jsonl, loss.html\n";
}

struct SampleFlags {
  std::string model, actor, key, out, guidance = "none", device = "cpu";
  int steps = 5, count = 1, label = -1;
  double beta = 0;
  bool reverse = false;
  uint64_t seed = 0;
};

// The known person [T,56,3] and the origin, from a pair/person .npy or an .h5 + key.
std::pair<torch::Tensor, torch::Tensor> read_known_person(const SampleFlags& f) {
  torch::Tensor motion;
  std::string where = f.actor;
  if (ends_with(f.actor, ".h5")) {
    if (f.key.empty()) fail(f.actor, "an .h5 input needs --key (see arflow data --data FILE)");
    motion = find_sequence(read_dataset(f.actor), f.key).motion;
    where = f.actor + "[" + f.key + "]";
  } else {
    auto m = read_motion_file(f.actor);
    if (m.kind == MotionKind::PairSamples) fail(f.actor, "holds several samples; give one pair [T,56,6] or a person [T,56,3]");
    motion = m.data;
    if (m.fps > 0 && std::abs(m.fps - kMotionFps) > 1e-3 * kMotionFps) {  // e.g. Blender's 24 fps
      motion = resample_motion(m.data, m.fps, kMotionFps);
      std::cerr << "arflow: " << f.actor << ": " << m.fps << " fps resampled to the models' " << kMotionFps << " fps ("
                << m.data.size(0) << " -> " << motion.size(0) << " frames)\n";
    }
  }
  if (motion.size(-1) == 3) return {motion, motion[0][kTranslationRow].clone()};
  // A pair: the origin is its actor's first frame (the paper's protocol, also for --reverse).
  auto origin = motion[0][kTranslationRow].narrow(0, 0, 3).clone();
  return {motion.narrow(-1, f.reverse ? 3 : 0, 3).contiguous(), origin};
}

void run_sample(const SampleFlags& f) {
  if (f.guidance != "none")
    fail("--guidance", "'" + f.guidance + "' is not available yet (planned: the RE-GUID issue); use --guidance none");
  if (f.beta != 0) fail("--beta", "stochastic sampling is not available yet (planned: the RE-GUID issue)");
  torch::manual_seed(f.seed);
  auto run = load_run(f.model, f.device);
  if (run.config.model.num_classes > 0 && (f.label < 0 || f.label >= run.config.model.num_classes))
    fail("--label", "this model is label-conditioned: give --label 0.." + std::to_string(run.config.model.num_classes - 1));
  auto [person, origin] = read_known_person(f);
  auto partner = generate_partner(run, person, origin, f.count, f.steps, f.reverse, f.label);  // [K,T,56,3]
  auto known = person.unsqueeze(0).expand_as(partner);
  auto pairs = f.reverse ? torch::cat({partner, known}, -1) : torch::cat({known, partner}, -1);
  write_npy(f.out, (f.count == 1 ? pairs[0] : pairs).contiguous());
  std::cerr << "arflow: wrote " << f.out << " " << c10::str((f.count == 1 ? pairs[0] : pairs).sizes()) << " ("
            << (f.reverse ? "generated actor" : "generated reactor") << ", " << f.steps << " Euler steps)\n";
}

struct EvalFlags {
  std::string model, data, train_data, json;
  int samples = 200, steps = 5;
  uint64_t seed = 0;
  bool skip_bad = false;
};

// Pairs [N,T,56,6] of the first n sequences, clipped/padded to T frames.
torch::Tensor first_pairs(const RawDataset& d, int64_t n, int64_t T) {
  std::vector<torch::Tensor> out;
  for (int64_t i = 0; i < std::min<int64_t>(n, d.sequences.size()); ++i) {
    auto m = d.sequences[i].motion;
    if (m.size(0) >= T) m = m.narrow(0, 0, T);
    else m = torch::cat({m, m.narrow(0, m.size(0) - 1, 1).expand({T - m.size(0), kNumRows, 6})});
    out.push_back(m);
  }
  return torch::stack(out);
}

void run_eval(const EvalFlags& f) {
  torch::manual_seed(f.seed);
  auto run = load_run(f.model);
  const int64_t T = run.config.train.clip_frames;
  const auto skeleton = Skeleton::default_adult();
  auto test = first_pairs(read_dataset(f.data, Flavour::Auto, f.skip_bad), f.samples, T);
  auto train = first_pairs(read_dataset(f.train_data, Flavour::Auto, f.skip_bad), 1000, T);
  const int64_t N = test.size(0);
  // The model's reactions, one actor at a time (each with its own origin).
  std::vector<torch::Tensor> generated;
  Progress progress("eval", N);
  for (int64_t i = 0; i < N; ++i) {
    check_interrupted();
    auto actor = test[i].narrow(-1, 0, 3).contiguous();
    auto reactor = generate_partner(run, actor, actor[0][kTranslationRow].clone(), 1, f.steps, false)[0];
    generated.push_back(torch::cat({actor, reactor}, -1));
    progress.update(i + 1);
  }
  progress.finish();
  auto truth = canonical_joints(skeleton, test), model = canonical_joints(skeleton, torch::stack(generated));
  auto train_joints = canonical_joints(skeleton, train);
  // Baseline 1: the actor's own motion turned around and put where reactors stand on average.
  auto mirror = truth.clone();
  auto turn = axis_angle_to_matrix(torch::tensor({0.0, M_PI, 0.0}, torch::kFloat64));
  auto where = train_joints.select(1, 1).select(1, 0).select(1, 0).mean(0);  // mean reactor pelvis at frame 0
  where[1] = 0;
  mirror.select(1, 1).copy_(torch::matmul(truth.select(1, 0), turn.t()) + where);
  // Baseline 2: the training set's mean reaction, frame by frame.
  auto mean = truth.clone();
  mean.select(1, 1).copy_(train_joints.select(1, 1).mean(0).unsqueeze(0).expand_as(mean.select(1, 1)));
  auto ref = reaction_descriptor(train_joints);
  struct Row {
    std::string name;
    double mpjpe, fd;
  };
  std::vector<Row> rows = {
      {"real (test reactions)", 0.0, frechet_distance(reaction_descriptor(truth), ref)},
      {"arflow " + run.config.name + " (" + (run.config.model.predict_v ? "v" : "x1") + ")", reactor_mpjpe(model, truth),
       frechet_distance(reaction_descriptor(model), ref)},
      {"baseline: mirrored actor", reactor_mpjpe(mirror, truth), frechet_distance(reaction_descriptor(mirror), ref)},
      {"baseline: mean reaction", reactor_mpjpe(mean, truth), frechet_distance(reaction_descriptor(mean), ref)}};
  std::printf("%d test actors, %d Euler steps, model %s (step %lld)\n", int(N), f.steps, f.model.c_str(), (long long)run.step);
  std::printf("%-28s %14s %22s\n", "", "reactor MPJPE m", "Frechet dist. to train");
  nlohmann::json out = nlohmann::json::array();
  for (const auto& r : rows) {
    std::printf("%-28s %14.4f %22.4f\n", r.name.c_str(), r.mpjpe, r.fd);
    out.push_back({{"name", r.name}, {"mpjpe_m", r.mpjpe}, {"frechet", r.fd}});
  }
  if (!f.json.empty()) write_file_atomic(f.json, out.dump(1) + "\n");
}

}  // namespace

void register_model_commands(CLI::App& app, Commands& commands) {
  {
    auto f = std::make_shared<EvalFlags>();
    auto* sub = app.add_subcommand("eval", "Evaluate a model: reactor joint error and a Frechet distance on joint features, against two trivial baselines (the ST-GCN table: planned)");
    sub->add_option("--model", f->model, "run folder")->required();
    sub->add_option("--data", f->data, "test dataset .h5")->required();
    sub->add_option("--train-data", f->train_data, "training dataset .h5 (reference distribution and baselines)")->required();
    sub->add_option("--samples", f->samples, "test actors (the first N sequences)")->check(CLI::Range(2, 100000));
    sub->add_option("--steps", f->steps, "Euler steps")->check(CLI::Range(1, 1000));
    sub->add_option("--json", f->json, "also write the table as JSON");
    sub->add_option("--seed", f->seed, "random seed");
    sub->add_flag("--skip-bad", f->skip_bad, "skip corrupt sequences with a warning instead of failing");
    commands.push_back({sub, [f] { run_eval(*f); }});
  }
  {
    auto f = std::make_shared<TrainFlags>();
    auto* sub = app.add_subcommand("train", "Train an ARFlow model on a ReGenNet-format dataset (.h5)");
    sub->add_option("--data", f->data, "training dataset .h5 (NTU120-AS, Chi3D-AS or arflow synth)")->required();
    sub->add_option("--out", f->out, "run folder: config.json, model.pt (latest, atomically replaced), log.jsonl, loss.html")->required();
    sub->add_option("--config", f->config, "tiny (tests), small (make demo), paper (8 layers, d=512: App. G), or a JSON file");
    sub->add_option("--method", f->method, "arflow, or regennet (the diffusion baseline: planned)")->check(CLI::IsMember({"arflow", "regennet"}));
    sub->add_option("--setting", f->setting, "online: causal mask, a frame sees only the past; offline: full attention")->check(CLI::IsMember({"online", "offline"}));
    sub->add_option("--prediction", f->prediction, "x1: G predicts the clean reaction (and x0); v: the velocity")->check(CLI::IsMember({"x1", "v"}));
    sub->add_option("--condition", f->condition, "none (unconstrained), or label: the action label joins the token z")->check(CLI::IsMember({"none", "label"}));
    sub->add_option("--steps", f->steps, "training steps (0 = the config's)")->check(CLI::NonNegativeNumber);
    sub->add_option("--batch", f->batch, "batch size (0 = the config's)")->check(CLI::NonNegativeNumber);
    sub->add_option("--lr", f->lr, "peak learning rate, AdamW with linear warm-up (0 = the config's)")->check(CLI::NonNegativeNumber);
    sub->add_option("--save-every", f->save_every, "checkpoint every N steps (0 = the config's)")->check(CLI::NonNegativeNumber);
    sub->add_option("--device", f->device, "cpu or cuda")->check(CLI::IsMember({"cpu", "cuda"}));
    sub->add_option("--seed", f->seed, "fixes initialisation, data order and timesteps");
    sub->add_flag("--resume", f->resume, "continue RUN/model.pt exactly where it stopped (same config)");
    sub->add_flag("--skip-nonfinite", f->skip_nonfinite, "skip a step whose loss or gradient is NaN/Inf instead of stopping");
    sub->add_flag("--skip-bad", f->skip_bad, "skip corrupt sequences of --data with a warning instead of failing");
    sub->add_option("--smplx", f->smplx, "SMPLX_NEUTRAL.npz for the FK of the interaction loss (default: arflow's skeleton)");
    commands.push_back({sub, [f] { run_train(*f); }});
  }
  {
    auto f = std::make_shared<SampleFlags>();
    auto* sub = app.add_subcommand("sample", "Generate reactions to an actor (or, with --reverse, actions to a reaction)");
    sub->add_option("--model", f->model, "run folder written by arflow train")->required();
    sub->add_option("--actor", f->actor, "pair .npy [T,56,6] (its actor is used), person .npy [T,56,3], a BVH of one person on the SMPL-X skeleton (arflow export --format bvh, or edited in Blender), or .h5 with --key")->required();
    sub->add_option("--key", f->key, "sequence key in an .h5 --actor");
    sub->add_option("--out", f->out, "output .npy: pair [T,56,6], or [K,T,56,6] with --count K")->required();
    sub->add_option("--steps", f->steps, "Euler steps (the paper uses 5)")->check(CLI::Range(1, 1000));
    sub->add_option("--guidance", f->guidance, "none; re-guid and traditional: planned")->check(CLI::IsMember({"none", "re-guid", "traditional"}));
    sub->add_option("--beta", f->beta, "stochastic sampling strength (Eq. 16; planned, must be 0 for now)");
    sub->add_option("--count", f->count, "samples per actor, batched")->check(CLI::Range(1, 10000));
    sub->add_option("--label", f->label, "action label (0-based) for label-conditioned models");
    sub->add_flag("--reverse", f->reverse, "generate the actor from the reaction (a pair's reactor, or a person file)");
    sub->add_option("--device", f->device, "cpu or cuda")->check(CLI::IsMember({"cpu", "cuda"}));
    sub->add_option("--seed", f->seed, "random seed");
    commands.push_back({sub, [f] { run_sample(*f); }});
  }
}

}  // namespace arflow::cli
