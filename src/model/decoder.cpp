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

torch::Tensor attention_mask(int64_t queries, int64_t keys, bool causal, const torch::Tensor& key_valid,
                             const torch::TensorOptions& options) {
  const float hidden = -std::numeric_limits<float>::infinity();
  torch::Tensor mask;
  if (causal)  // query i sits at key position keys - queries + i and sees the keys up to it
    mask = torch::full({queries, keys}, hidden, options).triu(keys - queries + 1);
  if (key_valid.defined()) {
    auto padding = torch::zeros({key_valid.size(0), 1, 1, keys}, options)
                       .masked_fill_(key_valid.logical_not().reshape({-1, 1, 1, keys}).to(options.device()), hidden);
    mask = mask.defined() ? mask + padding : padding;  // [B,1,queries,keys]
  }
  return mask;
}

SelfAttentionImpl::SelfAttentionImpl(int64_t d, int64_t heads_) : heads(heads_), head_dim(d / heads_) {
  in_proj = register_module("in_proj", torch::nn::Linear(d, 3 * d));
  out_proj = register_module("out_proj", torch::nn::Linear(d, d));
}

torch::Tensor SelfAttentionImpl::forward(const torch::Tensor& x, const torch::Tensor& mask, KVCache* cache) {
  const int64_t B = x.size(0), L = x.size(1);
  auto qkv = in_proj(x).reshape({B, L, 3, heads, head_dim}).permute({2, 0, 3, 1, 4});  // [3,B,H,L,dh]
  auto q = qkv[0], k = qkv[1], v = qkv[2];
  if (cache) {
    if (cache->length() > 0) {
      k = torch::cat({cache->k, k}, 2);  // [B,H,L_cache+L,dh]
      v = torch::cat({cache->v, v}, 2);
    }
    cache->k = k;
    cache->v = v;
  }
  auto scores = torch::matmul(q, k.transpose(-2, -1)) / std::sqrt(double(head_dim));  // [B,H,L,L_keys]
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

torch::Tensor TransformerLayerImpl::forward(const torch::Tensor& x, const torch::Tensor& mask, KVCache* cache) {
  auto h = norm1(x + drop(attention(x, mask, cache)));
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

torch::Tensor ARFlowNetImpl::embed_z(const torch::Tensor& t, const torch::Tensor& labels) {
  // The timestep (t scaled to the 1000 training timesteps of App. G) and the optional label.
  auto z = time_mlp->forward(sinusoidal_embedding(t * 1000.0, config.d_model));  // [B,d]
  if (label_embedding) {
    auto l = labels.defined() ? labels.clone() : torch::full({t.size(0)}, -1, torch::kLong);
    l.masked_fill_(l < 0, config.num_classes);
    z = z + label_embedding(l.to(t.device()));
  }
  return z.unsqueeze(1);
}

torch::Tensor ARFlowNetImpl::embed_frames(const torch::Tensor& x_t, int64_t first_frame) {
  if (x_t.dim() != 3 || x_t.size(2) != kFeatureDim)
    fail("model", "x_t must be [B,T,336], got " + c10::str(x_t.sizes()));
  const int64_t T = x_t.size(1);
  if (first_frame + T > config.max_frames)
    fail("model", "clip of " + std::to_string(first_frame + T) + " frames is longer than the model's max_frames " +
                      std::to_string(config.max_frames));
  return input(x_t) + positions.narrow(0, 1 + first_frame, T);  // position 0 is z's place
}

torch::Tensor ARFlowNetImpl::run_layers(torch::Tensor h, const torch::Tensor& mask, std::vector<KVCache>* caches) {
  if (caches && caches->size() != layers->size()) caches->resize(layers->size());
  for (size_t i = 0; i < layers->size(); ++i)
    h = layers[i]->as<TransformerLayer>()->forward(h, mask, caches ? &(*caches)[i] : nullptr);
  return h;
}

Prediction ARFlowNetImpl::heads(const torch::Tensor& states) {
  Prediction p;
  if (config.predict_v) {
    p.v = head(states);
  } else {
    p.x1_hat = head(states);
    if (head_x0) p.x0_hat = head_x0(states);
  }
  return p;
}

Prediction ARFlowNetImpl::forward(const torch::Tensor& x_t, const torch::Tensor& t, const torch::Tensor& labels,
                                  const torch::Tensor& frame_valid) {
  auto frames = embed_frames(x_t, 0);                                            // [B,T,d]
  const int64_t B = frames.size(0), T = frames.size(1);
  auto h = torch::cat({embed_z(t, labels), frames}, 1);                          // [B,1+T,d]
  torch::Tensor key_valid;  // z is always visible, so no query row is fully hidden
  if (frame_valid.defined())
    key_valid = torch::cat({torch::ones({B, 1}, frame_valid.options().dtype(torch::kBool)), frame_valid.to(torch::kBool)}, 1);
  auto mask = attention_mask(T + 1, T + 1, config.causal, key_valid, h.options());
  return heads(run_layers(h, mask, nullptr).narrow(1, 1, T));
}

Prediction ARFlowNetImpl::forward_cached(const torch::Tensor& x_new, const torch::Tensor& t, const torch::Tensor& labels,
                                         std::vector<KVCache>& caches) {
  if (!config.causal) fail("model", "incremental decoding needs an online (causal) model");
  const int64_t past = caches.empty() ? 0 : caches[0].length();  // tokens seen: z + earlier frames
  auto h = embed_frames(x_new, std::max<int64_t>(past - 1, 0));
  const int64_t T = h.size(1);
  if (past == 0) h = torch::cat({embed_z(t, labels), h}, 1);
  const int64_t queries = h.size(1);
  auto mask = attention_mask(queries, past + queries, true, {}, h.options());
  return heads(run_layers(h, mask, &caches).narrow(1, queries - T, T));
}

int64_t ARFlowNetImpl::parameter_count() const {
  int64_t n = 0;
  for (const auto& p : parameters()) n += p.numel();
  return n;
}

}  // namespace arflow
