#include "arflow/pair_layout.h"
#include "arflow/train.h"

namespace arflow {

torch::Tensor normalise(const torch::Tensor& x, const FeatureStats& s) {
  return (x - s.mean.to(x.device())) / s.std.to(x.device());
}

torch::Tensor denormalise(const torch::Tensor& x, const FeatureStats& s) {
  return x * s.std.to(x.device()) + s.mean.to(x.device());
}

torch::Tensor flow_matching_loss(const torch::Tensor& prediction, const torch::Tensor& target, const torch::Tensor& mask) {
  auto m = mask.to(prediction.dtype()).unsqueeze(-1);                // [B,T,1]
  auto squared = (target - prediction).pow(2) * m;                   // Eq. 5
  return squared.sum() / (m.sum() * prediction.size(-1)).clamp_min(1);
}

namespace {
struct Relative {
  torch::Tensor theta, q, gamma;  // [B,T,55,3], [B,T,3,3], [B,T,3]
};
// theta/q/gamma of a reactor given the actor's root (pelvis position, root rotation, translation).
Relative relative_to_actor(const Skeleton& skeleton, const torch::Tensor& reactor, const torch::Tensor& actor_pelvis,
                           const torch::Tensor& actor_root, const torch::Tensor& actor_translation) {
  const auto shape = reactor.sizes();
  auto rt = features_to_rotations(reactor.reshape({shape[0], shape[1], kNumRows, 6}));
  auto fk = forward_kinematics(skeleton, rt.rotations, rt.translation);
  return {fk.joints - actor_pelvis.unsqueeze(-2),
          torch::matmul(actor_root.transpose(-1, -2), rt.rotations.select(-3, 0)),
          rt.translation - actor_translation};
}
}  // namespace

torch::Tensor interaction_loss(const Skeleton& skeleton, const torch::Tensor& x_0, const torch::Tensor& x_1,
                               const torch::Tensor& x1_hat, const torch::Tensor& mask) {
  const auto shape = x_0.sizes();
  torch::Tensor pelvis, root, translation;
  Relative truth;
  {
    torch::NoGradGuard no_grad;
    auto rt = features_to_rotations(x_0.reshape({shape[0], shape[1], kNumRows, 6}));
    pelvis = forward_kinematics(skeleton, rt.rotations, rt.translation).joints.select(-2, 0);
    root = rt.rotations.select(-3, 0);
    translation = rt.translation;
    truth = relative_to_actor(skeleton, x_1, pelvis, root, translation);
  }
  auto pred = relative_to_actor(skeleton, x1_hat, pelvis, root, translation);
  // Each term is a mean over its elements (joints x coordinates, 3x3 entries, xyz), as ReGenNet's
  // masked L2 losses, so that lambda_inter = 1 weighs it like L_fm.
  auto per_frame = (truth.theta - pred.theta).pow(2).mean({-1, -2}) + (truth.q - pred.q).pow(2).mean({-1, -2}) +
                   (truth.gamma - pred.gamma).pow(2).mean(-1);                     // [B,T]  Eq. 6
  auto m = mask.to(per_frame.dtype());
  return (per_frame * m).sum() / m.sum().clamp_min(1);
}

}  // namespace arflow
