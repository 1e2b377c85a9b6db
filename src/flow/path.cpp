#include "arflow/flow.h"

#include <algorithm>
#include <cmath>

#include "arflow/errors.h"

namespace arflow {

torch::Tensor expand_time(const torch::Tensor& t, const torch::Tensor& like) {
  if (t.dim() == 0) return t.to(like.dtype());
  auto shape = std::vector<int64_t>(like.dim(), 1);
  shape[0] = t.size(0);
  return t.to(like.dtype()).reshape(shape);
}

torch::Tensor interpolate(const torch::Tensor& x_0, const torch::Tensor& x_1, const torch::Tensor& t,
                          double sigma_min) {
  auto T = expand_time(t, x_1);
  return T * x_1 + (1 - (1 - sigma_min) * T) * x_0;  // Eq. 4
}

torch::Tensor bridge_interpolate(const torch::Tensor& x_0, const torch::Tensor& x_1, const torch::Tensor& t,
                                 double sigma_min, double gamma, const torch::Tensor& z) {
  if (gamma == 0) return interpolate(x_0, x_1, t, sigma_min);
  auto T = expand_time(t, x_1);
  return interpolate(x_0, x_1, t, sigma_min) + gamma * (T * (1 - T)).sqrt() * z;  // Eq. 4 + the bridge's noise
}

double bridge_step_std(double gamma, double r, double r_next) {
  if (gamma == 0 || r <= 0) return 0;
  return gamma * std::sqrt(std::max(0.0, (r - r_next) * r_next / r));  // the Brownian bridge's posterior
}

torch::Tensor target_velocity(const torch::Tensor& x_0, const torch::Tensor& x_1, double sigma_min) {
  return x_1 - (1 - sigma_min) * x_0;  // Eq. 19
}

torch::Tensor velocity_from_x1(const torch::Tensor& x1_hat, const torch::Tensor& x_t, const torch::Tensor& t,
                               double sigma_min) {
  auto T = expand_time(t, x_t);
  return (x1_hat - (1 - sigma_min) * x_t) / (1 - (1 - sigma_min) * T);  // Eq. 7 / 21
}

torch::Tensor x1_from_velocity(const torch::Tensor& v, const torch::Tensor& x_t, const torch::Tensor& t,
                               double sigma_min) {
  auto T = expand_time(t, x_t);
  return (1 - sigma_min) * x_t + (1 - (1 - sigma_min) * T) * v;  // Eq. 23
}

torch::Tensor x0_from_x1(const torch::Tensor& x1_hat, const torch::Tensor& x_t, const torch::Tensor& t,
                         double sigma_min) {
  auto T = expand_time(t, x_t);
  return x1_hat + (x_t - (1 + sigma_min * T) * x1_hat) / (1 - (1 - sigma_min) * T);  // Eq. 11
}

torch::Tensor x0_from_velocity(const torch::Tensor& v, const torch::Tensor& x_t, const torch::Tensor& t) {
  return x_t - expand_time(t, x_t) * v;  // Eq. 4 - t * Eq. 19
}

torch::Tensor x1_from_x0(const torch::Tensor& x0_hat, const torch::Tensor& x_t, const torch::Tensor& t,
                         double sigma_min) {
  auto T = expand_time(t, x_t);
  return (x_t - (1 - (1 - sigma_min) * T) * x0_hat) / T;  // Eq. 4 solved for x_1
}

torch::Tensor euler_step_x1(const torch::Tensor& x_t, const torch::Tensor& x1_hat, double t, double t_next,
                            double sigma_min) {
  const double den = 1 - (1 - sigma_min) * t;
  return (1 - (1 - sigma_min) * t_next) / den * x_t + (t_next - t) / den * x1_hat;  // Eq. 9 / 24
}

torch::Tensor euler_step_v(const torch::Tensor& x_t, const torch::Tensor& v, double t, double t_next) {
  return x_t + (t_next - t) * v;  // Eq. 8
}

torch::Tensor reproject(const torch::Tensor& x1_hat, const torch::Tensor& x0_hat, double t_next, double sigma_min) {
  return t_next * x1_hat + (1 - (1 - sigma_min) * t_next) * x0_hat;  // Eq. 12
}

torch::Tensor corrected_start(const torch::Tensor& x0_hat, const torch::Tensor& x_0, double w) {
  return w * x0_hat + (1 - w) * x_0;  // Eq. 14
}

torch::Tensor mixed_direction(const torch::Tensor& x0_star, const torch::Tensor& x1_prime,
                              const torch::Tensor& d_random, double beta) {
  auto d = x0_star - x1_prime;
  return d + beta * (d_random - d);  // Eq. 16
}

torch::Tensor stochastic_reproject(const torch::Tensor& x1_prime, const torch::Tensor& x0_star,
                                   const torch::Tensor& d_mix, double t_next, double sigma_min) {
  return x1_prime + (1 - t_next) * d_mix + sigma_min * t_next * x0_star;  // Eq. 17
}

torch::Tensor stochastic_reproject_reverse(const torch::Tensor& x0_prime, const torch::Tensor& d_mix, double t_next,
                                           double sigma_min) {
  return x0_prime + t_next * d_mix + sigma_min * t_next * x0_prime;  // mirror of Eq. 17
}

std::vector<double> time_grid(int steps) {
  if (steps < 1) fail("sampler", "the number of steps must be at least 1");
  std::vector<double> grid(steps + 1);
  for (int n = 0; n <= steps; ++n) grid[n] = double(n) / steps;
  return grid;
}

}  // namespace arflow
