#include "row_ops.h"

#include <immintrin.h>

#include <algorithm>
#include <cmath>

#include "arflow/errors.h"

namespace arflow {

namespace {

bool has_avx2() {
  static const bool yes = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
  return yes;
}

__attribute__((target("avx2,fma"))) float sum8(__m256 v) {
  __m128 s = _mm_add_ps(_mm256_castps256_ps128(v), _mm256_extractf128_ps(v, 1));
  s = _mm_add_ps(s, _mm_movehl_ps(s, s));
  s = _mm_add_ss(s, _mm_shuffle_ps(s, s, 1));
  return _mm_cvtss_f32(s);
}

__attribute__((target("avx2,fma"))) float dot_avx2(const float* a, const float* b, int64_t n) {
  __m256 acc0 = _mm256_setzero_ps(), acc1 = _mm256_setzero_ps();
  int64_t i = 0;
  for (; i + 16 <= n; i += 16) {
    acc0 = _mm256_fmadd_ps(_mm256_loadu_ps(a + i), _mm256_loadu_ps(b + i), acc0);
    acc1 = _mm256_fmadd_ps(_mm256_loadu_ps(a + i + 8), _mm256_loadu_ps(b + i + 8), acc1);
  }
  float s = sum8(_mm256_add_ps(acc0, acc1));
  for (; i < n; ++i) s += a[i] * b[i];
  return s;
}

// 8 weights of row o from column i, as floats.
template <bool Int8>
__attribute__((target("avx2,fma"))) inline __m256 load8(const void* weight, int64_t index) {
  if constexpr (Int8) {
    const auto* q = static_cast<const int8_t*>(weight) + index;
    return _mm256_cvtepi32_ps(_mm256_cvtepi8_epi32(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(q))));
  } else {
    return _mm256_loadu_ps(static_cast<const float*>(weight) + index);
  }
}

template <bool Int8>
inline float weight_at(const void* weight, int64_t index) {
  if constexpr (Int8) return float(static_cast<const int8_t*>(weight)[index]);
  return static_cast<const float*>(weight)[index];
}

// y[r][o] = sum_i w[o][i] x[r][i] for R rows (the weights read once for all of them). O output
// rows at a time, each sum split over A accumulators along i, so that R x O x A independent sums
// hide the FMA latency. R in 1..kRowBlock. Weight rows: fp32 (Int8 = false) or int8 (true,
// converted to float in registers).
template <bool Int8, int R, int O, int A>
__attribute__((target("avx2,fma"))) void rows_avx2(const void* weight, const float* x, int64_t in, int64_t out,
                                                   float* y, int64_t y_stride) {
  const int64_t vector_in = in - in % (8 * A);
  int64_t o = 0;
  for (; o + O <= out; o += O) {
    __m256 acc[R][O][A];
    for (int r = 0; r < R; ++r)
      for (int k = 0; k < O; ++k)
        for (int a = 0; a < A; ++a) acc[r][k][a] = _mm256_setzero_ps();
    for (int64_t i = 0; i < vector_in; i += 8 * A)
      for (int a = 0; a < A; ++a) {
        __m256 w[O];
        for (int k = 0; k < O; ++k) w[k] = load8<Int8>(weight, (o + k) * in + i + 8 * a);
        for (int r = 0; r < R; ++r) {
          const __m256 xr = _mm256_loadu_ps(x + r * in + i + 8 * a);
          for (int k = 0; k < O; ++k) acc[r][k][a] = _mm256_fmadd_ps(w[k], xr, acc[r][k][a]);
        }
      }
    for (int r = 0; r < R; ++r)
      for (int k = 0; k < O; ++k) {
        __m256 total = acc[r][k][0];
        for (int a = 1; a < A; ++a) total = _mm256_add_ps(total, acc[r][k][a]);
        float s = sum8(total);
        for (int64_t j = vector_in; j < in; ++j) s += weight_at<Int8>(weight, (o + k) * in + j) * x[r * in + j];
        y[r * y_stride + o + k] = s;
      }
  }
  if (o < out)  // the last out % O rows, one at a time
    rows_avx2<Int8, R, 1, A>(static_cast<const char*>(weight) + o * in * (Int8 ? 1 : 4), x, in, out - o, y + o,
                             y_stride);
}

template <bool Int8>
void rows_plain(const void* weight, const float* x, int64_t rows, int64_t in, int64_t out, float* y) {
  for (int64_t r = 0; r < rows; ++r)
    for (int64_t o = 0; o < out; ++o) {
      float s = 0;
      for (int64_t i = 0; i < in; ++i) {
        const float w = Int8 ? float(static_cast<const int8_t*>(weight)[o * in + i])
                             : static_cast<const float*>(weight)[o * in + i];
        s += w * x[r * in + i];
      }
      y[r * out + o] = s;
    }
}

// y [rows,out] = x [rows,in] W^T without bias or scale, in blocks of kRowBlock rows.
template <bool Int8>
void rows_product(const void* weight, const float* x, int64_t rows, int64_t in, int64_t out, float* y) {
  if (!has_avx2()) return rows_plain<Int8>(weight, x, rows, in, out, y);
  for (int64_t r = 0; r < rows; r += kRowBlock) {
    const float* xr = x + r * in;
    float* yr = y + r * out;
    // O x A per R: the fastest measured on this VM (docs/streaming.md, "The fused pass").
    switch (std::min(kRowBlock, rows - r)) {
      case 1:
        Int8 ? rows_avx2<Int8, 1, 4, 1>(weight, xr, in, out, yr, out)
             : rows_avx2<Int8, 1, 1, 8>(weight, xr, in, out, yr, out);
        break;
      case 2:
        Int8 ? rows_avx2<Int8, 2, 4, 1>(weight, xr, in, out, yr, out)
             : rows_avx2<Int8, 2, 1, 4>(weight, xr, in, out, yr, out);
        break;
      case 3:
        rows_avx2<Int8, 3, 1, 2>(weight, xr, in, out, yr, out);
        break;
      default:
        rows_avx2<Int8, 4, 1, 2>(weight, xr, in, out, yr, out);
        break;
    }
  }
}

}  // namespace

RowLinear::RowLinear(const torch::Tensor& weight, const torch::Tensor& bias, WeightFormat format)
    : format_(format), in_(weight.size(1)), out_(weight.size(0)) {
  if (weight.dim() != 2) fail("model", "RowLinear takes a weight [out,in]");
  auto w = weight.detach().to(torch::kCPU, torch::kFloat32).contiguous();
  bias_ = bias.defined() ? bias.detach().to(torch::kCPU, torch::kFloat32).contiguous() : torch::zeros({out_});
  if (format == WeightFormat::Int8) {
    std::tie(weight_, scale_) = quantize_rows(w);
    weight_ = weight_.contiguous();
    scale_ = scale_.contiguous();
    rounded_ = weight_.to(torch::kFloat32) * scale_.unsqueeze(1);
  } else {
    weight_ = w;
  }
}

int64_t RowLinear::bytes() const { return weight_.numel() * int64_t(weight_.element_size()); }

void RowLinear::apply(const float* x, int64_t rows, float* y) const {
  const float* b = bias_.data_ptr<float>();
  if (rows > kRowBlock) {  // many rows: sgemm's arithmetic rate wins (int8: on the rounded weights in fp32)
    auto yt = torch::from_blob(y, {rows, out_});
    torch::addmm_out(yt, bias_, torch::from_blob(const_cast<float*>(x), {rows, in_}),
                     (format_ == WeightFormat::Int8 ? rounded_ : weight_).t());
    return;
  }
  if (format_ == WeightFormat::Int8) {
    rows_product<true>(weight_.data_ptr<int8_t>(), x, rows, in_, out_, y);
    const float* s = scale_.data_ptr<float>();
    for (int64_t r = 0; r < rows; ++r)
      for (int64_t o = 0; o < out_; ++o) y[r * out_ + o] = y[r * out_ + o] * s[o] + b[o];
    return;
  }
  rows_product<false>(weight_.data_ptr<float>(), x, rows, in_, out_, y);
  for (int64_t r = 0; r < rows; ++r)
    for (int64_t o = 0; o < out_; ++o) y[r * out_ + o] += b[o];
}

float dot(const float* a, const float* b, int64_t n) {
  if (has_avx2()) return dot_avx2(a, b, n);
  float s = 0;
  for (int64_t i = 0; i < n; ++i) s += a[i] * b[i];
  return s;
}

void attend_cached(const float* q, const float* keys, const float* values, int64_t heads, int64_t head_dim,
                   int64_t capacity, int64_t n, float* scores, float* out) {
  const float scale = float(1.0 / std::sqrt(double(head_dim)));
  for (int64_t h = 0; h < heads; ++h) {
    const float* qh = q + h * head_dim;
    const float* kh = keys + h * capacity * head_dim;
    const float* vh = values + h * capacity * head_dim;
    float top = -INFINITY;
    for (int64_t j = 0; j < n; ++j) {
      scores[j] = dot(qh, kh + j * head_dim, head_dim) * scale;
      top = std::max(top, scores[j]);
    }
    float total = 0;
    for (int64_t j = 0; j < n; ++j) total += (scores[j] = std::exp(scores[j] - top));
    float* oh = out + h * head_dim;
    std::fill(oh, oh + head_dim, 0.0f);
    for (int64_t j = 0; j < n; ++j) {
      const float p = scores[j] / total;
      const float* vj = vh + j * head_dim;
      for (int64_t i = 0; i < head_dim; ++i) oh[i] += p * vj[i];
    }
  }
}

void layer_norm_row(float* x, const float* gamma, const float* beta, int64_t n, double eps) {
  double mean = 0, var = 0;
  for (int64_t i = 0; i < n; ++i) mean += x[i];
  mean /= double(n);
  for (int64_t i = 0; i < n; ++i) var += (x[i] - mean) * (x[i] - mean);
  const double inv = 1.0 / std::sqrt(var / double(n) + eps);
  for (int64_t i = 0; i < n; ++i) x[i] = float((x[i] - mean) * inv) * gamma[i] + beta[i];
}

void gelu(float* x, int64_t n) {
  for (int64_t i = 0; i < n; ++i) x[i] = 0.5f * x[i] * (1.0f + std::erf(x[i] * float(M_SQRT1_2)));
}

}  // namespace arflow
