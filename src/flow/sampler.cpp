#include "arflow/sampler.h"

#include "arflow/errors.h"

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

torch::Tensor sample(const Predictor& G, const torch::Tensor& x_start, const SamplerOptions& o) {
  torch::NoGradGuard no_grad;
  const auto grid = time_grid(o.steps);
  const bool forward = o.direction == Direction::Forward;
  auto x = x_start;
  for (int n = 0; n < o.steps; ++n) {
    StepState s;
    s.step = n;
    s.t = forward ? grid[n] : grid[o.steps - n];
    s.t_next = forward ? grid[n + 1] : grid[o.steps - n - 1];
    s.x_t = x;
    s.x_start = x_start;
    auto t = torch::full({x.size(0)}, s.t, x.options());
    std::tie(s.x1_hat, s.x0_hat) = predicted_endpoints(G(x, t), x, t, o);
    if (o.hook) {
      torch::AutoGradMode enable_grad(true);
      o.hook(s);
    }
    x = s.x_next.defined() ? s.x_next.detach() : reproject(s.x1_hat.detach(), s.x0_hat.detach(), s.t_next, o.sigma_min);  // Eq. 12
  }
  return x;
}

}  // namespace arflow
