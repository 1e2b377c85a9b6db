// The diffusion baseline's network (baseline.h), as ReGenNet's model/cmdm.py (arch "online",
// cm_mode "concat", unconstrained).
#include "baseline.h"

#include "arflow/pair_layout.h"

namespace arflow {

RegenNetImpl::RegenNetImpl(const ModelConfig& c) : config(c) {
  const int64_t d = c.d_model;
  input_reactor = register_module("input_reactor", torch::nn::Linear(kFeatureDim, d));
  input_actor = register_module("input_actor", torch::nn::Linear(kFeatureDim, d));
  fuse = register_module("fuse", torch::nn::Linear(2 * d, d));
  time_mlp = register_module(
      "time_mlp", torch::nn::Sequential(torch::nn::Linear(d, d), torch::nn::SiLU(), torch::nn::Linear(d, d)));
  layers = register_module("layers", torch::nn::ModuleList());
  for (int i = 0; i < c.layers; ++i)
    layers->push_back(TransformerLayer(d, c.heads, c.ff, c.dropout, /*cross_attention=*/true));
  output = register_module("output", torch::nn::Linear(d, kFeatureDim));
  position_dropout = register_module("position_dropout", torch::nn::Dropout(c.dropout));
  positions = register_buffer("positions", sinusoidal_embedding(torch::arange(c.max_frames), d));
}

torch::Tensor RegenNetImpl::forward(const torch::Tensor& x_t, const torch::Tensor& actor, const torch::Tensor& t,
                                    const torch::Tensor& frame_valid) {
  const int64_t T = x_t.size(1);
  // The timestep embedding, ReGenNet's memory of cross-attention: [B,1,d].
  auto memory =
      time_mlp->forward(sinusoidal_embedding(t.to(torch::kFloat32), config.d_model).to(x_t.device())).unsqueeze(1);
  auto h = fuse(torch::cat({input_reactor(x_t), input_actor(actor)}, -1));  // [B,T,d], reactor first
  h = position_dropout(h + positions.narrow(0, 0, T).unsqueeze(0));
  auto mask = attention_mask(T, T, config.causal, frame_valid, h.options());
  for (const auto& layer : *layers) h = layer->as<TransformerLayerImpl>()->forward(h, mask, {}, memory);
  return output(h);
}

int64_t RegenNetImpl::parameter_count() const {
  int64_t n = 0;
  for (const auto& p : parameters()) n += p.numel();
  return n;
}

}  // namespace arflow
