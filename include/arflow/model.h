#pragma once
// The network G of ARFlow (paper App. F, DESIGN.md §5): a linear input projection of x_t to d, a
// sinusoidal positional embedding, the token z (timestep embedding + optional action-label
// embedding) prepended to the frame tokens, a stack of self-attention Transformer layers with a
// causal ("directional") mask in the online setting, and linear output heads back to 336 features
// per frame: x1_hat and x0_hat (or v for v-prediction).
//
// Attention is written from linear + matmul + softmax (explicit Q/K/V), so that training (full
// causal), offline sampling and the streaming engine (one token against cached K/V) share weights
// and code.
#include <torch/torch.h>

#include "arflow/config.h"
#include "arflow/flow.h"

namespace arflow {

// Sinusoidal embedding of positions or continuous times: p: [N] -> [N,d]
torch::Tensor sinusoidal_embedding(const torch::Tensor& p, int64_t d);

// Multi-head self-attention. x: [B,L,d]; mask: [L,L] additive (0 / -inf) or undefined.
struct SelfAttentionImpl : torch::nn::Module {
  SelfAttentionImpl(int64_t d, int64_t heads);
  torch::Tensor forward(const torch::Tensor& x, const torch::Tensor& mask);
  torch::nn::Linear in_proj{nullptr}, out_proj{nullptr};
  int64_t heads, head_dim;
};
TORCH_MODULE(SelfAttention);

// Post-norm Transformer layer (as PyTorch's TransformerEncoderLayer and ReGenNet): GELU FFN.
struct TransformerLayerImpl : torch::nn::Module {
  TransformerLayerImpl(int64_t d, int64_t heads, int64_t ff, double dropout);
  torch::Tensor forward(const torch::Tensor& x, const torch::Tensor& mask);  // x: [B,L,d]
  SelfAttention attention{nullptr};
  torch::nn::Linear ff1{nullptr}, ff2{nullptr};
  torch::nn::LayerNorm norm1{nullptr}, norm2{nullptr};
  torch::nn::Dropout drop{nullptr};
};
TORCH_MODULE(TransformerLayer);

struct ARFlowNetImpl : torch::nn::Module {
  explicit ARFlowNetImpl(const ModelConfig& config);
  // x_t: [B,T,336] (normalised features), t: [B] in [0,1], labels: [B] int64 (-1 = none) or
  // undefined. Returns x1_hat (+ x0_hat) or v, each [B,T,336].
  Prediction forward(const torch::Tensor& x_t, const torch::Tensor& t, const torch::Tensor& labels = {});
  int64_t parameter_count() const;

  ModelConfig config;
  torch::nn::Linear input{nullptr};
  torch::nn::Sequential time_mlp{nullptr};
  torch::nn::Embedding label_embedding{nullptr};
  torch::nn::ModuleList layers{nullptr};
  torch::nn::Linear head{nullptr}, head_x0{nullptr};
  torch::Tensor positions;  // [max_frames+1, d] buffer
};
TORCH_MODULE(ARFlowNet);

// [L,L] additive causal mask (0 on and below the diagonal, -inf above).
torch::Tensor causal_mask(int64_t L, const torch::TensorOptions& options);

}  // namespace arflow
