#pragma once
// The diffusion baseline's DDPM process (ReGenNet's diffusion/gaussian_diffusion.py and
// respace.py): the cosine schedule, respacing, the forward process q(x_t | x_0) and ancestral
// sampling, and a trained baseline network (baseline.h) as a PartnerModel (generate.h).
#include <cstdint>
#include <memory>
#include <vector>

#include <torch/torch.h>

#include "arflow/generate.h"
#include "baseline.h"

namespace arflow {

// A DDPM noise schedule over its timesteps (all float64 [K]): the model sees timesteps[k].
struct DiffusionSchedule {
  std::vector<int64_t> timesteps;  // the original timestep of each index
  torch::Tensor betas, alphas_cumprod;
};
// Nichol & Dhariwal's cosine schedule (ReGenNet's "cosine"): alpha_bar(s) = cos^2((s + 0.008) /
// 1.008 * pi / 2), beta_i = min(1 - alpha_bar((i+1)/N) / alpha_bar(i/N), 0.999), i = 0..N-1.
DiffusionSchedule cosine_schedule(int64_t steps = 1000);
// The timesteps of guided-diffusion's "ddimK" respacing of N steps: range(0, N, stride) with the
// smallest stride that gives exactly K (K = 5 of 1000: 0, 200, 400, 600, 800). UserError when
// none does.
std::vector<int64_t> respaced_timesteps(int64_t steps, int64_t count);
// The schedule restricted to `use` (sorted original timesteps): beta'_k = 1 - alpha_bar[use_k] /
// alpha_bar[use_{k-1}], alpha_bar[use_{-1}] = 1 (guided-diffusion's SpacedDiffusion).
DiffusionSchedule respace(const DiffusionSchedule& full, const std::vector<int64_t>& use);
// q(x_t | x_0): sqrt(alpha_bar) x_0 + sqrt(1 - alpha_bar) noise at schedule index k: [B] long;
// x_0, noise: [B,...].
torch::Tensor diffuse(const DiffusionSchedule& s, const torch::Tensor& x_0, const torch::Tensor& k,
                      const torch::Tensor& noise);
// One ancestral step at index k from x_t with the predicted x0_hat: the posterior mean
// coef1 x0_hat + coef2 x_t plus sqrt(posterior variance) noise ("fixed small"), no noise at k = 0.
// x_t, x0_hat, noise: [B,...].
torch::Tensor ancestral_step(const DiffusionSchedule& s, int64_t k, const torch::Tensor& x_t,
                             const torch::Tensor& x0_hat, const torch::Tensor& noise);

// A trained baseline as a PartnerModel: generate() samples with options.steps respaced steps;
// reverse generation and guidance are refused (UserError: a conditional model has no reverse).
std::unique_ptr<PartnerModel> make_regennet_model(const Config& config, RegenNet net, const FeatureStats& stats,
                                                  int64_t step, torch::Device device);

}  // namespace arflow
