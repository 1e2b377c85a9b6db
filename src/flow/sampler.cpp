#include "arflow/sampler.h"

#include "arflow/errors.h"
#include "arflow/guidance.h"  // correlate_in_time

namespace arflow {

std::pair<torch::Tensor, torch::Tensor> predicted_endpoints(const Prediction& p, const torch::Tensor& x_t,
                                                            const torch::Tensor& t, const SamplerOptions& o) {
  if (o.prediction == PredictionType::V) {
    if (!p.v.defined()) fail("sampler", "a v-prediction sampler needs G's v");
    return {x1_from_velocity(p.v, x_t, t, o.sigma_min), x0_from_velocity(p.v, x_t, t)};  // Eq. 23; Eq. 4 - t Eq. 19
  }
  if (!p.x1_hat.defined()) fail("sampler", "an x1-prediction sampler needs G's x1_hat");
  if (o.direction == Direction::Reverse) {
    if (!p.x0_hat.defined()) fail("sampler", "reverse generation needs a model with the x0_hat head (model.x0_head)");
    return {x1_from_x0(p.x0_hat, x_t, t, o.sigma_min), p.x0_hat};  // mirror of Eq. 11
  }
  if (o.x0_from_head) {
    if (!p.x0_hat.defined()) fail("sampler", "x0 from the head needs a model with the x0_hat head (model.x0_head)");
    return {p.x1_hat, p.x0_hat};
  }
  return {p.x1_hat, x0_from_x1(p.x1_hat, x_t, t, o.sigma_min)};  // Eq. 11
}

std::pair<double, double> step_times(int n, const SamplerOptions& o) {
  const auto grid = time_grid(o.steps);
  if (o.direction == Direction::Forward) return {grid[n], grid[n + 1]};
  return {grid[o.steps - n], grid[o.steps - n - 1]};
}

namespace {
// bridge_step_std at this step, with r the flow time left to the generated endpoint.
double step_bridge_std(const StepState& s, const SamplerOptions& o) {
  const bool forward = o.direction == Direction::Forward;
  return bridge_step_std(o.bridge, forward ? 1 - s.t : s.t, forward ? 1 - s.t_next : s.t_next);
}
}  // namespace

torch::Tensor advance(const Prediction& p, StepState& s, const SamplerOptions& o) {
  auto t = torch::full({s.x_t.size(0)}, s.t, s.x_t.options());
  std::tie(s.x1_hat, s.x0_hat) = predicted_endpoints(p, s.x_t, t, o);
  if (o.hook) {
    torch::AutoGradMode enable_grad(true);
    o.hook(s);
  }
  auto next = s.x_next.defined() ? s.x_next.detach()
                                 : reproject(s.x1_hat.detach(), s.x0_hat.detach(), s.t_next, o.sigma_min);  // Eq. 12
  if (step_bridge_std(s, o) == 0) return next;  // the paper's path, or the bridge's last step: nothing to add
  return next + bridge_noise(next, s, o);
}

torch::Tensor bridge_noise(const torch::Tensor& like, const StepState& s, const SamplerOptions& o) {
  const double std = step_bridge_std(s, o);
  if (std == 0) return torch::zeros_like(like);  // no bridge, or the last step: nothing drawn
  return std * correlated_normal(like, o.bridge_noise, o.bridge_correlation);
}

torch::Tensor sample(const Predictor& G, const torch::Tensor& x_start, const SamplerOptions& o) {
  torch::NoGradGuard no_grad;
  auto x = x_start;
  for (int n = 0; n < o.steps; ++n) {
    StepState s;
    s.step = n;
    std::tie(s.t, s.t_next) = step_times(n, o);
    s.x_t = x;
    s.x_start = x_start;
    x = advance(G(x, torch::full({x.size(0)}, s.t, x.options())), s, o);
  }
  return x;
}

}  // namespace arflow
