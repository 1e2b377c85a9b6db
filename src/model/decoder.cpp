#include "arflow/model.h"

#include <ATen/CPUGeneratorImpl.h>

#include <algorithm>
#include <cmath>
#include <mutex>

#include "arflow/errors.h"
#include "arflow/pair_layout.h"

namespace arflow {

namespace F = torch::nn::functional;

torch::Tensor sinusoidal_embedding(const torch::Tensor& p, int64_t d) {
  auto half = torch::arange(0, d, 2, p.options().dtype(torch::kFloat32));
  auto freq = torch::exp(half * (-std::log(10000.0) / d));                                  // [d/2]
  auto angle = p.to(torch::kFloat32).unsqueeze(-1) * freq;                                  // [N,d/2]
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

void KVCache::append(const torch::Tensor& k_new, const torch::Tensor& v_new) {
  const int64_t L = k_new.size(2);
  if (!k.defined() || used + L > k.size(2)) {  // grow by doubling; keep what is held
    const int64_t capacity = std::max<int64_t>({16, used + L, k.defined() ? 2 * k.size(2) : 0});
    auto sizes = k_new.sizes().vec();
    sizes[2] = capacity;
    auto k2 = torch::empty(sizes, k_new.options()), v2 = torch::empty(sizes, v_new.options());
    if (used > 0) {
      k2.narrow(2, 0, used).copy_(keys());
      v2.narrow(2, 0, used).copy_(values());
    }
    k = k2;
    v = v2;
  }
  k.narrow(2, used, L).copy_(k_new);
  v.narrow(2, used, L).copy_(v_new);
  used += L;
}

void KVCache::reserve(int64_t extra) {
  if (!k.defined()) fail("model", "KVCache::reserve needs the storage of a first append");
  if (used + extra <= k.size(2)) return;
  auto sizes = k.sizes().vec();
  sizes[2] = std::max(used + extra, 2 * k.size(2));
  auto k2 = torch::empty(sizes, k.options()), v2 = torch::empty(sizes, v.options());
  k2.narrow(2, 0, used).copy_(keys());
  v2.narrow(2, 0, used).copy_(values());
  k = k2;
  v = v2;
}

KVCache KVCache::prefix(int64_t tokens, int64_t capacity) const {
  if (tokens > used) fail("model", "KVCache::prefix: more tokens than the cache holds");
  auto sizes = k.sizes().vec();
  sizes[2] = std::max(capacity, tokens);
  KVCache c;
  c.k = torch::empty(sizes, k.options());
  c.v = torch::empty(sizes, v.options());
  c.k.narrow(2, 0, tokens).copy_(k.narrow(2, 0, tokens));
  c.v.narrow(2, 0, tokens).copy_(v.narrow(2, 0, tokens));
  c.used = tokens;
  return c;
}

torch::Tensor project(const torch::nn::Linear& linear, const torch::Tensor& x) {
  const int64_t in = x.size(-1);
  if (x.numel() != in) return linear.ptr()->forward(x);
  auto sizes = x.sizes().vec();
  sizes.back() = linear->weight.size(0);
  auto y = linear->bias.defined() ? torch::addmv(linear->bias, linear->weight, x.reshape({in}))
                                  : torch::mv(linear->weight, x.reshape({in}));
  return y.view(sizes);
}

SelfAttentionImpl::SelfAttentionImpl(int64_t d, int64_t heads_) : heads(heads_), head_dim(d / heads_) {
  in_proj = register_module("in_proj", torch::nn::Linear(d, 3 * d));
  out_proj = register_module("out_proj", torch::nn::Linear(d, d));
}

namespace {
// Scaled dot-product attention: q: [B,H,L,dh], k, v: [B,H,L_keys,dh], mask additive or undefined
// -> [B,H,L,dh]
torch::Tensor attend(const torch::Tensor& q, const torch::Tensor& k, const torch::Tensor& v,
                     const torch::Tensor& mask) {
  auto scores = torch::matmul(q, k.transpose(-2, -1)) / std::sqrt(double(q.size(-1)));  // [B,H,L,L_keys]
  if (mask.defined()) scores = scores + mask;
  return torch::matmul(torch::softmax(scores, -1), v);
}
}  // namespace

torch::Tensor SelfAttentionImpl::forward(const torch::Tensor& x, const torch::Tensor& mask, const CacheRefs& caches) {
  const int64_t B = x.size(0), L = x.size(1);
  // Unbound where the projection lays them out, then transposed: the backward stacks the three
  // gradients into the projection's layout in one copy. (Indexing a [3,B,H,L,dh] permute, as
  // before, filled a zero tensor of all three per index and added to it, and then copied the
  // permute back: a sixth of a paper-config training step.)
  auto qkv = project(in_proj, x).view({B, L, 3, heads, head_dim}).unbind(2);                // 3 x [B,L,H,dh]
  auto q = qkv[0].transpose(1, 2), k = qkv[1].transpose(1, 2), v = qkv[2].transpose(1, 2);  // [B,H,L,dh]
  torch::Tensor out;
  if (caches.size() <= 1) {  // no cache, or one for the whole batch
    if (!caches.empty()) {
      caches[0]->append(k, v);
      k = caches[0]->keys();  // [B,H,L_cache+L,dh]
      v = caches[0]->values();
    }
    out = attend(q, k, v, mask);
  } else {  // one stream per row, each against its own cache
    if (int64_t(caches.size()) != B) fail("model", "one cache per batch row expected");
    std::vector<torch::Tensor> rows;
    for (int64_t b = 0; b < B; ++b) {
      KVCache& c = *caches[b];
      c.append(k.narrow(0, b, 1), v.narrow(0, b, 1));
      auto causal = L > 1 ? attention_mask(L, c.length(), true, {}, x.options()) : torch::Tensor();
      rows.push_back(attend(q.narrow(0, b, 1), c.keys(), c.values(), causal));
    }
    out = torch::cat(rows, 0);
  }
  return project(out_proj, out.transpose(1, 2).reshape({B, L, heads * head_dim}));
}

torch::Tensor SelfAttentionImpl::cross(const torch::Tensor& x, const torch::Tensor& memory) {
  const int64_t B = x.size(0), L = x.size(1), M = memory.size(1), d = heads * head_dim;
  auto q = torch::nn::functional::linear(x, in_proj->weight.narrow(0, 0, d), in_proj->bias.narrow(0, 0, d));
  auto kv =
      torch::nn::functional::linear(memory, in_proj->weight.narrow(0, d, 2 * d), in_proj->bias.narrow(0, d, 2 * d));
  auto heads_of = [&](const torch::Tensor& t, int64_t n) { return t.reshape({B, n, heads, head_dim}).transpose(1, 2); };
  auto out = attend(heads_of(q, L), heads_of(kv.narrow(-1, 0, d), M), heads_of(kv.narrow(-1, d, d), M), {});
  return project(out_proj, out.transpose(1, 2).reshape({B, L, d}));
}

namespace {
uint64_t splitmix64(uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}
}  // namespace

torch::Tensor hashed_dropout(const torch::Tensor& x, double p, bool training) {
  if (!training || p <= 0) return x;
  if (!x.device().is_cpu() || x.scalar_type() != torch::kFloat32 || p >= 1) return torch::dropout(x, p, true);
  uint64_t seed;
  {
    auto generator = at::detail::getDefaultCPUGenerator();
    std::lock_guard<std::mutex> lock(generator.mutex());
    seed = generator.get<at::CPUGeneratorImpl>()->random64();
  }
  auto mask = torch::empty(x.sizes(), x.options().requires_grad(false));
  float* m = mask.data_ptr<float>();
  const int64_t n = mask.numel();
  const uint64_t threshold = uint64_t(p * 4294967296.0);  // a 32-bit draw below it drops the element
  const float keep = float(1 / (1 - p));
  for (int64_t i = 0; i < n; i += 2) {  // two 32-bit draws per hash
    const uint64_t h = splitmix64(seed + uint64_t(i));
    m[i] = (h & 0xFFFFFFFFull) >= threshold ? keep : 0.0f;
    if (i + 1 < n) m[i + 1] = (h >> 32) >= threshold ? keep : 0.0f;
  }
  return x * mask;
}

TransformerLayerImpl::TransformerLayerImpl(int64_t d, int64_t heads, int64_t ff, double dropout, bool with_cross) {
  attention = register_module("attention", SelfAttention(d, heads));
  if (with_cross) {
    cross_attention = register_module("cross_attention", SelfAttention(d, heads));
    norm_cross = register_module("norm_cross", torch::nn::LayerNorm(torch::nn::LayerNormOptions({d})));
  }
  ff1 = register_module("ff1", torch::nn::Linear(d, ff));
  ff2 = register_module("ff2", torch::nn::Linear(ff, d));
  norm1 = register_module("norm1", torch::nn::LayerNorm(torch::nn::LayerNormOptions({d})));
  norm2 = register_module("norm2", torch::nn::LayerNorm(torch::nn::LayerNormOptions({d})));
  drop = register_module("drop", torch::nn::Dropout(dropout));
}

torch::Tensor TransformerLayerImpl::forward(const torch::Tensor& x, const torch::Tensor& mask, const CacheRefs& caches,
                                            const torch::Tensor& memory) {
  auto dropped = [this](const torch::Tensor& y) { return hashed_dropout(y, drop->options.p(), drop->is_training()); };
  auto h = norm1(x + dropped(attention(x, mask, caches)));
  if (cross_attention) {
    if (!memory.defined()) fail("model", "a layer with cross-attention needs its memory");
    h = norm_cross(h + dropped(cross_attention->cross(h, memory)));
  }
  return norm2(h + dropped(project(ff2, dropped(F::gelu(project(ff1, h))))));
}

ARFlowNetImpl::ARFlowNetImpl(const ModelConfig& c) : config(c) {
  const int64_t d = c.d_model;
  input = register_module("input", torch::nn::Linear(kFeatureDim, d));
  time_mlp = register_module(
      "time_mlp", torch::nn::Sequential(torch::nn::Linear(d, d), torch::nn::SiLU(), torch::nn::Linear(d, d)));
  if (c.num_classes > 0)  // index num_classes = "no label" (classifier-free dropout)
    label_embedding = register_module("label_embedding", torch::nn::Embedding(c.num_classes + 1, d));
  if (c.frame_owner_token) frame_owner_embedding = register_module("frame_owner_embedding", torch::nn::Embedding(2, d));
  layers = register_module("layers", torch::nn::ModuleList());
  for (int i = 0; i < c.layers; ++i) layers->push_back(TransformerLayer(d, c.heads, c.ff, c.dropout));
  head = register_module("head", torch::nn::Linear(d, kFeatureDim));
  if (!c.predict_v && c.x0_head) head_x0 = register_module("head_x0", torch::nn::Linear(d, kFeatureDim));
  positions = register_buffer("positions", sinusoidal_embedding(torch::arange(c.max_frames + 1), d));
}

torch::Tensor ARFlowNetImpl::embed_z(const torch::Tensor& t, const torch::Tensor& labels, const torch::Tensor& owners) {
  // The timestep (t scaled to the 1000 training timesteps of App. G) and the optional label.
  auto z = time_mlp->forward(sinusoidal_embedding(t * 1000.0, config.d_model));  // [B,d]
  if (label_embedding) {
    auto l = labels.defined() ? labels.clone() : torch::full({t.size(0)}, -1, torch::kLong);
    l.masked_fill_(l < 0, config.num_classes);
    z = z + label_embedding(l.to(t.device()));
  }
  if (frame_owner_embedding) {
    auto o = owners.defined() ? owners.to(t.device(), torch::kLong)
                              : torch::zeros({t.size(0)}, t.options().dtype(torch::kLong));
    if (o.numel() != t.size(0)) fail("model", "one frame owner per row expected");
    if (((o < 0) | (o > 1)).any().item<bool>()) fail("model", "a frame owner is 0 (x_0's person) or 1 (x_1's)");
    z = z + frame_owner_embedding(o);
  }
  return z.unsqueeze(1);
}

torch::Tensor ARFlowNetImpl::embed_frames(const torch::Tensor& x_t, const std::vector<int64_t>& first_frames) {
  if (x_t.dim() != 3 || x_t.size(2) != kFeatureDim)
    fail("model", "x_t must be [B,T,336], got " + c10::str(x_t.sizes()));
  const int64_t B = x_t.size(0), T = x_t.size(1);
  if (first_frames.size() != 1 && int64_t(first_frames.size()) != B) fail("model", "one first frame, or one per row");
  std::vector<torch::Tensor> rows;
  for (int64_t first : first_frames) {
    if (first + T > config.max_frames)
      fail("model", "clip of " + std::to_string(first + T) + " frames is longer than the model's max_frames " +
                        std::to_string(config.max_frames));
    rows.push_back(positions.narrow(0, 1 + first, T));  // position 0 is z's place
  }
  return project(input, x_t) + (rows.size() == 1 ? rows[0] : torch::stack(rows));  // [T,d] or [B,T,d]
}

torch::Tensor ARFlowNetImpl::run_layers(torch::Tensor h, const torch::Tensor& mask,
                                        const std::vector<CacheRefs>& per_layer) {
  if (!per_layer.empty() && per_layer.size() != layers->size()) fail("model", "one CacheRefs per layer expected");
  for (size_t i = 0; i < layers->size(); ++i)
    h = layers[i]->as<TransformerLayer>()->forward(h, mask, per_layer.empty() ? CacheRefs{} : per_layer[i]);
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
                                  const torch::Tensor& frame_valid, const torch::Tensor& owners) {
  auto frames = embed_frames(x_t, {0});  // [B,T,d]
  const int64_t B = frames.size(0), T = frames.size(1);
  auto h = torch::cat({embed_z(t, labels, owners), frames}, 1);  // [B,1+T,d]
  torch::Tensor key_valid;                                       // z is always visible, so no query row is fully hidden
  if (frame_valid.defined())
    key_valid =
        torch::cat({torch::ones({B, 1}, frame_valid.options().dtype(torch::kBool)), frame_valid.to(torch::kBool)}, 1);
  auto mask = attention_mask(T + 1, T + 1, config.causal, key_valid, h.options());
  return heads(run_layers(h, mask).narrow(1, 1, T));
}

namespace {
// Layer i's reference to each stream's layer-i cache: streams[s][i] -> per_layer[i][s]. Every
// incremental path (prime, start_streams, forward_cached, forward_streams) comes through here, so
// the one check that the model is causal lives here too.
std::vector<CacheRefs> per_layer_refs(const ModelConfig& config, const std::vector<std::vector<KVCache>*>& streams,
                                      size_t layers) {
  if (!config.causal) fail("model", "incremental decoding needs an online (causal) model");
  std::vector<CacheRefs> refs(layers);
  for (auto* stream : streams) {
    if (stream->size() != layers) stream->resize(layers);
    for (size_t i = 0; i < layers; ++i) refs[i].push_back(&(*stream)[i]);
  }
  return refs;
}
}  // namespace

void ARFlowNetImpl::prime(const torch::Tensor& t, const torch::Tensor& labels, std::vector<KVCache>& caches,
                          const torch::Tensor& owners) {
  for (auto& c : caches) c.clear();
  run_layers(embed_z(t, labels, owners), {}, per_layer_refs(config, {&caches}, layers->size()));
}

void ARFlowNetImpl::start_streams(const torch::Tensor& t, const torch::Tensor& labels, const torch::Tensor& x,
                                  const std::vector<std::vector<KVCache>*>& streams, const torch::Tensor& owners) {
  if (x.size(0) != int64_t(streams.size()) || t.size(0) != x.size(0))
    fail("model", "start_streams: one row per stream");
  for (auto* stream : streams)
    for (auto& c : *stream) c.clear();
  auto h = torch::cat({embed_z(t, labels, owners), embed_frames(x, {0})}, 1);  // [S,1+L,d]
  run_layers(h, {}, per_layer_refs(config, streams, layers->size()));          // one cache per row: causal within each
}

Prediction ARFlowNetImpl::forward_cached(const torch::Tensor& x_new, const torch::Tensor& t,
                                         const torch::Tensor& labels, std::vector<KVCache>& caches,
                                         const torch::Tensor& owners) {
  if (caches.empty() || caches[0].length() == 0) prime(t, labels, caches, owners);
  const int64_t past = caches[0].length();  // tokens seen: z + earlier frames
  auto h = embed_frames(x_new, {past - 1});
  const int64_t T = h.size(1);
  auto mask = attention_mask(T, past + T, true, {}, h.options());
  return heads(run_layers(h, mask, per_layer_refs(config, {&caches}, layers->size())));
}

Prediction ARFlowNetImpl::forward_streams(const torch::Tensor& x_new,
                                          const std::vector<std::vector<KVCache>*>& streams) {
  if (x_new.size(0) != int64_t(streams.size()) || x_new.size(1) != 1)
    fail("model", "forward_streams takes one frame per stream: [S,1,336]");
  std::vector<int64_t> first;  // each row's frame position: after its stream's tokens and the rows before it
  for (size_t s = 0; s < streams.size(); ++s) {
    auto* stream = streams[s];
    if (stream->empty() || (*stream)[0].length() == 0) fail("model", "forward_streams needs primed caches");
    first.push_back((*stream)[0].length() - 1 + std::count(streams.begin(), streams.begin() + s, stream));
  }
  auto h = embed_frames(x_new, first);
  return heads(run_layers(h, {}, per_layer_refs(config, streams, layers->size())));
}

WeightFormat parse_weight_format(const std::string& name) {
  if (name == "fp32") return WeightFormat::Fp32;
  if (name == "int8") return WeightFormat::Int8;
  fail_field("weights", "'" + name + "' is not one of fp32, int8");
}

std::string weight_format_name(WeightFormat format) { return format == WeightFormat::Int8 ? "int8" : "fp32"; }

std::pair<torch::Tensor, torch::Tensor> quantize_rows(const torch::Tensor& weight) {
  auto w = weight.detach().to(torch::kCPU, torch::kFloat32);
  auto scale = w.abs().amax(1) / 127.0;                                 // [out]
  auto safe = torch::where(scale > 0, scale, torch::ones_like(scale));  // an all-zero row stays 0
  auto q = torch::round(w / safe.unsqueeze(1)).clamp(-127, 127).to(torch::kInt8);
  return {q, scale};
}

void use_weight_format(ARFlowNetImpl& net, WeightFormat format) {
  if (format == WeightFormat::Fp32) return;
  torch::NoGradGuard no_grad;
  std::vector<torch::nn::Linear> linears;  // the layer stack's: 97 % of the frame path's weights
  for (const auto& m : *net.layers) {
    auto layer = m->as<TransformerLayer>();
    linears.insert(linears.end(), {layer->attention->in_proj, layer->attention->out_proj, layer->ff1, layer->ff2});
  }
  for (auto& linear : linears) {
    auto [q, scale] = quantize_rows(linear->weight);
    linear->weight.copy_(q.to(torch::kFloat32) * scale.unsqueeze(1));
  }
}

int64_t ARFlowNetImpl::parameter_count() const {
  int64_t n = 0;
  for (const auto& p : parameters()) n += p.numel();
  return n;
}

}  // namespace arflow
