// Subcommands that train and use models: train, sample.
#include <filesystem>
#include <iostream>
#include <optional>
#include <sstream>

#include <nlohmann/json.hpp>

#include "arflow/checkpoint.h"
#include "arflow/dataset.h"
#include "arflow/errors.h"
#include "arflow/generate.h"
#include "arflow/model.h"
#include "arflow/motion_file.h"
#include "arflow/npy.h"
#include "arflow/pair_layout.h"
#include "arflow/train.h"
#include "baseline.h"
#include "commands.h"
#include "files.h"
#include "flags.h"
#include "role_classifier.h"
#include "role_switching.h"

namespace arflow::cli {

void fit_sampling_to_model(GenerateOptions& g, const SamplingFlags& f, const Config& model,
                           const std::string& model_dir) {
  const GivenSampling given{f.guidance_flag->count() > 0, f.beta_flag->count() > 0,
                            f.beta_correlation_flag->count() > 0, f.smoothing_flag->count() > 0,
                            f.foot_lock_flag->count() > 0};
  const auto fit = fit_sampling_to_run(g, given, model, model_dir);
  if (fit.source == SamplingFit::Source::RunFile) {
    std::cerr << "arflow: sampling as " << model_dir << "/sampling.json says:";
    for (const auto& [field, value] : fit.taken) std::cerr << " " << flag_of(field) << " " << value;
    std::cerr << " (a flag given overrides it)\n";
  } else if (fit.source == SamplingFit::Source::Baseline) {
    std::cerr << "arflow: the regennet baseline samples without guidance or beta: using --guidance none --beta 0\n";
  }
}

namespace {

struct TrainFlags {
  // config, method, setting, prediction, condition: empty when not given (a resumed run keeps its own).
  std::string data, out, config, method, setting, prediction, condition, device = "cpu", smplx, origin;
  int64_t steps = 0, batch = 0, save_every = 0;
  int64_t lr_decay_from = -2;
  double lr_final = -1;
  double lr = 0, lambda_inter = -1, lambda_place = -1, lambda_vel = -1, lambda_acc = -1, lambda_plant = -1,
         motion_terms_from = -1, bridge_noise = -1, bridge_correlation = -1;
  std::string x0_joint_terms, vel_joints, frame_owner_token, init_from;
  uint64_t seed = 0;
  bool resume = false, skip_nonfinite = false, skip_bad = false, no_x0_head = false;
  DistributedFlags distributed;
};

// The model part of a preset named on a resumed run's command line, with the fields the flags set
// taken from the run: what prepare_run_folder checks against the run's own.
ModelConfig preset_model_like_run(const std::string& preset, const ModelConfig& run) {
  ModelConfig m = config_preset(preset).model;
  m.causal = run.causal;
  m.predict_v = run.predict_v;
  m.x0_head = run.x0_head;
  m.num_classes = run.num_classes;
  m.frame_owner_token = run.frame_owner_token;
  return m;
}

// The config a run trains with. A fresh run: the preset (--config, small when not given) and the
// flags given. A resumed run: its own config.json, so that what it was started with goes on (loss
// weights, origin, batch, schedule: the flags it was started with need not be given again), and the
// flags given; a --config given there is checked against the run's model.
Config train_config(const TrainFlags& f) {
  const auto run = config_to_resume(f.out, f.resume, false);
  const bool resumed = run.has_value();
  Config c = resumed ? *run : config_preset(f.config.empty() ? "small" : f.config);
  if (resumed && !f.config.empty()) c.model = preset_model_like_run(f.config, c.model);
  if (!resumed || !f.method.empty()) c.method = f.method.empty() ? "arflow" : f.method;
  if (!resumed || !f.setting.empty()) c.model.causal = f.setting != "offline";
  if (!resumed || !f.prediction.empty()) c.model.predict_v = f.prediction == "v";
  if (f.steps > 0) c.train.steps = static_cast<int>(f.steps);
  if (f.batch > 0) c.train.batch = static_cast<int>(f.batch);
  if (f.save_every > 0) c.train.save_every = static_cast<int>(f.save_every);
  if (f.lr > 0) c.train.lr = f.lr;
  if (f.lr_decay_from >= -1) c.train.lr_decay_from = static_cast<int>(f.lr_decay_from);
  if (f.lr_final >= 0) c.train.lr_final = f.lr_final;
  if (!f.origin.empty()) c.train.origin = f.origin;
  if (f.lambda_inter >= 0) c.train.lambda_inter = f.lambda_inter;
  if (f.lambda_place >= 0) c.train.lambda_place = f.lambda_place;
  if (f.lambda_vel >= 0) c.train.lambda_vel = f.lambda_vel;
  if (f.lambda_acc >= 0) c.train.lambda_acc = f.lambda_acc;
  if (f.lambda_plant >= 0) c.train.lambda_plant = f.lambda_plant;
  if (f.motion_terms_from >= 0) c.train.motion_terms_from = f.motion_terms_from;
  if (f.bridge_noise >= 0) c.bridge_noise = f.bridge_noise;
  if (f.bridge_correlation >= 0) c.bridge_correlation = f.bridge_correlation;
  if (!f.x0_joint_terms.empty()) c.train.x0_joint_terms = f.x0_joint_terms == "on";
  if (!f.vel_joints.empty()) c.train.vel_joints = f.vel_joints;
  if (f.no_x0_head) c.model.x0_head = false;
  // An origin-either model needs to know whose frame a clip is in (docs/model.md): on by default there.
  if (!f.frame_owner_token.empty())
    c.model.frame_owner_token = f.frame_owner_token == "on";
  else if (!resumed && c.train.origin == "either" && c.method == "arflow")
    c.model.frame_owner_token = true;
  if (f.condition == "label") {
    c.model.num_classes =
        read_dataset_structure(f.data, Flavour::Auto, f.skip_bad).classes.size();  // train() reads the motion
  } else if (f.condition == "none") {
    c.model.num_classes = 0;
  }
  return c;
}

void run_train(const TrainFlags& f) {
  TrainOptions o;
  o.distributed = distributed_or_launch(f.distributed);
  const bool root = o.distributed.rank == 0;
  o.config = train_config(f);
  o.data = f.data;
  o.out = f.out;
  o.resume = f.resume;
  o.init_from = f.init_from;
  o.device = f.device;
  o.seed = f.seed;
  o.skip_nonfinite = f.skip_nonfinite;
  o.skip_bad = f.skip_bad;
  o.smplx = f.smplx;
  const bool baseline = o.config.method == "regennet";
  if (baseline && o.config.model.predict_v)
    fail("--prediction", "the regennet baseline predicts the clean reactor (x0 of its diffusion)");
  const int64_t parameters =
      baseline ? RegenNet(o.config.model)->parameter_count() : ARFlowNet(o.config.model)->parameter_count();
  if (root)
    std::cerr << "arflow: training " << (baseline ? "the regennet baseline " : "") << o.config.name << " ("
              << parameters << " parameters, " << (o.config.model.causal ? "online" : "offline") << ", "
              << (baseline                   ? "diffusion, x0"
                  : o.config.model.predict_v ? "v"
                                             : "x1")
              << "-prediction" << (o.config.bridge_noise > 0 ? ", bridge path" : "") << ") on " << f.data << " for "
              << o.config.train.steps << " steps -> " << f.out << "\n";
  if (train(o) && root) std::cerr << "arflow: wrote " << f.out << "/model.pt, log.jsonl, loss.html\n";
}

struct SampleFlags {
  std::string model, actor, key, out, device = "cpu", smplx, roles, role_classifier, roles_out;
  SamplingFlags sampling;
  int count = 1, label = -1;
  bool reverse = false;
  uint64_t seed = 0;
};

// The known person [T,56,3]: a pair's actor (with --reverse its reactor: the actor channels are
// never read), a person .npy or .bvh, or an .h5 sequence's.
torch::Tensor read_known_person(const SampleFlags& f) {
  torch::Tensor motion;
  if (ends_with(f.actor, ".h5")) {
    if (f.key.empty()) fail(f.actor, "an .h5 input needs --key (see arflow data --data FILE)");
    motion = find_sequence(read_dataset(f.actor), f.key).motion;
  } else {
    auto m = read_motion_file(f.actor);
    if (m.kind == MotionKind::PairSamples)
      fail(f.actor, "holds several samples; give one pair [T,56,6] or a person [T,56,3]");
    motion = m.data;
    if (m.fps > 0 && std::abs(m.fps - kMotionFps) > 1e-3 * kMotionFps) {  // e.g. Blender's 24 fps
      motion = resample_motion(m.data, m.fps, kMotionFps);
      std::cerr << "arflow: " << f.actor << ": " << m.fps << " fps resampled to the models' " << kMotionFps << " fps ("
                << m.data.size(0) << " -> " << motion.size(0) << " frames)\n";
    }
  }
  if (motion.size(-1) == 3) return motion;
  return motion.narrow(-1, f.reverse ? 3 : 0, 3).contiguous();
}

// --roles: person A of --actor is given and its role may change; the partner is generated forward
// where A acts and in reverse where it reacts (generate_with_roles), with one ARFlow model.
void run_sample_with_roles(const SampleFlags& f, const GenerateOptions& options) {
  check_role_request(f.roles, !f.role_classifier.empty(), f.reverse, read_run_config(f.model), false);
  if (f.count != 1) fail("--count", "--roles generates one partner");
  const auto [model, engine] = load_role_run(f.model, f.device);
  const auto person = read_known_person(f);  // [T,56,3]
  const int64_t T = person.size(0);
  torch::Tensor reverse = torch::full({T}, f.roles == "reverse" ? 1 : 0, torch::kLong);
  if (f.roles == "auto") reverse = RoleClassifier::load(f.role_classifier, f.device).roles(person);
  StreamOptions stream;
  stream.generate = options;
  stream.seed = f.seed;
  torch::manual_seed(f.seed);
  const auto partner = generate_with_roles(engine, person, reverse, stream);
  write_npy(f.out, torch::cat({person, partner}, -1).contiguous());
  if (!f.roles_out.empty()) write_npy(f.roles_out, reverse);
  const int64_t reversed = reverse.sum().item<int64_t>(),
                switches =
                    T > 1 ? (reverse.narrow(0, 1, T - 1) != reverse.narrow(0, 0, T - 1)).sum().item<int64_t>() : 0;
  std::cerr << "arflow: wrote " << f.out << " [" << T
            << ", 56, 6] (the given person in channels 0:3, the partner in 3:6; " << T - reversed << " frames forward, "
            << reversed << " reverse, " << switches << " switches; " << options.steps << " steps of "
            << model->describe() << ")\n";
}

void run_sample(const SampleFlags& f) {
  auto options = generate_options(f.sampling, f.reverse);
  options.skeleton = load_skeleton(f.smplx);
  if (!f.roles.empty() && f.sampling.weights != "fp32") fail("--weights", "int8 is not available with --roles yet");
  if (!f.roles.empty()) return run_sample_with_roles(f, options);
  if (!f.role_classifier.empty() || !f.roles_out.empty()) fail("--role-classifier", "and --roles-out need --roles");
  auto model = load_model(f.model, f.device, parse_weight_format(f.sampling.weights));
  fit_sampling_to_model(options, f.sampling, model->config(), f.model);
  const int classes = model->config().model.num_classes;
  if (classes > 0 && (f.label < 0 || f.label >= classes))
    fail("--label", "this model is label-conditioned: give --label 0.." + std::to_string(classes - 1));
  auto person = read_known_person(f);
  torch::manual_seed(f.seed);  // after loading: the same seed gives the same output however the model was loaded
  auto partner = generate_partner(*model, person, f.count, options, f.label);  // [K,T,56,3]
  auto known = person.unsqueeze(0).expand_as(partner);
  auto pairs = f.reverse ? torch::cat({partner, known}, -1) : torch::cat({known, partner}, -1);
  write_npy(f.out, (f.count == 1 ? pairs[0] : pairs).contiguous());
  std::cerr << "arflow: wrote " << f.out << " " << c10::str((f.count == 1 ? pairs[0] : pairs).sizes()) << " ("
            << (f.reverse ? "generated actor" : "generated reactor") << ", " << options.steps << " steps of "
            << model->describe() << ")\n";
}

// arflow train: the flags of TrainFlags, then run_train.
void register_train(CLI::App& app, Commands& commands) {
  auto f = std::make_shared<TrainFlags>();
  auto* sub = app.add_subcommand("train", "Train an ARFlow model on a ReGenNet-format dataset (.h5)");
  sub->add_option("--data", f->data, "training dataset .h5 (NTU120-AS, Chi3D-AS or arflow synth)")->required();
  sub->add_option("--out", f->out,
                  "run folder: config.json, model.pt (latest, atomically replaced), log.jsonl, loss.html")
      ->required();
  sub->add_option("--config", f->config,
                  "tiny (tests), small (make demo; the default), paper (8 layers, d=512: App. G), or a JSON file; with "
                  "--resume not needed (the run's config.json), and if given it must have the run's architecture");
  sub->add_option(
         "--method", f->method,
         "arflow, or regennet: the ReGenNet-style conditional diffusion baseline (same trainer, data and "
         "budget; the recognizer trains with arflow recognizer train). Default arflow, with --resume the run's")
      ->check(CLI::IsMember({"arflow", "regennet"}));
  sub->add_option("--setting", f->setting,
                  "online (the default): causal mask, a frame sees only the past; offline: full attention. With "
                  "--resume: the run's")
      ->check(CLI::IsMember({"online", "offline"}));
  sub->add_option("--prediction", f->prediction,
                  "x1 (the default): G predicts the clean reaction (and x0); v: the velocity. With --resume: the run's")
      ->check(CLI::IsMember({"x1", "v"}));
  sub->add_option(
         "--condition", f->condition,
         "none (unconstrained; the default), or label: the action label joins the token z. With --resume: the run's")
      ->check(CLI::IsMember({"none", "label"}));
  sub->add_option("--steps", f->steps, "training steps (0 = the config's; with --resume the run's own end)")
      ->check(CLI::NonNegativeNumber);
  sub->add_option("--batch", f->batch,
                  "batch size (0 = the config's); with several processes the global batch, split evenly")
      ->check(CLI::NonNegativeNumber);
  sub->add_option("--lr", f->lr, "peak learning rate, AdamW with linear warm-up (0 = the config's)")
      ->check(CLI::NonNegativeNumber);
  sub->add_option(
         "--lr-decay-from", f->lr_decay_from,
         "from this step on, the learning rate falls along a half cosine to --lr-final x the peak at "
         "--steps (-1: constant to the end; not given (shown as -2): the config's, constant in the presets, or "
         "with --resume the run's own). With --resume, the decay can start where the run stopped")
      ->check(CLI::Range(int64_t{-1}, int64_t{2147483647}));
  sub->add_option("--lr-final", f->lr_final,
                  "the learning rate at --steps as a share of the peak, with --lr-decay-from (not given (shown as "
                  "-1): the config's, 0, or with --resume the run's own)")
      ->check(CLI::Range(0.0, 1.0));
  sub->add_option("--lambda-inter", f->lambda_inter,
                  "weight of the interaction loss L_inter (Eq. 6; the paper's 1). Not given (shown as -1): the "
                  "config's (small 0, paper 1)")
      ->check(CLI::NonNegativeNumber);
  sub->add_option("--lambda-place", f->lambda_place,
                  "weight of our placement loss, the mean squared FK joint distance in m^2 between the predicted and "
                  "the true reactor in the clip frame (docs/model.md; 0 = off). Not given (shown as -1): the "
                  "config's (small 1, paper 0)")
      ->check(CLI::NonNegativeNumber);
  sub->add_option(
         "--lambda-vel", f->lambda_vel,
         "weight of our velocity loss, the mean squared difference in (m/frame)^2 between the frame-to-frame moves "
         "of the predicted and the true reactor's FK joints: it penalises jitter, which the per-frame losses do not "
         "see (docs/model.md; 0 = off). Not given (shown as -1): the config's")
      ->check(CLI::NonNegativeNumber);
  sub->add_option("--lambda-acc", f->lambda_acc,
                  "weight of our acceleration loss, the mean squared difference in (m/frame^2)^2 between the second "
                  "differences of the predicted and the true reactor's FK joints: it costs the frame-to-frame shake "
                  "and not a slow offset (docs/model.md; 0 = off). Not given (shown as -1): the config's")
      ->check(CLI::NonNegativeNumber);
  sub->add_option("--lambda-plant", f->lambda_plant,
                  "weight of our planted-foot loss (MDM's foot-contact loss), the squared horizontal move in m^2 of "
                  "the predicted reactor's foot joints where the true reactor has that foot on the ground: it costs "
                  "foot skate (docs/model.md; 0 = off). Not given (shown as -1): the config's")
      ->check(CLI::NonNegativeNumber);
  sub->add_option("--motion-terms-from", f->motion_terms_from,
                  "--lambda-acc's and --lambda-plant's terms score only the samples whose flow time t is at least "
                  "this (1 - t for the x0 head's): near t = 0 the predicted reactor is a mean over the reactions "
                  "the actor allows (docs/model.md; 0 = every sample). Not given (shown as -1): the config's")
      ->check(CLI::Range(-1.0, 1.0));
  sub->add_option("--bridge-noise", f->bridge_noise,
                  "ours, not the paper's: the flow from actor to reactor carries a Brownian bridge's noise, "
                  "GAMMA sqrt(t (1 - t)) in normalised feature units, in training and in sampling alike, so that the "
                  "network learns a spread of reactions per actor (docs/model.md, 'The bridge path'; 0 = the paper's "
                  "straight path, x1-prediction only). Not given (shown as -1): the config's (0)")
      ->check(CLI::Range(-1.0, 10.0));
  sub->add_option("--bridge-correlation", f->bridge_correlation,
                  "ours: the correlation of --bridge-noise's noise from one frame to the next, in [0, 1), so that "
                  "the spread varies the reaction and does not shake it. Not given (shown as -1): the config's (0)")
      ->check(CLI::Range(-1.0, 0.999));
  sub->add_option("--init-from", f->init_from,
                  "fine-tune: start this fresh run from the sampling weights (the EMA's) and normalisation "
                  "statistics of run folder DIR, which must have this run's architecture; the steps count from 0 "
                  "and the optimizer starts anew (recorded in RUN/init_from.json). Not with --resume")
      ->check(CLI::ExistingDirectory);
  sub->add_option("--x0-joint-terms", f->x0_joint_terms,
                  "on: the placement and velocity losses also on the x0 head's predicted actor, which --reverse "
                  "reads (docs/model.md); off: on the reactor alone. Default: the config's")
      ->check(CLI::IsMember({"on", "off"}));
  sub->add_option("--vel-joints", f->vel_joints,
                  "the joints --lambda-vel's velocity loss sees: all 55, or root (the pelvis alone, where the "
                  "generated person's jitter starts: docs/model.md). Default: the config's (all)")
      ->check(CLI::IsMember({"all", "root"}));
  sub->add_option("--save-every", f->save_every, "checkpoint every N steps (0 = the config's)")
      ->check(CLI::NonNegativeNumber);
  sub->add_option("--origin", f->origin,
                  "whose first frame defines each training clip's frame (both persons at that person's first-frame "
                  "root, turned so that it faces +z): actor (sampling uses the actor's frame; the presets) or either "
                  "(the actor's or the reactor's at random per clip, so that --reverse, which uses the given "
                  "reactor's frame, is in distribution). Default: the config's")
      ->check(CLI::IsMember({"actor", "either"}));
  sub->add_option("--frame-owner-token", f->frame_owner_token,
                  "on: a learned embedding of whose first frame the clip frame is (the actor's, or with --origin "
                  "either the reactor's) joins the token z, so that the network knows which person stands at the "
                  "origin (docs/model.md; without it an either model's forward sampler can put the reactor on the "
                  "actor). Default: on with origin either, the config's otherwise")
      ->check(CLI::IsMember({"on", "off"}));
  sub->add_flag("--no-x0-head", f->no_x0_head,
                "train x1_hat alone, as the paper (no x0_hat head: no reverse generation for x1-prediction)");
  add_device_flag(sub, f->device);
  add_seed_flag(sub, f->seed, "fixes initialisation, data order and timesteps");
  sub->add_flag("--resume", f->resume,
                "continue RUN/model.pt exactly where it stopped, with RUN/config.json's settings (the flags it was "
                "started with need not be given again); a flag given changes its setting, except the architecture's");
  sub->add_flag("--skip-nonfinite", f->skip_nonfinite,
                "skip a step whose loss or gradient is NaN/Inf instead of stopping");
  add_skip_bad_flag(sub, f->skip_bad, "--data");
  add_smplx_flag(sub, f->smplx, "for the FK of the interaction loss");
  add_distributed_flags(sub, f->distributed);
  commands.push_back({sub, [f] { run_train(*f); }});
}

// arflow sample: the flags of SampleFlags, then run_sample.
void register_sample(CLI::App& app, Commands& commands) {
  auto f = std::make_shared<SampleFlags>();
  auto* sub =
      app.add_subcommand("sample", "Generate reactions to an actor (or, with --reverse, actions to a reaction)");
  sub->add_option("--model", f->model, "run folder written by arflow train")->required();
  sub->add_option(
         "--actor", f->actor,
         "the known person, at most the model's max_frames long (frames past its training clip length use untrained "
         "positions: a warning says so): pair .npy [T,56,6] (its actor is used), person .npy [T,56,3], a BVH of one "
         "person (SMPL-X joint names are read as they are; CMU, Mixamo, Biovision or SMPL names are retargeted to "
         "SMPL-X at 30 fps, as arflow retarget does), or .h5 with --key")
      ->required();
  sub->add_option("--key", f->key, "sequence key in an .h5 --actor");
  sub->add_option("--out", f->out, "output .npy: pair [T,56,6], or [K,T,56,6] with --count K")->required();
  add_sampling_flags(sub, f->sampling);
  sub->add_option("--count", f->count, "samples per actor, batched")->check(CLI::Range(1, 10000));
  sub->add_option("--label", f->label, "action label (0-based) for label-conditioned models");
  sub->add_flag("--reverse", f->reverse,
                "generate the actor from the reaction (a pair's reactor, whose actor channels are never read, or a "
                "person file), placed at the reactor's start");
  add_device_flag(sub, f->device);
  add_seed_flag(sub, f->seed, "fixes the random numbers of --beta: same seed, same output");
  add_smplx_flag(sub, f->smplx, "for the FK of guidance");
  add_role_flags(sub, f->roles, f->role_classifier,
                 "the given person (the pair's channels 0:3) may act or react; auto: a role classifier's state picks, "
                 "per frame, forward (it acts: generate the reaction) or reverse (it reacts: generate the action), "
                 "joined without a jump; forward / reverse: one direction; streamed, so any length");
  sub->add_option("--roles-out", f->roles_out,
                  "with --roles: also write the direction of each frame, .npy [T] int64 (0 forward, 1 reverse)");
  commands.push_back({sub, [f] { run_sample(*f); }});
}

// arflow pack: a run's EMA weights (or the mean of several checkpoints') as a run folder of its own (pack_run).
void register_pack(CLI::App& app, Commands& commands) {
  struct PackFlags {
    std::vector<std::string> models;
    std::string out;
  };
  auto f = std::make_shared<PackFlags>();
  auto* sub = app.add_subcommand("pack",
                                 "Write a trained run's sampling weights (EMA) as a small run folder of its own, "
                                 "without the optimizer state (how models/ is made)");
  sub->add_option("--model", f->models,
                  "run folder written by arflow train or arflow pack; give it several times (checkpoints of one "
                  "training run) to write the mean of their weights, element by element")
      ->required();
  sub->add_option("--out", f->out, "the new run folder: config.json and model.pt (created; must differ from --model)")
      ->required();
  commands.push_back({sub, [f] {
                        pack_run(f->models, f->out);
                        std::cerr << "arflow: wrote " << f->out << "/config.json and model.pt ("
                                  << std::filesystem::file_size(f->out + "/model.pt") << " bytes"
                                  << (f->models.size() > 1
                                          ? ", the mean of " + std::to_string(f->models.size()) + " runs' weights"
                                          : std::string())
                                  << ")\n";
                      }});
}

}  // namespace

void register_model_commands(CLI::App& app, Commands& commands) {
  register_train(app, commands);
  register_sample(app, commands);
  register_pack(app, commands);
}

}  // namespace arflow::cli
