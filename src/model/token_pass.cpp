#include "token_pass.h"

#include <algorithm>

#include "arflow/errors.h"
#include "arflow/pair_layout.h"

namespace arflow {

namespace {

// The buffers of one pass, per thread, grown to the largest batch seen and then reused.
struct Scratch {
  std::vector<float> h, qkv, attended, projected, ff, scores;
  void fit(int64_t rows, int64_t d, int64_t ff_width, int64_t keys) {
    auto at_least = [](std::vector<float>& v, int64_t n) {
      if (int64_t(v.size()) < n) v.resize(size_t(n));
    };
    at_least(h, rows * d);
    at_least(qkv, rows * 3 * d);
    at_least(attended, rows * d);
    at_least(projected, rows * std::max(d, ff_width));
    at_least(ff, rows * ff_width);
    at_least(scores, keys);
  }
};
thread_local Scratch scratch;

torch::Tensor cpu_float(const torch::Tensor& t) { return t.detach().to(torch::kCPU, torch::kFloat32).contiguous(); }

RowLinear row_linear(const torch::nn::Linear& l, WeightFormat format) { return RowLinear(l->weight, l->bias, format); }

}  // namespace

TokenPass::TokenPass(const ARFlowNetImpl& net, WeightFormat format) : format_(format), config_(net.config) {
  input_ = row_linear(net.input, WeightFormat::Fp32);  // fp32 in both formats, as use_weight_format (model.h)
  head_ = row_linear(net.head, WeightFormat::Fp32);
  has_x0_head_ = bool(net.head_x0);
  if (has_x0_head_) head_x0_ = row_linear(net.head_x0, WeightFormat::Fp32);
  for (const auto& m : *net.layers) {
    auto l = m->as<TransformerLayer>();
    Layer layer{row_linear(l->attention->in_proj, format), row_linear(l->attention->out_proj, format),
                row_linear(l->ff1, format), row_linear(l->ff2, format)};
    layer.norm1_w = cpu_float(l->norm1->weight);
    layer.norm1_b = cpu_float(l->norm1->bias);
    layer.norm2_w = cpu_float(l->norm2->weight);
    layer.norm2_b = cpu_float(l->norm2->bias);
    layer.eps1 = l->norm1->options.eps();
    layer.eps2 = l->norm2->options.eps();
    layers_.push_back(std::move(layer));
  }
  positions_ = cpu_float(net.positions);
}

int64_t TokenPass::weight_bytes() const {
  int64_t n = input_.bytes() + head_.bytes() + (has_x0_head_ ? head_x0_.bytes() : 0);
  for (const auto& l : layers_) n += l.qkv.bytes() + l.out.bytes() + l.ff1.bytes() + l.ff2.bytes();
  return n;
}

// Layer i on scratch.h [rows,d] in place: h = norm1(h + out(attention)); h = norm2(h + ff2(gelu(ff1 h))).
// Every row's k and v go into its cache; only the first `finished` rows get the rest of the layer
// (the last layer of a row whose heads nobody reads needs nothing past its k and v).
void TokenPass::run_layer(size_t i, const std::vector<std::vector<KVCache>*>& streams, int64_t rows,
                          int64_t finished) const {
  const Layer& L = layers_[i];
  const int64_t d = config_.d_model, H = config_.heads, dh = d / H, ff = config_.ff;
  float* h = scratch.h.data();
  L.qkv.apply(h, rows, scratch.qkv.data());  // [rows,3d]: q, k, v, each head by head
  for (int64_t r = 0; r < rows; ++r) {       // in row order: rows of one stream see the ones before
    KVCache& c = (*streams[r])[i];
    c.reserve(1);
    const int64_t capacity = c.k.size(2);
    float* k = c.k.data_ptr<float>();
    float* v = c.v.data_ptr<float>();
    const float* qkv = scratch.qkv.data() + r * 3 * d;
    for (int64_t head = 0; head < H; ++head) {
      std::copy_n(qkv + d + head * dh, dh, k + (head * capacity + c.used) * dh);
      std::copy_n(qkv + 2 * d + head * dh, dh, v + (head * capacity + c.used) * dh);
    }
    c.used += 1;
    if (r < finished)
      attend_cached(qkv, k, v, H, dh, capacity, c.used, scratch.scores.data(), scratch.attended.data() + r * d);
  }
  float* projected = scratch.projected.data();
  L.out.apply(scratch.attended.data(), finished, projected);
  for (int64_t r = 0; r < finished; ++r) {
    for (int64_t j = 0; j < d; ++j) h[r * d + j] += projected[r * d + j];
    layer_norm_row(h + r * d, L.norm1_w.data_ptr<float>(), L.norm1_b.data_ptr<float>(), d, L.eps1);
  }
  L.ff1.apply(h, finished, scratch.ff.data());
  gelu(scratch.ff.data(), finished * ff);
  L.ff2.apply(scratch.ff.data(), finished, projected);
  for (int64_t r = 0; r < finished; ++r) {
    for (int64_t j = 0; j < d; ++j) h[r * d + j] += projected[r * d + j];
    layer_norm_row(h + r * d, L.norm2_w.data_ptr<float>(), L.norm2_b.data_ptr<float>(), d, L.eps2);
  }
}

Prediction TokenPass::forward(const torch::Tensor& x_new, const std::vector<std::vector<KVCache>*>& streams,
                              int64_t with_heads) const {
  const int64_t R = x_new.size(0), d = config_.d_model;
  if (x_new.dim() != 3 || x_new.size(1) != 1 || x_new.size(2) != kFeatureDim || int64_t(streams.size()) != R)
    fail("model", "the token pass takes one frame per row: [R,1,336] and R streams, got " + c10::str(x_new.sizes()));
  if (with_heads < 0) with_heads = R;
  if (with_heads > R)
    fail("model", "the token pass has " + std::to_string(R) + " rows, not " + std::to_string(with_heads));
  int64_t keys = 0;
  std::vector<int64_t> position(static_cast<size_t>(R));  // each row's frame position (forward_streams' rule)
  for (int64_t r = 0; r < R; ++r) {
    auto* stream = streams[r];
    if (stream->size() != layers_.size() || (*stream)[0].length() == 0)
      fail("model", "the token pass needs primed caches, one per layer");
    position[r] = (*stream)[0].length() - 1 + std::count(streams.begin(), streams.begin() + r, stream);
    if (position[r] + 1 > config_.max_frames)
      fail("model", "clip of " + std::to_string(position[r] + 1) + " frames is longer than the model's max_frames " +
                        std::to_string(config_.max_frames));
    keys = std::max(keys, position[r] + 2);
  }
  scratch.fit(R, d, config_.ff, keys);
  auto x = x_new.to(torch::kCPU, torch::kFloat32).contiguous();
  float* h = scratch.h.data();
  input_.apply(x.data_ptr<float>(), R, h);
  for (int64_t r = 0; r < R; ++r) {
    const float* p = positions_.data_ptr<float>() + (1 + position[r]) * d;  // position 0 is z's place
    for (int64_t j = 0; j < d; ++j) h[r * d + j] += p[j];
  }
  for (size_t i = 0; i < layers_.size(); ++i) run_layer(i, streams, R, i + 1 == layers_.size() ? with_heads : R);
  auto head = [&](const RowLinear& linear) {
    auto y = torch::empty({with_heads, 1, kFeatureDim});
    linear.apply(h, with_heads, y.data_ptr<float>());
    return y;
  };
  Prediction p;
  if (config_.predict_v) {
    p.v = head(head_);
  } else {
    p.x1_hat = head(head_);
    if (has_x0_head_) p.x0_hat = head(head_x0_);
  }
  return p;
}

}  // namespace arflow
