#pragma once
// G on one new token per row against KV caches, fused (the streaming engine's hot path): per layer
// one pass over each weight matrix for all rows (row_ops.h), attention over each row's cache in
// place, LayerNorm, GELU and residuals on raw buffers, no LibTorch op but the fp32 products of more
// than kRowBlock rows. The same numbers as ARFlowNetImpl::forward_streams, to float rounding
// (tests: 1e-4), for fp32 weights; with int8 weights, those of the net after
// use_weight_format(Int8).
#include <vector>

#include <torch/torch.h>

#include "arflow/model.h"
#include "row_ops.h"

namespace arflow {

class TokenPass {
 public:
  // Copies (fp32) or rounds (int8) the frame path's weights of `net` (CPU float32).
  TokenPass(const ARFlowNetImpl& net, WeightFormat format);
  // x_new: [R,1,336] one token per row; streams[r]: row r's per-layer caches (batch 1, primed),
  // shared by rows that are one stream's next tokens in row order, as forward_streams.
  // -> the heads of the first `with_heads` rows [with_heads,1,336] (-1: all R); the rows after them
  // only extend their caches. Thread-safe (the scratch is per thread).
  Prediction forward(const torch::Tensor& x_new, const std::vector<std::vector<KVCache>*>& streams,
                     int64_t with_heads = -1) const;
  WeightFormat format() const { return format_; }
  int64_t weight_bytes() const;  // read per token pass

 private:
  struct Layer {
    RowLinear qkv, out, ff1, ff2;
    torch::Tensor norm1_w, norm1_b, norm2_w, norm2_b;  // [d] each
    double eps1 = 1e-5, eps2 = 1e-5;
  };
  void run_layer(size_t i, const std::vector<std::vector<KVCache>*>& streams, int64_t rows, int64_t finished) const;

  WeightFormat format_;
  ModelConfig config_;
  RowLinear input_, head_, head_x0_;
  bool has_x0_head_ = false;
  std::vector<Layer> layers_;
  torch::Tensor positions_;  // [max_frames+1,d]
};

}  // namespace arflow
