// ARFlow's losses (Eq. 5, 6) and the ARFlow training method the loop runs.
#include "arflow/errors.h"
#include "arflow/flow.h"
#include "arflow/guidance.h"  // correlate_in_time
#include "arflow/model.h"
#include "arflow/pair_layout.h"
#include "arflow/physics.h"
#include "arflow/train.h"
#include "baseline.h"
#include "diffusion.h"
#include <ATen/CPUGeneratorImpl.h>

namespace arflow {

torch::Tensor flow_matching_loss(const torch::Tensor& prediction, const torch::Tensor& target,
                                 const torch::Tensor& mask) {
  auto m = mask.to(prediction.dtype()).unsqueeze(-1);  // [B,T,1]
  auto squared = (target - prediction).pow(2) * m;     // Eq. 5
  return squared.sum() / (m.sum() * prediction.size(-1)).clamp_min(1);
}

torch::Tensor per_sample_random(const torch::Tensor& seeds, uint64_t stream, at::IntArrayRef tail, Draw draw,
                                const torch::Device& device) {
  const auto cpu_seeds = seeds.to(torch::kCPU).contiguous();
  const int64_t B = cpu_seeds.size(0);
  std::vector<torch::Tensor> rows;
  rows.reserve(B);
  for (int64_t i = 0; i < B; ++i) {
    auto generator = at::make_generator<at::CPUGeneratorImpl>(
        mix_seeds(static_cast<uint64_t>(cpu_seeds[i].item<int64_t>()), stream));
    rows.push_back(draw == Draw::Uniform ? torch::rand(tail, generator, torch::kFloat32)
                                         : torch::randn(tail, generator, torch::kFloat32));
  }
  return torch::stack(rows).to(device);  // the CPU generator: the same numbers on any device
}

torch::Tensor safe_norm(const torch::Tensor& v, double eps) { return (v.pow(2).sum(-1) + eps * eps).sqrt() - eps; }

namespace {

// What L_inter reads of one person: features [B,T,336] ->
struct InteractionState {
  torch::Tensor joints;       // [B,T,55,3] FK joints relative to the person's own pelvis
  torch::Tensor root;         // [B,T,3,3] root (global orientation) rotation
  torch::Tensor translation;  // [B,T,3] root translation
};
InteractionState interaction_state(const Skeleton& skeleton, const torch::Tensor& features) {
  const auto p = feature_joints(skeleton, features);
  return {p.joints - p.joints.narrow(-2, 0, 1), p.rt.rotations.select(-3, 0), p.rt.translation};
}

// Rotation angle of R: [...,3,3] -> [...] in [0, pi], as atan2(|w|, tr R - 1) with w the axis
// vector of R - R^T (|w| = 2 sin angle, tr R - 1 = 2 cos angle): unlike acos((tr R - 1) / 2) its
// gradient is finite at 0 and pi (safe_norm at w = 0; atan2 is smooth away from (0, 0)).
torch::Tensor rotation_angle(const torch::Tensor& R) {
  auto e = [&](int i, int j) { return R.select(-2, i).select(-1, j); };
  auto w = torch::stack({e(2, 1) - e(1, 2), e(0, 2) - e(2, 0), e(1, 0) - e(0, 1)}, -1);
  auto trace = e(0, 0) + e(1, 1) + e(2, 2);
  return torch::atan2(safe_norm(w), trace - 1);
}

// The scalars of a pair that L_inter compares: per-joint distances [B,T,55], relative root angle
// [B,T], translation distance [B,T].
struct PairScalars {
  torch::Tensor joint_distance, root_angle, translation_distance;
};
PairScalars pair_scalars(const InteractionState& actor, const InteractionState& reactor) {
  return {safe_norm(actor.joints - reactor.joints),
          rotation_angle(torch::matmul(actor.root.transpose(-1, -2), reactor.root)),
          safe_norm(actor.translation - reactor.translation)};
}

// Masked mean of |a - b|^2 over the real frames (mask [B,T]) and any trailing dims of a: [B,T,...].
torch::Tensor masked_mse(const torch::Tensor& a, const torch::Tensor& b, const torch::Tensor& mask) {
  auto squared = (a - b).pow(2);
  const int64_t per_frame = squared.numel() / std::max<int64_t>(squared.size(0) * squared.size(1), 1);
  auto m = mask.to(squared.dtype()).reshape({mask.size(0), mask.size(1)});
  auto summed = squared.reshape({squared.size(0), squared.size(1), -1}).sum(-1);
  return (summed * m).sum() / (m.sum() * per_frame).clamp_min(1);
}

}  // namespace

InteractionTerms interaction_loss(const Skeleton& skeleton, const torch::Tensor& x_0, const torch::Tensor& x_1,
                                  const torch::Tensor& x1_hat, const torch::Tensor& mask) {
  const auto actor = interaction_state(skeleton, x_0);
  const auto truth = pair_scalars(actor, interaction_state(skeleton, x_1));
  const auto pred = pair_scalars(actor, interaction_state(skeleton, x1_hat));
  return {masked_mse(truth.joint_distance, pred.joint_distance, mask),               // Eq. 6, body
          masked_mse(truth.root_angle, pred.root_angle, mask),                       // Eq. 6, orientation
          masked_mse(truth.translation_distance, pred.translation_distance, mask)};  // Eq. 6, translation
}

namespace {

// The two joint terms of a predicted person against the true one: FK joints [B,T,55,3], mask [B,T].
// masked_mse averages the 3 coordinates too, hence the 3.
torch::Tensor joint_placement(const torch::Tensor& truth, const torch::Tensor& predicted, const torch::Tensor& mask) {
  return 3 * masked_mse(truth, predicted, mask);
}

// The d-th difference along time of frame i (d = 1: the move into it, d = 2: its acceleration) is
// frame i's (the first d frames have none), and only a difference over d + 1 real frames counts;
// the mean is per real frame, as every other term's, so that shards weighted by their frame shares
// sum to the whole batch's loss (data-parallel training).
// truth, predicted: [B,T,55,3]; root_only: the pelvis alone (TrainConfig::vel_joints "root");
// scored: [B] 1 for the samples the term scores, 0 for the others (their frames still count in the
// mean's denominator; undefined: all).
torch::Tensor joint_difference(const torch::Tensor& truth_joints, const torch::Tensor& predicted_joints,
                               const torch::Tensor& mask, int order, bool root_only, const torch::Tensor& scored = {}) {
  auto seen = [root_only](const torch::Tensor& j) { return root_only ? j.narrow(2, 0, 1) : j; };  // [B,T,J,3]
  auto truth = seen(truth_joints), predicted = seen(predicted_joints);
  const int64_t T = truth.size(1);
  if (T <= order) return (predicted * 0).sum();
  auto real = mask.to(torch::kBool);
  for (int d = 0; d < order; ++d) {  // after d + 1 rounds: [B,T-d-1,...], frame i + d + 1's difference
    const int64_t n = truth.size(1) - 1;
    auto step = [n](const torch::Tensor& j) { return j.narrow(1, 1, n) - j.narrow(1, 0, n); };
    truth = step(truth);
    predicted = step(predicted);
    real = real.narrow(1, 1, n) & real.narrow(1, 0, n);  // all of its frames real
  }
  auto counted = real.to(predicted.dtype());  // [B,T-order]
  if (scored.defined()) counted = counted * scored.to(counted.dtype()).unsqueeze(-1);
  auto error = (predicted - truth) * counted.unsqueeze(-1).unsqueeze(-1);
  auto per_frame = torch::cat({torch::zeros_like(error.narrow(1, 0, 1)).expand({-1, order, -1, -1}), error}, 1);
  return 3 * masked_mse(per_frame, torch::zeros_like(per_frame), mask);  // [B,T,J,3] -> mean per real frame
}

// The horizontal moves of the predicted person's foot joints where the true person plants that
// foot (in contact, physics.h foot_contacts, in both frames of the move): squared, m^2, summed over
// the four foot joints and averaged per real frame (MDM's foot-contact term, with the contacts the
// skate metric uses). The floor is the true person's lowest foot height over its real frames.
// truth, predicted: [B,T,55,3]; scored as joint_difference's.
torch::Tensor planted_slide(const torch::Tensor& truth_joints, const torch::Tensor& predicted_joints,
                            const torch::Tensor& mask, const torch::Tensor& scored = {}) {
  const int64_t T = truth_joints.size(1);
  if (T < 2) return (predicted_joints * 0).sum();
  auto real = mask.to(torch::kBool);  // [B,T]
  const auto truth = truth_joints.detach();
  auto steps = foot_steps(predicted_joints, foot_floor(truth, false, real), truth);  // [B,T-1,4,3], [B,T-1,4]
  auto both = steps.both & (real.narrow(1, 1, T - 1) & real.narrow(1, 0, T - 1)).unsqueeze(-1);
  auto slide = (steps.move.pow(2).sum(-1) * both.to(steps.move.dtype())).sum(-1);  // [B,T-1]
  if (scored.defined()) slide = slide * scored.to(slide.dtype()).unsqueeze(-1);
  auto m = mask.to(slide.dtype());
  return slide.sum() / m.sum().clamp_min(1);
}

}  // namespace

torch::Tensor placement_loss(const Skeleton& skeleton, const torch::Tensor& x_1, const torch::Tensor& x1_hat,
                             const torch::Tensor& mask) {
  return joint_placement(feature_joints(skeleton, x_1).joints, feature_joints(skeleton, x1_hat).joints, mask);
}

torch::Tensor velocity_loss(const Skeleton& skeleton, const torch::Tensor& x, const torch::Tensor& x_hat,
                            const torch::Tensor& mask, bool root_only) {
  return joint_difference(feature_joints(skeleton, x).joints, feature_joints(skeleton, x_hat).joints, mask, 1,
                          root_only);
}

torch::Tensor acceleration_loss(const Skeleton& skeleton, const torch::Tensor& x, const torch::Tensor& x_hat,
                                const torch::Tensor& mask) {
  return joint_difference(feature_joints(skeleton, x).joints, feature_joints(skeleton, x_hat).joints, mask, 2, false);
}

torch::Tensor planted_foot_loss(const Skeleton& skeleton, const torch::Tensor& x, const torch::Tensor& x_hat,
                                const torch::Tensor& mask) {
  return planted_slide(feature_joints(skeleton, x).joints, feature_joints(skeleton, x_hat).joints, mask);
}

namespace {

// The streams of per_sample_random a loss draws from.
constexpr uint64_t kTimeStream = 1, kLabelDropStream = 2, kNoiseStream = 3, kBridgeStream = 4;

// out.total += lambda_place L_place + lambda_vel L_vel + lambda_acc L_acc + lambda_plant L_plant of a
// predicted person against the true one (raw features [B,T,336]), logged as l_place<suffix>,
// l_vel<suffix>, l_acc<suffix>, l_plant<suffix>; nothing for weights of 0. certainty: [B] how much
// of the predicted person the sample's input shows (t for x1_hat, 1 - t for x0_hat; undefined: all):
// L_acc and L_plant score the samples whose certainty is at least train.motion_terms_from.
void add_joint_terms(LossTerms& out, const Skeleton& skeleton, const TrainConfig& c, const torch::Tensor& truth,
                     const torch::Tensor& predicted, const torch::Tensor& mask, const std::string& suffix,
                     const torch::Tensor& certainty) {
  if (c.lambda_place <= 0 && c.lambda_vel <= 0 && c.lambda_acc <= 0 && c.lambda_plant <= 0) return;
  const auto joints = feature_joints(skeleton, truth).joints, joints_hat = feature_joints(skeleton, predicted).joints;
  auto add = [&](double weight, const char* name, const torch::Tensor& term) {
    out.total = out.total + weight * term;
    out.parts.push_back({name + suffix, term});
  };
  if (c.lambda_place > 0) add(c.lambda_place, "l_place", joint_placement(joints, joints_hat, mask));
  if (c.lambda_vel > 0)
    add(c.lambda_vel, "l_vel", joint_difference(joints, joints_hat, mask, 1, c.vel_joints == "root"));
  torch::Tensor scored;  // [B] or undefined: all
  if (certainty.defined() && c.motion_terms_from > 0) scored = certainty >= c.motion_terms_from;
  if (c.lambda_acc > 0) add(c.lambda_acc, "l_acc", joint_difference(joints, joints_hat, mask, 2, false, scored));
  if (c.lambda_plant > 0) add(c.lambda_plant, "l_plant", planted_slide(joints, joints_hat, mask, scored));
}

// out.total += the joint terms of the predicted reactor x1_hat (and of the predicted actor x0_hat,
// where the model has the x0 head: reverse generation reads it) + lambda_inter L_inter (Eq. 6) of
// x1_hat: raw features [B,T,336] (x0_hat undefined without the head), with their terms logged.
void add_interaction_loss(LossTerms& out, const Skeleton& skeleton, const TrainConfig& c, const Batch& b,
                          const torch::Tensor& x1_hat, const torch::Tensor& x0_hat = {}, const torch::Tensor& t = {}) {
  add_joint_terms(out, skeleton, c, b.x_1, x1_hat, b.mask, "", t);
  if (x0_hat.defined() && c.x0_joint_terms)
    add_joint_terms(out, skeleton, c, b.x_0, x0_hat, b.mask, "_x0", t.defined() ? 1 - t : t);
  const double lambda_inter = c.lambda_inter;
  if (lambda_inter <= 0) return;
  auto inter = interaction_loss(skeleton, b.x_0, b.x_1, x1_hat, b.mask);
  out.total = out.total + lambda_inter * inter.total();
  out.parts.insert(out.parts.end(), {{"l_inter", inter.total()},
                                     {"l_inter_body", inter.body},
                                     {"l_inter_orient", inter.orient},
                                     {"l_inter_transl", inter.transl}});
}

class ARFlowMethod : public TrainingMethod {
 public:
  ARFlowMethod(Config config, Skeleton skeleton) : config_(std::move(config)), skeleton_(std::move(skeleton)) {}

  std::shared_ptr<torch::nn::Module> make_network() const override { return ARFlowNet(config_.model).ptr(); }

  LossTerms loss(torch::nn::Module& module, const Batch& b, const FeatureStats& stats) const override {
    auto& net = static_cast<ARFlowNetImpl&>(module);
    const double s = config_.sigma_min;
    auto x_0 = normalise(b.x_0, stats), x_1 = normalise(b.x_1, stats);
    auto t = per_sample_random(b.sample_seeds, kTimeStream, {}, Draw::Uniform, x_0.device());
    torch::Tensor z;  // [B,T,D] the bridge's noise, correlated along time (undefined without a bridge)
    if (config_.bridge_noise > 0)
      z = correlate_in_time(
              per_sample_random(b.sample_seeds, kBridgeStream, {x_1.size(1), x_1.size(2)}, Draw::Normal, torch::kCPU),
              config_.bridge_correlation)
              .to(x_1.device());
    auto x_t = bridge_interpolate(x_0, x_1, t, s, config_.bridge_noise, z);  // Eq. 4 (+ the bridge's noise)
    torch::Tensor labels;
    if (config_.model.num_classes > 0) {
      labels = b.labels.clone();
      labels.masked_fill_(per_sample_random(b.sample_seeds, kLabelDropStream, {}, Draw::Uniform, labels.device()) <
                              config_.train.label_dropout,
                          -1);
    }
    auto p = net.forward(x_t, t, labels, b.mask, b.owners);  // padding frames are hidden from every token
    torch::Tensor fm, x1_hat, x0_hat;
    if (config_.model.predict_v) {
      fm = flow_matching_loss(p.v, target_velocity(x_0, x_1, s), b.mask);
      x1_hat = x1_from_velocity(p.v, x_t, t, s);  // Eq. 23
    } else {
      fm = flow_matching_loss(p.x1_hat, x_1, b.mask);  // Eq. 5
      if (p.x0_hat.defined()) fm = fm + flow_matching_loss(p.x0_hat, x_0, b.mask);
      x1_hat = p.x1_hat;
      if (p.x0_hat.defined()) x0_hat = denormalise(p.x0_hat, stats);
    }
    LossTerms out{fm, {{"l_fm", fm}}};
    add_interaction_loss(out, skeleton_, config_.train, b, denormalise(x1_hat, stats), x0_hat, t);
    return out;
  }

 private:
  Config config_;
  Skeleton skeleton_;
};

// The diffusion baseline (baseline.h): x0-prediction of the noised reactor given the clean actor,
// masked MSE on the clean reactor plus lambda_inter L_inter, as ReGenNet's training_losses.
class RegenNetMethod : public TrainingMethod {
 public:
  RegenNetMethod(Config config, Skeleton skeleton)
      : config_(std::move(config)), skeleton_(std::move(skeleton)), schedule_(cosine_schedule()) {}

  std::shared_ptr<torch::nn::Module> make_network() const override { return RegenNet(config_.model).ptr(); }

  LossTerms loss(torch::nn::Module& module, const Batch& b, const FeatureStats& stats) const override {
    auto& net = static_cast<RegenNetImpl&>(module);
    auto x_0 = normalise(b.x_0, stats), x_1 = normalise(b.x_1, stats);
    const int64_t K = schedule_.timesteps.size();  // uniform timesteps
    auto k = (per_sample_random(b.sample_seeds, kTimeStream, {}, Draw::Uniform, torch::kCPU) * K)
                 .to(torch::kLong)
                 .clamp_max(K - 1);
    auto noise =
        per_sample_random(b.sample_seeds, kNoiseStream, {x_1.size(1), x_1.size(2)}, Draw::Normal, x_1.device());
    auto x_t = diffuse(schedule_, x_1, k, noise);
    auto x1_hat = net.forward(x_t, x_0, k, b.mask);
    auto reconstruction = flow_matching_loss(x1_hat, x_1, b.mask);  // the same masked MSE as Eq. 5
    LossTerms out{reconstruction, {{"l_x0", reconstruction}}};
    add_interaction_loss(out, skeleton_, config_.train, b, denormalise(x1_hat, stats));
    return out;
  }

 private:
  Config config_;
  Skeleton skeleton_;
  DiffusionSchedule schedule_;
};

}  // namespace

std::unique_ptr<TrainingMethod> make_regennet_method(const Config& config, const Skeleton& skeleton) {
  if (config.model.num_classes > 0)
    fail_field("condition", "the regennet baseline is unconstrained (as ReGenNet's unconstrained runs)");
  return std::make_unique<RegenNetMethod>(config, skeleton);
}

std::unique_ptr<TrainingMethod> make_arflow_method(const Config& config, const Skeleton& skeleton) {
  return std::make_unique<ARFlowMethod>(config, skeleton);
}

}  // namespace arflow
