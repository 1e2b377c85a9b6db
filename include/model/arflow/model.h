#pragma once
// The network G of ARFlow (paper App. F; docs/model.md): a linear input projection of x_t to d, a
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
#include "arflow/prediction.h"

namespace arflow {

// Sinusoidal embedding of positions or continuous times: p: [N] -> [N,d]
torch::Tensor sinusoidal_embedding(const torch::Tensor& p, int64_t d);

// Keys and values of the tokens one attention layer has already seen (incremental decoding: the
// streaming engine runs one new token against them). Storage grows by doubling, so appending a
// token copies only that token. Empty until the first append.
struct KVCache {
  torch::Tensor k, v;  // storage [B,H,capacity,dh] each, or undefined
  int64_t used = 0;    // tokens held
  int64_t length() const { return used; }
  // k_new, v_new: [B,H,L,dh]
  void append(const torch::Tensor& k_new, const torch::Tensor& v_new);
  // Room for `extra` more tokens without reallocating (grows as append does); the storage must
  // exist (one append done).
  void reserve(int64_t extra);
  // A new cache of the first `tokens` tokens of this one, with room for `capacity` in all.
  KVCache prefix(int64_t tokens, int64_t capacity) const;
  torch::Tensor keys() const { return k.narrow(2, 0, used); }    // [B,H,used,dh]
  torch::Tensor values() const { return v.narrow(2, 0, used); }  // [B,H,used,dh]
  void clear() { used = 0; }
};
// The caches one attention layer runs against: none; one for the whole batch (all rows the same
// length); or one per batch row, each of batch 1 and its own length (independent streams).
using CacheRefs = std::vector<KVCache*>;

// linear(x) for x: [...,in] -> [...,out]; a single row goes through matrix-vector (addmv), which
// reads the weights once at sgemv speed, where linear's sgemm path is 3-4x slower for one row.
torch::Tensor project(const torch::nn::Linear& linear, const torch::Tensor& x);

// Additive attention mask for `queries` new tokens against `keys` tokens, the queries being the
// last `queries` of the keys: causal hides keys after a query's own position; key_valid [B,keys]
// bool (false = padding) hides padded keys. -> [queries,keys] or [B,1,queries,keys], or undefined
// when nothing is hidden.
torch::Tensor attention_mask(int64_t queries, int64_t keys, bool causal, const torch::Tensor& key_valid,
                             const torch::TensorOptions& options);

// Multi-head self-attention. x: [B,L,d] (new tokens); mask: additive, broadcastable to
// [B,H,L,L_cache+L], or undefined. With caches (CacheRefs), the new keys/values are appended to
// them and the queries attend to all of them; with one cache per row, each row's L new tokens
// attend causally to its own cache and `mask` is not used.
struct SelfAttentionImpl : torch::nn::Module {
  SelfAttentionImpl(int64_t d, int64_t heads);
  torch::Tensor forward(const torch::Tensor& x, const torch::Tensor& mask, const CacheRefs& caches = {});
  // Cross-attention with the same weights' layout (PyTorch's MultiheadAttention): queries from
  // x: [B,L,d], keys and values from memory: [B,M,d] -> [B,L,d].
  torch::Tensor cross(const torch::Tensor& x, const torch::Tensor& memory);
  torch::nn::Linear in_proj{nullptr}, out_proj{nullptr};
  int64_t heads, head_dim;
};
TORCH_MODULE(SelfAttention);

// Post-norm Transformer layer (as PyTorch's TransformerEncoderLayer and ReGenNet): GELU FFN. With
// Dropout whose mask comes from a counter-based hash (splitmix64 of a seed and each element's
// index) instead of one draw of LibTorch's generator per element, which Debian's LibTorch makes
// serially (a tenth of a paper-config training step, docs/benchmarks.md). The seed is one draw of
// LibTorch's default CPU generator, so torch::manual_seed and a checkpoint's saved generator make it
// reproducible. Each element is zeroed with probability p and the others scaled by 1/(1 - p);
// identity when not training or p = 0; other devices and dtypes take torch::dropout.
// x: any shape -> the same shape; differentiable (the mask is a constant factor).
torch::Tensor hashed_dropout(const torch::Tensor& x, double p, bool training);

// cross_attention (PyTorch's TransformerDecoderLayer, the diffusion baseline's): self-attention,
// then cross-attention to a memory, then the FFN, each followed by its residual and LayerNorm.
struct TransformerLayerImpl : torch::nn::Module {
  TransformerLayerImpl(int64_t d, int64_t heads, int64_t ff, double dropout, bool cross_attention = false);
  // x: [B,L,d]; mask and caches as SelfAttention; memory: [B,M,d] (layers with cross-attention).
  torch::Tensor forward(const torch::Tensor& x, const torch::Tensor& mask, const CacheRefs& caches = {},
                        const torch::Tensor& memory = {});
  SelfAttention attention{nullptr}, cross_attention{nullptr};
  torch::nn::Linear ff1{nullptr}, ff2{nullptr};
  torch::nn::LayerNorm norm1{nullptr}, norm2{nullptr}, norm_cross{nullptr};
  torch::nn::Dropout drop{nullptr};  // its p and training flag; applied by hashed_dropout
};
TORCH_MODULE(TransformerLayer);

// G in three parts that training, offline sampling and streaming share: embed (the token z and the
// frame tokens) -> layers (optionally against per-layer KV caches) -> heads.
struct ARFlowNetImpl : torch::nn::Module {
  explicit ARFlowNetImpl(const ModelConfig& config);
  // x_t: [B,T,336] (normalised features), t: [B] in [0,1], labels: [B] int64 (-1 = none) or
  // undefined, frame_valid: [B,T] bool (false on padding frames, which no token then attends to)
  // or undefined, owners: [B] int64 frame owners (embed_z) or undefined. Returns x1_hat (+ x0_hat)
  // or v, each [B,T,336].
  Prediction forward(const torch::Tensor& x_t, const torch::Tensor& t, const torch::Tensor& labels = {},
                     const torch::Tensor& frame_valid = {}, const torch::Tensor& owners = {});
  // Incremental decoding (online models): runs the new frames x_new: [B,Tn,336] against the
  // tokens in `caches` (one per layer; empty on the first call, which also runs z) and appends
  // them. The same numbers as forward() on the whole prefix, frame for frame.
  Prediction forward_cached(const torch::Tensor& x_new, const torch::Tensor& t, const torch::Tensor& labels,
                            std::vector<KVCache>& caches, const torch::Tensor& owners = {});
  // Runs the token z alone into empty per-layer caches (a stream's start): t: [B], labels and
  // owners: [B] or undefined.
  void prime(const torch::Tensor& t, const torch::Tensor& labels, std::vector<KVCache>& caches,
             const torch::Tensor& owners = {});
  // Starts S streams at once, in one pass: empties streams[s] and runs into it the token z of
  // t[s] (labels[s], owners[s]) followed by the frames x[s] at positions 0..L-1. t: [S], labels
  // and owners: [S] or undefined, x: [S,L,336] (L may be 0).
  void start_streams(const torch::Tensor& t, const torch::Tensor& labels, const torch::Tensor& x,
                     const std::vector<std::vector<KVCache>*>& streams, const torch::Tensor& owners = {});
  // One new token for each of S rows at once (the streaming engine's push_batch): x_new: [S,1,336];
  // streams[s] = row s's per-layer caches of batch 1, primed (z in them), of any lengths. Linear
  // layers run once for all S rows; attention per row. Rows may share a stream: they are then that
  // stream's next tokens in row order (each sees the ones before it). -> [S,1,336] heads.
  Prediction forward_streams(const torch::Tensor& x_new, const std::vector<std::vector<KVCache>*>& streams);

  // The token z: timestep embedding (+ label embedding) (+ frame-owner embedding): t: [B], labels:
  // [B] or undefined -> [B,1,d]. owners: [B] int64, whose first frame the clip frame is: 0 = x_0's
  // person's (forward sampling: the given actor's), 1 = x_1's (reverse: the given reactor's);
  // undefined = all 0. Only a model with config.frame_owner_token reads it (docs/model.md).
  torch::Tensor embed_z(const torch::Tensor& t, const torch::Tensor& labels, const torch::Tensor& owners = {});
  // Frame tokens: x_t: [B,T,336] at frame positions first_frame .. first_frame+T-1 -> [B,T,d];
  // first_frames: one for all rows, or one per row.
  torch::Tensor embed_frames(const torch::Tensor& x_t, const std::vector<int64_t>& first_frames);
  // The layer stack: h: [B,L,d] -> [B,L,d]; per_layer: empty (no caches) or layer i's CacheRefs.
  torch::Tensor run_layers(torch::Tensor h, const torch::Tensor& mask, const std::vector<CacheRefs>& per_layer = {});
  // Output heads: frame states [B,T,d] -> the prediction.
  Prediction heads(const torch::Tensor& states);
  int64_t parameter_count() const;

  ModelConfig config;
  torch::nn::Linear input{nullptr};
  torch::nn::Sequential time_mlp{nullptr};
  torch::nn::Embedding label_embedding{nullptr};
  torch::nn::Embedding frame_owner_embedding{nullptr};  // [2,d], with config.frame_owner_token
  torch::nn::ModuleList layers{nullptr};
  torch::nn::Linear head{nullptr}, head_x0{nullptr};
  torch::Tensor positions;  // [max_frames+1, d] buffer
};
TORCH_MODULE(ARFlowNet);

// How G's weights are held for sampling: as trained (fp32), or the Transformer layers' linear
// weights rounded to int8 per output row (symmetric: scale = max |w_row| / 127), which the
// one-token pass of the streaming engine reads as int8 (a quarter of the bytes). The input
// projection and the heads stay fp32: rounding them too tripled the reaction's change
// (docs/streaming.md, "Int8 weights").
enum class WeightFormat { Fp32, Int8 };
WeightFormat parse_weight_format(const std::string& name);  // "fp32" | "int8"; UserError otherwise
std::string weight_format_name(WeightFormat format);
// The int8 rounding of one weight matrix [out,in] -> {int8 [out,in], scale [out] float}; the
// weight the int8 model computes with is q * scale (row by row).
std::pair<torch::Tensor, torch::Tensor> quantize_rows(const torch::Tensor& weight);
// Int8: replaces every linear weight of the Transformer layers (attention and feed-forward) by its
// int8 rounding q * scale in place, so that offline sampling and every other path compute the int8
// model's numbers (in fp32 arithmetic); quantize_rows of a rounded weight gives back the same q.
// Fp32: nothing. The input projection, the heads and the time embedding stay fp32.
void use_weight_format(ARFlowNetImpl& net, WeightFormat format);

}  // namespace arflow
