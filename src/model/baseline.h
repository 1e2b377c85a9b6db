#pragma once
// The baseline of the paper's tables: a ReGenNet-style conditional diffusion model (ReGenNet's
// model/cmdm.py and diffusion/gaussian_diffusion.py; docs/evaluation.md, "The diffusion
// baseline"). The noisy reactor and the actor are each projected to d, fused per frame by
// concatenation and a linear layer, given sinusoidal positions, and run through the Transformer
// decoder (causal mask online) whose cross-attention attends to the timestep embedding; the
// output is the clean reactor (x0-prediction). DDPM with 1000 steps and the cosine schedule,
// sampled ancestrally on a respaced schedule of a few steps (diffusion.h). Trained by the shared
// loop as the method "regennet"; used through PartnerModel (generate.h) like an ARFlow run.
#include <memory>
#include <string>
#include <vector>

#include <torch/torch.h>

#include "arflow/config.h"
#include "arflow/model.h"

namespace arflow {

// ---------------------------------------------------------------- the network

struct RegenNetImpl : torch::nn::Module {
  explicit RegenNetImpl(const ModelConfig& config);
  // x_t: [B,T,336] the noisy reactor, actor: [B,T,336] the clean actor (both normalised
  // features), t: [B] diffusion timesteps in 0..999 (any dtype), frame_valid: [B,T] bool or
  // undefined. -> x0_hat: [B,T,336] the predicted clean reactor.
  torch::Tensor forward(const torch::Tensor& x_t, const torch::Tensor& actor, const torch::Tensor& t,
                        const torch::Tensor& frame_valid = {});
  int64_t parameter_count() const;

  ModelConfig config;
  torch::nn::Linear input_reactor{nullptr}, input_actor{nullptr}, fuse{nullptr}, output{nullptr};
  torch::nn::Sequential time_mlp{nullptr};
  torch::nn::ModuleList layers{nullptr};
  torch::nn::Dropout position_dropout{nullptr};
  torch::Tensor positions;  // [max_frames, d] buffer
};
TORCH_MODULE(RegenNet);

}  // namespace arflow
