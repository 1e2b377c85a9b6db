#pragma once
// The action -> reaction flow (paper §3.1, App. A): each equation is one function (the sampler
// that runs them is sampler.h); t broadcasts from [B] (or a scalar) against x: [B,T,D].
// Direction: t = 0 is the actor x_0, t = 1 the reactor x_1 (docs/model.md).
#include <vector>

#include <torch/torch.h>

#include "arflow/prediction.h"  // Prediction, Predictor: what the sampler gets from the network

namespace arflow {

// t: [B] -> [B,1,1] (or a 0-dim tensor unchanged), ready to broadcast against [B,T,D].
torch::Tensor expand_time(const torch::Tensor& t, const torch::Tensor& like);

// Eq. 4 / 18: x_t = t x_1 + (1 - (1 - sigma_min) t) x_0
torch::Tensor interpolate(const torch::Tensor& x_0, const torch::Tensor& x_1, const torch::Tensor& t, double sigma_min);
// The bridge path (ours, issue #49 item 2; not the paper's): Eq. 4 plus a Brownian bridge's
// noise, x_t = Eq. 4 + gamma sqrt(t (1 - t)) z with z [B,T,D] standard normal (correlated along
// time as the run asks). Both endpoints stay exact (the actor at t = 0, the reactor at t = 1), so
// the same network runs both ways; training sees the spread that sampling's bridge_step_std adds.
// gamma = 0: Eq. 4.
torch::Tensor bridge_interpolate(const torch::Tensor& x_0, const torch::Tensor& x_1, const torch::Tensor& t,
                                 double sigma_min, double gamma, const torch::Tensor& z);
// The bridge's posterior step (ours): from remaining flow time r to the generated endpoint (1 - t
// forward, t reverse) to r_next < r, the state given x_t and the endpoint is Gaussian with the mean
// of Eq. 9 (the reprojection of Eq. 12 with Eq. 11's x0_hat) and this standard deviation:
// gamma sqrt((r - r_next) r_next / r). Adding it keeps every step's marginal at gamma^2 t (1 - t).
double bridge_step_std(double gamma, double r, double r_next);
// Eq. 19: the conditional velocity u = x_1 - (1 - sigma_min) x_0 (the v-prediction target)
torch::Tensor target_velocity(const torch::Tensor& x_0, const torch::Tensor& x_1, double sigma_min);
// Eq. 7 / 21: v = (x1_hat - (1 - sigma_min) x_t) / (1 - (1 - sigma_min) t)
torch::Tensor velocity_from_x1(const torch::Tensor& x1_hat, const torch::Tensor& x_t, const torch::Tensor& t,
                               double sigma_min);
// Eq. 23: x1_hat = (1 - sigma_min) x_t + (1 - (1 - sigma_min) t) v
torch::Tensor x1_from_velocity(const torch::Tensor& v, const torch::Tensor& x_t, const torch::Tensor& t,
                               double sigma_min);
// Eq. 11: x0_hat = x1_hat + (x_t - (1 + sigma_min t) x1_hat) / (1 - (1 - sigma_min) t)
torch::Tensor x0_from_x1(const torch::Tensor& x1_hat, const torch::Tensor& x_t, const torch::Tensor& t,
                         double sigma_min);
// Eq. 4 with Eq. 19 solved for x_0 (v-prediction): x0_hat = x_t - t v  (exact at every t, also t = 1)
torch::Tensor x0_from_velocity(const torch::Tensor& v, const torch::Tensor& x_t, const torch::Tensor& t);
// Mirror of Eq. 11 for reverse generation: x1_hat = (x_t - (1 - (1 - sigma_min) t) x0_hat) / t
torch::Tensor x1_from_x0(const torch::Tensor& x0_hat, const torch::Tensor& x_t, const torch::Tensor& t,
                         double sigma_min);
// Eq. 9 / 24: x_{n+1} = (1-(1-s)t')/(1-(1-s)t) x_t + (t'-t)/(1-(1-s)t) x1_hat   (t' = t_{n+1})
torch::Tensor euler_step_x1(const torch::Tensor& x_t, const torch::Tensor& x1_hat, double t, double t_next,
                            double sigma_min);
// Eq. 8: x_{n+1} = x_t + (t' - t) v
torch::Tensor euler_step_v(const torch::Tensor& x_t, const torch::Tensor& v, double t, double t_next);
// Eq. 12 (the reprojection form of Eq. 9): x_{n+1} = t' x1_hat + (1 - (1 - s) t') x0_hat
torch::Tensor reproject(const torch::Tensor& x1_hat, const torch::Tensor& x0_hat, double t_next, double sigma_min);

// Eq. 14 (RE-GUID's direction correction): x0_hat* = w x0_hat + (1 - w) x_0, the predicted start
// pulled toward the true one (w = 1: no correction).
torch::Tensor corrected_start(const torch::Tensor& x0_hat, const torch::Tensor& x_0, double w);

// Eq. 16: d_mix = d + beta (d_random - d) with d = x0_star - x1_prime, the projection direction
// mixed with a random one (beta = 0: d).
torch::Tensor mixed_direction(const torch::Tensor& x0_star, const torch::Tensor& x1_prime,
                              const torch::Tensor& d_random, double beta);

// Eq. 17: x_{n+1} = x1_prime + (1 - t') d_mix + sigma_min t' x0_star (equals Eq. 12 when
// d_mix = x0_star - x1_prime).
torch::Tensor stochastic_reproject(const torch::Tensor& x1_prime, const torch::Tensor& x0_star,
                                   const torch::Tensor& d_mix, double t_next, double sigma_min);

// Mirror of Eq. 17 for reverse generation (the generated endpoint is x_0, t runs down to 0):
// x_{n+1} = x0_prime + t' d_mix + sigma_min t' x0_prime, d_mix from d = x1_star - x0_prime; equals
// Eq. 12 when d_mix = x1_star - x0_prime.
torch::Tensor stochastic_reproject_reverse(const torch::Tensor& x0_prime, const torch::Tensor& d_mix, double t_next,
                                           double sigma_min);

// The time grid t_1 = 0 < ... < t_{N+1} = 1 for N Euler steps (uniform).
std::vector<double> time_grid(int steps);

}  // namespace arflow
