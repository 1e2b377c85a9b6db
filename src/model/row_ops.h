#pragma once
// The vector kernels of the one-token pass (token_pass.h): products of a few rows with a weight
// matrix, attention of one query against a cache, LayerNorm and GELU, on raw float buffers.
//
// Written by hand, not with LibTorch ops: at one token each LibTorch call costs a dispatcher round
// trip and an allocation (~5-8 µs on this VM), about 20 of them per layer, while the arithmetic of
// most of them is a few hundred flops. The products are the exception: BLAS's sgemv reads the
// weights once per row, ours reads them once for up to kRowBlock rows (the streaming engine's
// second context runs beside the first at no extra weight traffic), and LibTorch's int8 linear
// (fbgemm's quantized::linear_dynamic) is not in Debian's build (docs/streaming.md). int8 weights
// meet int16 activations (each row scaled by its largest entry): integer products, two weights per
// lane and instruction, exact up to the activations' rounding (1/65534 of the row's largest entry).
// AVX2 + FMA where the CPU has them, plain loops otherwise.
#include <cstdint>

#include <torch/torch.h>

#include "arflow/model.h"

namespace arflow {

// Rows a product reads the weights once for. More rows: fp32 goes through sgemm, int8 through
// blocks of kRowBlock rows (the integer products beat sgemm on the rounded weights, docs/streaming.md).
constexpr int64_t kRowBlock = 4;

// A linear layer's weight and bias for products with a few rows: fp32 as given, or int8 per output
// row (quantize_rows, model.h) against int16 activations (quantize_activations).
class RowLinear {
 public:
  RowLinear() = default;
  // weight [out,in], bias [out] or undefined (CPU float32).
  RowLinear(const torch::Tensor& weight, const torch::Tensor& bias, WeightFormat format);
  // y[r] = W x[r] + b for r < rows: x [rows,in], y [rows,out], row-major, distinct buffers.
  void apply(const float* x, int64_t rows, float* y) const;
  int64_t in() const { return in_; }
  int64_t out() const { return out_; }
  int64_t bytes() const;  // of the weight as held

 private:
  WeightFormat format_ = WeightFormat::Fp32;
  int64_t in_ = 0, out_ = 0;
  torch::Tensor weight_;  // fp32 [out,in] or int8 [out,in], contiguous
  torch::Tensor scale_;   // [out] float (int8)
  torch::Tensor bias_;    // [out] float (zeros when the layer has none)
  int levels_ = 0;        // int8: the activations' int16 levels (activation_levels(in))
};

// The int16 levels for an activation row of n entries that meets int8 weights: 32767, or fewer
// where n is so long that an int32 lane (n/8 products of |q| <= 127) could overflow.
int activation_levels(int64_t n);

// x [n] -> q [n] = round(x / scale) with scale = max|x| / levels, to the nearest even; -> scale
// (0 for an all-zero row, NaN for a row that is not finite).
float quantize_activations(const float* x, int64_t n, int levels, int16_t* q);

// Dot product of two float vectors of length n (float accumulation in 8 lanes).
float dot(const float* a, const float* b, int64_t n);

// One query against n cached tokens, head by head: q [H*dh]; keys, values: storage [H,capacity,dh]
// of which the first n tokens count; scores: scratch [n] -> out [H*dh] (softmax(q k / sqrt(dh)) v).
void attend_cached(const float* q, const float* keys, const float* values, int64_t heads, int64_t head_dim,
                   int64_t capacity, int64_t n, float* scores, float* out);

// In place, one row of n: x = LayerNorm(x) * gamma + beta (biased variance, as torch).
void layer_norm_row(float* x, const float* gamma, const float* beta, int64_t n, double eps);

// In place: x = GELU(x) = x Phi(x), the exact (erf) form, as torch's default.
void gelu(float* x, int64_t n);

}  // namespace arflow
