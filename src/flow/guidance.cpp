#include "arflow/guidance.h"

#include <cmath>
#include <memory>
#include <sstream>

#include "arflow/errors.h"
#include "arflow/physics.h"

namespace arflow {

GuidanceKind parse_guidance(const std::string& name) {
  if (name == "none") return GuidanceKind::None;
  if (name == "re-guid") return GuidanceKind::ReGuid;
  if (name == "traditional") return GuidanceKind::Traditional;
  fail_field("guidance", "'" + name + "' is not one of none, re-guid, traditional");
}

std::string describe(const GuidanceOptions& o) {
  auto num = [](double v) {
    std::ostringstream s;
    s << v;
    return s.str();
  };
  std::string kind = o.kind == GuidanceKind::ReGuid        ? "re-guid"
                     : o.kind == GuidanceKind::Traditional ? "traditional"
                                                           : "none";
  std::string out = kind;
  if (o.kind != GuidanceKind::None) {
    out += " lambda_pene=" + num(o.lambda_pene) + " zeta=" + num(o.zeta) +
           " zeta_touch=" + num(o.zeta_touch < 0 ? o.zeta : o.zeta_touch);
    if (o.kind == GuidanceKind::ReGuid) out += " w=" + num(o.w);
    out += " lambda_foot=" + num(o.lambda_foot);
  }
  out += " beta=" + num(o.beta);
  if (o.beta > 0 && o.beta_correlation > 0) out += " beta_correlation=" + num(o.beta_correlation);
  if (!o.scale_by_step && o.active()) out += " per_step=whole";  // the paper's Alg. 2 (step_correction)
  return out;
}

void check_guidance(const GuidanceOptions& o) {
  auto in = [](double v, double lo, double hi) { return v >= lo && v <= hi; };  // false for NaN
  if (!in(o.lambda_pene, 0, 1e9)) fail_field("lambda_pene", "must be 0 or more, got " + std::to_string(o.lambda_pene));
  if (!in(o.lambda_foot, 0, 1e9)) fail_field("lambda_foot", "must be 0 or more, got " + std::to_string(o.lambda_foot));
  if (!in(o.zeta, 0, 1e9)) fail_field("zeta", "must be 0 or more, got " + std::to_string(o.zeta));
  if (!in(o.zeta_touch, -1, 1e9) || (o.zeta_touch < 0 && o.zeta_touch != -1))
    fail_field("zeta_touch", "must be 0 or more (or -1 for zeta's value), got " + std::to_string(o.zeta_touch));
  if (!in(o.w, 0, 1)) fail_field("w", "must be in [0, 1], got " + std::to_string(o.w));
  if (!in(o.beta, 0, 1)) fail_field("beta", "must be in [0, 1], got " + std::to_string(o.beta));
  if (!in(o.beta_correlation, 0, 1))
    fail_field("beta_correlation", "must be in [0, 1], got " + std::to_string(o.beta_correlation));
}

GuidanceLoss::GuidanceLoss(const Skeleton& skeleton, const torch::Tensor& known_raw, double zeta, double lambda_foot,
                           double zeta_touch)
    : skeleton_(skeleton), zeta_(zeta), lambda_foot_(lambda_foot), zeta_touch_(zeta_touch < 0 ? zeta : zeta_touch) {
  torch::NoGradGuard no_grad;
  skeleton_.rest_joints = skeleton.rest_joints.to(known_raw.device());
  known_joints_ = joints(known_raw);
  floor_ = foot_floor(known_joints_, true);
}

torch::Tensor GuidanceLoss::joints(const torch::Tensor& raw) const { return feature_joints(skeleton_, raw).joints; }

torch::Tensor GuidanceLoss::operator()(const torch::Tensor& generated_raw) const {
  auto j = joints(generated_raw);
  auto loss = penetration_loss(j, known_joints_, zeta_, zeta_touch_);
  if (lambda_foot_ > 0) loss = loss + lambda_foot_ * foot_slide_loss(j, floor_);
  return loss;
}

torch::Tensor GuidanceLoss::gradient(const torch::Tensor& generated_raw) const {
  const int64_t B = generated_raw.size(0), T = generated_raw.size(1);
  if (lambda_foot_ == 0 && generated_raw.device().is_cpu() && B * T <= kMostFramesInLoops) {  // a stream step: by hand
    torch::NoGradGuard no_grad;
    const auto raw = generated_raw.detach();
    const auto joint_grad = penetration_loss_gradient(joints(raw), known_joints_, zeta_, zeta_touch_);
    return feature_joints_vjp(skeleton_, raw.reshape({B * T, kNumRows, 6}), joint_grad.reshape({B * T, kNumJoints, 3}))
        .view_as(generated_raw);
  }
  // Autograd, also for a stream, which pushes its frames in LibTorch's inference mode (reactor.cpp):
  // off here, with copies of the inference tensors, which autograd may not record.
  c10::InferenceMode autograd_allowed(false);
  if (lambda_foot_ > 0) {
    auto raw = generated_raw.detach().clone().requires_grad_(true);
    return torch::autograd::grad({(*this)(raw)}, {raw})[0];
  }
  auto flat = generated_raw.detach().reshape({B * T, 1, kFeatureDim}).clone();
  auto grad = torch::zeros_like(flat);
  torch::Tensor frames;
  {
    torch::NoGradGuard no_grad;
    frames = penetration_frames(joints(generated_raw.detach()), known_joints_, std::max(zeta_, zeta_touch_))
                 .flatten()
                 .nonzero()
                 .squeeze(-1);
  }
  if (frames.size(0) == 0) return grad.view_as(generated_raw);
  auto near = flat.index_select(0, frames).requires_grad_(true);                          // [F',1,336]
  auto other = known_joints_.reshape({B * T, 1, kNumJoints, 3}).index_select(0, frames);  // [F',1,55,3]
  auto g = torch::autograd::grad({penetration_loss(joints(near), other, zeta_, zeta_touch_)}, {near})[0];
  return grad.index_copy_(0, frames, g).view_as(generated_raw);
}

torch::Tensor guided_endpoint(const torch::Tensor& x_hat, const GuidanceLoss& loss, const FeatureStats& stats,
                              double lambda) {
  auto grad = loss.gradient(denormalise(x_hat.detach(), stats));
  return x_hat - lambda * grad / stats.std.to(x_hat.device());  // Eq. 13: raw - lambda grad, normalised
}

torch::Tensor correlate_in_time(const torch::Tensor& xi, double rho, const torch::Tensor& previous) {
  if (xi.dim() != 3) fail("correlate_in_time", "noise must be [B,T,D], got " + c10::str(xi.sizes()));
  if (rho == 0) return xi;
  const double fresh = std::sqrt(1 - rho * rho);
  auto e = xi.clone();
  if (previous.defined()) e.select(1, 0).mul_(fresh).add_(previous.select(1, 0), rho);
  for (int64_t i = 1; i < e.size(1); ++i) e.select(1, i).mul_(fresh).add_(e.select(1, i - 1), rho);
  return e;
}

torch::Tensor correlated_normal(const torch::Tensor& like, const NoiseSource& source, double rho) {
  auto xi = source ? source(like) : correlate_in_time(torch::randn(like.sizes(), torch::kFloat32), rho);
  return xi.to(like.options());
}

torch::Tensor random_direction(const torch::Tensor& d, const NoiseSource& source, double rho) {
  auto noise = correlated_normal(d, source, rho);
  auto norm = [](const torch::Tensor& x) { return x.norm(2, -1, true); };
  return noise / norm(noise).clamp_min(1e-12) * norm(d);
}

namespace {

// The two endpoints of a step seen as the generated one and the known one.
struct Ends {
  torch::Tensor& generated;
  torch::Tensor& known;
};
Ends ends_of(StepState& s, Direction direction) {
  if (direction == Direction::Forward) return {s.x1_hat, s.x0_hat};
  return {s.x0_hat, s.x1_hat};
}

// Eq. 16-17 (or their mirror) from the step's endpoints.
torch::Tensor stochastic_next(const StepState& s, Direction direction, const GuidanceOptions& o, double beta,
                              double sigma_min) {
  if (direction == Direction::Forward) {
    auto d_mix =
        mixed_direction(s.x0_hat, s.x1_hat, random_direction(s.x0_hat - s.x1_hat, o.noise, o.beta_correlation), beta);
    return stochastic_reproject(s.x1_hat, s.x0_hat, d_mix, s.t_next, sigma_min);
  }
  auto d_mix =
      mixed_direction(s.x1_hat, s.x0_hat, random_direction(s.x1_hat - s.x0_hat, o.noise, o.beta_correlation), beta);
  return stochastic_reproject_reverse(s.x0_hat, d_mix, s.t_next, sigma_min);
}

}  // namespace

StepCorrection step_correction(const GuidanceOptions& o, double dt) {
  if (!o.scale_by_step) return {o.lambda_pene, o.w, o.beta};
  constexpr double kPaperStep = 1.0 / 5;  // the step of the paper's 5-step sampling (App. G)
  double share = dt / kPaperStep;
  if (std::abs(share - 1) < 1e-9) share = 1;  // a 5-step grid's (n+1)/5 - n/5 is 0.2 up to rounding
  return {o.lambda_pene * share, std::pow(o.w, share), std::min(1.0, o.beta * std::sqrt(share))};
}

GuidanceParts make_guidance(const GuidanceOptions& o, const Skeleton& skeleton, const FeatureStats& stats,
                            const SamplerOptions& sampler, const torch::Tensor& x_start) {
  check_guidance(o);
  GuidanceParts parts;
  if (!o.active()) return parts;
  const bool pushes = o.kind != GuidanceKind::None && o.lambda_pene > 0;
  std::shared_ptr<GuidanceLoss> loss;
  if (pushes)
    loss = std::make_shared<GuidanceLoss>(skeleton, denormalise(x_start, stats), o.zeta, o.lambda_foot, o.zeta_touch);
  const Direction direction = sampler.direction;
  const double sigma_min = sampler.sigma_min;
  auto through_g = std::make_shared<torch::Tensor>();  // traditional: grad_{x_t} L of this step

  if (o.kind == GuidanceKind::Traditional && pushes) {
    SamplerOptions endpoints = sampler;
    endpoints.hook = nullptr;
    parts.wrap_predictor = [loss, stats, endpoints, through_g](const Predictor& G) -> Predictor {
      return [G, loss, stats, endpoints, through_g](const torch::Tensor& x_t, const torch::Tensor& t) {
        torch::AutoGradMode enable_grad(true);
        auto x = x_t.detach().requires_grad_(true);
        auto p = G(x, t);
        auto [x1_hat, x0_hat] = predicted_endpoints(p, x, t, endpoints);
        auto generated = endpoints.direction == Direction::Forward ? x1_hat : x0_hat;
        *through_g =
            torch::autograd::grad({(*loss)(denormalise(generated, stats))}, {x})[0];  // Alg. 1 line 9, through G
        return Prediction{p.x1_hat.defined() ? p.x1_hat.detach() : p.x1_hat,
                          p.x0_hat.defined() ? p.x0_hat.detach() : p.x0_hat, p.v.defined() ? p.v.detach() : p.v};
      };
    };
  }

  parts.hook = [o, pushes, loss, stats, direction, sigma_min, through_g](StepState& s) {
    const auto c = step_correction(o, std::abs(s.t_next - s.t));
    if (o.kind == GuidanceKind::ReGuid) {
      auto e = ends_of(s, direction);
      if (pushes) e.generated = guided_endpoint(e.generated, *loss, stats, c.lambda_pene);  // Eq. 13
      e.known = corrected_start(e.known, s.x_start, c.w);                                   // Eq. 14
    }
    if (o.beta > 0) s.x_next = stochastic_next(s, direction, o, c.beta, sigma_min);  // Eq. 16-17
    if (o.kind == GuidanceKind::Traditional && pushes) {
      auto next =
          s.x_next.defined() ? s.x_next : reproject(s.x1_hat, s.x0_hat, s.t_next, sigma_min);  // Eq. 9 as Eq. 12
      // raw x -= lambda grad_raw L, on normalised features: the normalised gradient over std^2
      auto std2 = stats.std.to(next.device()).pow(2);
      s.x_next = next - c.lambda_pene * *through_g / std2;
    }
  };
  return parts;
}

}  // namespace arflow
