#include "arflow/flow.h"

#include "arflow/errors.h"

namespace arflow {

torch::Tensor expand_time(const torch::Tensor& t, const torch::Tensor& like) {
  if (t.dim() == 0) return t.to(like.dtype());
  auto shape = std::vector<int64_t>(like.dim(), 1);
  shape[0] = t.size(0);
  return t.to(like.dtype()).reshape(shape);
}

torch::Tensor interpolate(const torch::Tensor& x_0, const torch::Tensor& x_1, const torch::Tensor& t, double sigma_min) {
  auto T = expand_time(t, x_1);
  return T * x_1 + (1 - (1 - sigma_min) * T) * x_0;  // Eq. 4
}

torch::Tensor target_velocity(const torch::Tensor& x_0, const torch::Tensor& x_1, double sigma_min) {
  return x_1 - (1 - sigma_min) * x_0;  // Eq. 19
}

torch::Tensor velocity_from_x1(const torch::Tensor& x1_hat, const torch::Tensor& x_t, const torch::Tensor& t, double sigma_min) {
  auto T = expand_time(t, x_t);
  return (x1_hat - (1 - sigma_min) * x_t) / (1 - (1 - sigma_min) * T);  // Eq. 7 / 21
}

torch::Tensor x1_from_velocity(const torch::Tensor& v, const torch::Tensor& x_t, const torch::Tensor& t, double sigma_min) {
  auto T = expand_time(t, x_t);
  return (1 - sigma_min) * x_t + (1 - (1 - sigma_min) * T) * v;  // Eq. 23
}

torch::Tensor x0_from_x1(const torch::Tensor& x1_hat, const torch::Tensor& x_t, const torch::Tensor& t, double sigma_min) {
  auto T = expand_time(t, x_t);
  return x1_hat + (x_t - (1 + sigma_min * T) * x1_hat) / (1 - (1 - sigma_min) * T);  // Eq. 11
}

torch::Tensor x1_from_x0(const torch::Tensor& x0_hat, const torch::Tensor& x_t, const torch::Tensor& t, double sigma_min) {
  auto T = expand_time(t, x_t);
  return (x_t - (1 - (1 - sigma_min) * T) * x0_hat) / T;  // Eq. 4 solved for x_1
}

torch::Tensor euler_step_x1(const torch::Tensor& x_t, const torch::Tensor& x1_hat, double t, double t_next, double sigma_min) {
  const double den = 1 - (1 - sigma_min) * t;
  return (1 - (1 - sigma_min) * t_next) / den * x_t + (t_next - t) / den * x1_hat;  // Eq. 9 / 24
}

torch::Tensor euler_step_v(const torch::Tensor& x_t, const torch::Tensor& v, double t, double t_next) {
  return x_t + (t_next - t) * v;  // Eq. 8
}

torch::Tensor reproject(const torch::Tensor& x1_hat, const torch::Tensor& x0_hat, double t_next, double sigma_min) {
  return t_next * x1_hat + (1 - (1 - sigma_min) * t_next) * x0_hat;  // Eq. 12
}

std::vector<double> time_grid(int steps) {
  if (steps < 1) fail("sampler", "the number of steps must be at least 1");
  std::vector<double> grid(steps + 1);
  for (int n = 0; n <= steps; ++n) grid[n] = double(n) / steps;
  return grid;
}

torch::Tensor sample_forward(const Predictor& G, const torch::Tensor& x_0, int steps, PredictionType type, double sigma_min) {
  torch::NoGradGuard no_grad;
  const auto grid = time_grid(steps);
  auto x = x_0;
  for (int n = 0; n < steps; ++n) {
    auto t = torch::full({x.size(0)}, grid[n], x.options());
    auto p = G(x, t);
    x = type == PredictionType::X1 ? euler_step_x1(x, p.x1_hat, grid[n], grid[n + 1], sigma_min)
                                   : euler_step_v(x, p.v, grid[n], grid[n + 1]);
  }
  return x;
}

torch::Tensor sample_reverse(const Predictor& G, const torch::Tensor& x_1, int steps, PredictionType type, double sigma_min) {
  torch::NoGradGuard no_grad;
  const auto grid = time_grid(steps);
  auto x = x_1;
  for (int n = steps; n > 0; --n) {  // t_n = grid[n] > 0 at every evaluation
    auto t = torch::full({x.size(0)}, grid[n], x.options());
    auto p = G(x, t);
    if (type == PredictionType::V) {
      x = euler_step_v(x, p.v, grid[n], grid[n - 1]);
    } else {
      if (!p.x0_hat.defined()) fail("sampler", "reverse generation needs a model with the x0_hat head");
      x = reproject(x1_from_x0(p.x0_hat, x, t, sigma_min), p.x0_hat, grid[n - 1], sigma_min);
    }
  }
  return x;
}

}  // namespace arflow
