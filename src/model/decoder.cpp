#include "arflow/model.h"

#include <cmath>

#include "arflow/errors.h"
#include "arflow/pair_layout.h"

namespace arflow {

namespace F = torch::nn::functional;

torch::Tensor sinusoidal_embedding(const torch::Tensor& p, int64_t d) {
  auto half = torch::arange(0, d, 2, p.options().dtype(torch::kFloat32));
  auto freq = torch::exp(half * (-std::log(10000.0) / d));                 // [d/2]
  auto angle = p.to(torch::kFloat32).unsqueeze(-1) * freq;                 // [N,d/2]
  return torch::stack({torch::sin(angle), torch::cos(angle)}, -1).reshape({p.size(0), d});  // interleaved
}

torch::Tensor causal_mask(int64_t L, const torch::TensorOptions& options) {
  return torch::full({L, L}, -std::numeric_limits<float>::infinity(), options).triu(1);
}

SelfAttentionImpl::SelfAttentionImpl(int64_t d, int64_t heads_) : heads(heads_), head_dim(d / heads_) {
  in_proj = register_module("in_proj", torch::nn::Linear(d, 3 * d));
  out_proj = register_module("out_proj", torch::nn::Linear(d, d));
}

torch::Tensor SelfAttentionImpl::forward(const torch::Tensor& x, const torch::Tensor& mask) {
  const int64_t B = x.size(0), L = x.size(1);
  auto qkv = in_proj(x).reshape({B, L, 3, heads, head_dim}).permute({2, 0, 3, 1, 4});  // [3,B,H,L,dh]
  auto q = qkv[0], k = qkv[1], v = qkv[2];
  auto scores = torch::matmul(q, k.transpose(-2, -1)) / std::sqrt(double(head_dim));  // [B,H,L,L]
  if (mask.defined()) scores = scores + mask;
  auto out = torch::matmul(torch::softmax(scores, -1), v);                            // [B,H,L,dh]
  return out_proj(out.transpose(1, 2).reshape({B, L, heads * head_dim}));
}

TransformerLayerImpl::TransformerLayerImpl(int64_t d, int64_t heads, int64_t ff, double dropout) {
  attention = register_module("attention", SelfAttention(d, heads));
  ff1 = register_module("ff1", torch::nn::Linear(d, ff));
  ff2 = register_module("ff2", torch::nn::Linear(ff, d));
  norm1 = register_module("norm1", torch::nn::LayerNorm(torch::nn::LayerNormOptions({d})));
  norm2 = register_module("norm2", torch::nn::LayerNorm(torch::nn::LayerNormOptions({d})));
  drop = register_module("drop", torch::nn::Dropout(dropout));
}

torch::Tensor TransformerLayerImpl::forward(const torch::Tensor& x, const torch::Tensor& mask) {
  auto h = norm1(x + drop(attention(x, mask)));
  return norm2(h + drop(ff2(drop(F::gelu(ff1(h))))));
}

ARFlowNetImpl::ARFlowNetImpl(const ModelConfig& c) : config(c) {
  const int64_t d = c.d_model;
  input = register_module("input", torch::nn::Linear(kFeatureDim, d));
  time_mlp = register_module("time_mlp", torch::nn::Sequential(torch::nn::Linear(d, d), torch::nn::SiLU(),
                                                                torch::nn::Linear(d, d)));
  if (c.num_classes > 0)  // index num_classes = "no label" (classifier-free dropout)
    label_embedding = register_module("label_embedding", torch::nn::Embedding(c.num_classes + 1, d));
  layers = register_module("layers", torch::nn::ModuleList());
  for (int i = 0; i < c.layers; ++i) layers->push_back(TransformerLayer(d, c.heads, c.ff, c.dropout));
  head = register_module("head", torch::nn::Linear(d, kFeatureDim));
  if (!c.predict_v && c.x0_head) head_x0 = register_module("head_x0", torch::nn::Linear(d, kFeatureDim));
  positions = register_buffer("positions", sinusoidal_embedding(torch::arange(c.max_frames + 1), d));
}

Prediction ARFlowNetImpl::forward(const torch::Tensor& x_t, const torch::Tensor& t, const torch::Tensor& labels) {
  const int64_t B = x_t.size(0), T = x_t.size(1);
  if (x_t.dim() != 3 || x_t.size(2) != kFeatureDim)
    fail("model", "x_t must be [B,T,336], got " + c10::str(x_t.sizes()));
  if (T > config.max_frames)
    fail("model", "clip of " + std::to_string(T) + " frames is longer than the model's max_frames " +
                      std::to_string(config.max_frames));
  // z: the timestep (t scaled to the 1000 training timesteps of App. G) and the optional label.
  auto z = time_mlp->forward(sinusoidal_embedding(t * 1000.0, config.d_model));  // [B,d]
  if (label_embedding) {
    auto l = labels.defined() ? labels.clone() : torch::full({B}, -1, torch::kLong);
    l.masked_fill_(l < 0, config.num_classes);
    z = z + label_embedding(l.to(x_t.device()));
  }
  auto frames = input(x_t) + positions.narrow(0, 1, T);                        // [B,T,d]
  auto h = torch::cat({z.unsqueeze(1), frames}, 1);                             // [B,1+T,d]
  torch::Tensor mask;
  if (config.causal) mask = causal_mask(T + 1, h.options());
  for (const auto& layer : *layers) h = layer->as<TransformerLayer>()->forward(h, mask);
  auto out = h.narrow(1, 1, T);
  Prediction p;
  if (config.predict_v) {
    p.v = head(out);
  } else {
    p.x1_hat = head(out);
    if (head_x0) p.x0_hat = head_x0(out);
  }
  return p;
}

int64_t ARFlowNetImpl::parameter_count() const {
  int64_t n = 0;
  for (const auto& p : parameters()) n += p.numel();
  return n;
}

}  // namespace arflow
