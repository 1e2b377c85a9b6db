#pragma once
// The action -> reaction flow (paper §3.1, App. A): each equation is one function (the sampler
// that runs them is sampler.h); t broadcasts from [B] (or a scalar) against x: [B,T,D].
// Direction: t = 0 is the actor x_0, t = 1 the reactor x_1 (DESIGN.md §5).
#include <functional>
#include <vector>

#include <torch/torch.h>

namespace arflow {

// t: [B] -> [B,1,1] (or a 0-dim tensor unchanged), ready to broadcast against [B,T,D].
torch::Tensor expand_time(const torch::Tensor& t, const torch::Tensor& like);

// Eq. 4 / 18: x_t = t x_1 + (1 - (1 - sigma_min) t) x_0
torch::Tensor interpolate(const torch::Tensor& x_0, const torch::Tensor& x_1, const torch::Tensor& t, double sigma_min);
// Eq. 19: the conditional velocity u = x_1 - (1 - sigma_min) x_0 (the v-prediction target)
torch::Tensor target_velocity(const torch::Tensor& x_0, const torch::Tensor& x_1, double sigma_min);
// Eq. 7 / 21: v = (x1_hat - (1 - sigma_min) x_t) / (1 - (1 - sigma_min) t)
torch::Tensor velocity_from_x1(const torch::Tensor& x1_hat, const torch::Tensor& x_t, const torch::Tensor& t, double sigma_min);
// Eq. 23: x1_hat = (1 - sigma_min) x_t + (1 - (1 - sigma_min) t) v
torch::Tensor x1_from_velocity(const torch::Tensor& v, const torch::Tensor& x_t, const torch::Tensor& t, double sigma_min);
// Eq. 11: x0_hat = x1_hat + (x_t - (1 + sigma_min t) x1_hat) / (1 - (1 - sigma_min) t)
torch::Tensor x0_from_x1(const torch::Tensor& x1_hat, const torch::Tensor& x_t, const torch::Tensor& t, double sigma_min);
// Eq. 4 with Eq. 19 solved for x_0 (v-prediction): x0_hat = x_t - t v  (exact at every t, also t = 1)
torch::Tensor x0_from_velocity(const torch::Tensor& v, const torch::Tensor& x_t, const torch::Tensor& t);
// Mirror of Eq. 11 for reverse generation: x1_hat = (x_t - (1 - (1 - sigma_min) t) x0_hat) / t
torch::Tensor x1_from_x0(const torch::Tensor& x0_hat, const torch::Tensor& x_t, const torch::Tensor& t, double sigma_min);
// Eq. 9 / 24: x_{n+1} = (1-(1-s)t')/(1-(1-s)t) x_t + (t'-t)/(1-(1-s)t) x1_hat   (t' = t_{n+1})
torch::Tensor euler_step_x1(const torch::Tensor& x_t, const torch::Tensor& x1_hat, double t, double t_next, double sigma_min);
// Eq. 8: x_{n+1} = x_t + (t' - t) v
torch::Tensor euler_step_v(const torch::Tensor& x_t, const torch::Tensor& v, double t, double t_next);
// Eq. 12 (the reprojection form of Eq. 9): x_{n+1} = t' x1_hat + (1 - (1 - s) t') x0_hat
torch::Tensor reproject(const torch::Tensor& x1_hat, const torch::Tensor& x0_hat, double t_next, double sigma_min);

// The time grid t_1 = 0 < ... < t_{N+1} = 1 for N Euler steps (uniform).
std::vector<double> time_grid(int steps);

// What the network predicts at (x_t, t): x1_hat (and x0_hat when the model has that head), or v.
struct Prediction {
  torch::Tensor x1_hat;  // [B,T,D] or undefined
  torch::Tensor x0_hat;  // [B,T,D] or undefined
  torch::Tensor v;       // [B,T,D] or undefined
};
using Predictor = std::function<Prediction(const torch::Tensor& x_t, const torch::Tensor& t)>;

enum class PredictionType { X1, V };

}  // namespace arflow
