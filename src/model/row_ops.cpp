#include "row_ops.h"

#include <immintrin.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "arflow/errors.h"

// glibc's vector math (libmvec, GLIBC 2.35+): erf and exp of 8 floats, AVX2 variants, within 4 ulp.
extern "C" {
__attribute__((target("avx2"))) __m256 _ZGVdN8v_erff(__m256 x);
__attribute__((target("avx2"))) __m256 _ZGVdN8v_expf(__m256 x);
}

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

// y[r][o] = sum_i w[o][i] x[r][i] for R rows (the fp32 weights read once for all of them). O
// output rows at a time, each sum split over A accumulators along i, so that R x O x A
// independent sums hide the FMA latency. R in 1..kRowBlock.
template <int R, int O, int A>
__attribute__((target("avx2,fma"))) void rows_avx2(const float* weight, const float* x, int64_t in, int64_t out,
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
        for (int k = 0; k < O; ++k) w[k] = _mm256_loadu_ps(weight + (o + k) * in + i + 8 * a);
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
        for (int64_t j = vector_in; j < in; ++j) s += weight[(o + k) * in + j] * x[r * in + j];
        y[r * y_stride + o + k] = s;
      }
  }
  if (o < out)  // the last out % O rows, one at a time
    rows_avx2<R, 1, A>(weight + o * in, x, in, out - o, y + o, y_stride);
}

__attribute__((target("avx2,fma"))) float sum8_int(__m256i v) { return sum8(_mm256_cvtepi32_ps(v)); }

// y[r][o] = sum_i q[o][i] x[r][i] in integers for R rows: int8 weights q [out,in] widened to int16
// in registers, int16 activations x [R,in] (quantize_activations), pairs multiplied and added into
// int32 lanes by one instruction (vpmaddwd) -- twice the weights per instruction of the float
// path, and no int-to-float conversion per weight. A accumulators along i. The lanes cannot
// overflow (activation_levels); their sum is taken in float. -> y as float, unscaled.
template <int R, int A>
__attribute__((target("avx2,fma"))) void rows_int16_avx2(const int8_t* q, const int16_t* x, int64_t in, int64_t out,
                                                         float* y, int64_t y_stride) {
  const int64_t vector_in = in - in % (16 * A);
  for (int64_t o = 0; o < out; ++o) {
    const int8_t* qo = q + o * in;
    __m256i acc[R][A];
    for (int r = 0; r < R; ++r)
      for (int a = 0; a < A; ++a) acc[r][a] = _mm256_setzero_si256();
    for (int64_t i = 0; i < vector_in; i += 16 * A)
      for (int a = 0; a < A; ++a) {
        const __m256i w = _mm256_cvtepi8_epi16(_mm_loadu_si128(reinterpret_cast<const __m128i*>(qo + i + 16 * a)));
        for (int r = 0; r < R; ++r) {
          const __m256i xr = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(x + r * in + i + 16 * a));
          acc[r][a] = _mm256_add_epi32(acc[r][a], _mm256_madd_epi16(w, xr));
        }
      }
    for (int r = 0; r < R; ++r) {
      float s = 0;
      for (int a = 0; a < A; ++a) s += sum8_int(acc[r][a]);
      int64_t tail = 0;
      for (int64_t j = vector_in; j < in; ++j) tail += int64_t(qo[j]) * x[r * in + j];
      y[r * y_stride + o] = s + float(tail);
    }
  }
}

void rows_int16_plain(const int8_t* q, const int16_t* x, int64_t rows, int64_t in, int64_t out, float* y) {
  for (int64_t r = 0; r < rows; ++r)
    for (int64_t o = 0; o < out; ++o) {
      int64_t s = 0;
      for (int64_t i = 0; i < in; ++i) s += int64_t(q[o * in + i]) * x[r * in + i];
      y[r * out + o] = float(s);
    }
}

// y [rows,out] = q [out,in] . x [rows,in] (int8 weights, int16 activations) in blocks of kRowBlock rows, unscaled.
void rows_product_int16(const int8_t* q, const int16_t* x, int64_t rows, int64_t in, int64_t out, float* y) {
  if (!has_avx2()) return rows_int16_plain(q, x, rows, in, out, y);
  for (int64_t r = 0; r < rows; r += kRowBlock) {
    const int16_t* xr = x + r * in;
    float* yr = y + r * out;
    switch (std::min(kRowBlock, rows - r)) {  // A = 2 at one row: the fastest measured on this VM
      case 1:
        rows_int16_avx2<1, 2>(q, xr, in, out, yr, out);
        break;
      case 2:
        rows_int16_avx2<2, 1>(q, xr, in, out, yr, out);
        break;
      case 3:
        rows_int16_avx2<3, 1>(q, xr, in, out, yr, out);
        break;
      default:
        rows_int16_avx2<4, 1>(q, xr, in, out, yr, out);
        break;
    }
  }
}

void rows_plain(const float* weight, const float* x, int64_t rows, int64_t in, int64_t out, float* y) {
  for (int64_t r = 0; r < rows; ++r)
    for (int64_t o = 0; o < out; ++o) {
      float s = 0;
      for (int64_t i = 0; i < in; ++i) s += weight[o * in + i] * x[r * in + i];
      y[r * out + o] = s;
    }
}

// y [rows,out] = x [rows,in] W^T (fp32) without bias, in blocks of kRowBlock rows.
void rows_product(const float* weight, const float* x, int64_t rows, int64_t in, int64_t out, float* y) {
  if (!has_avx2()) return rows_plain(weight, x, rows, in, out, y);
  for (int64_t r = 0; r < rows; r += kRowBlock) {
    const float* xr = x + r * in;
    float* yr = y + r * out;
    // O x A per R: the fastest measured on this VM (docs/streaming.md, "The fused pass").
    switch (std::min(kRowBlock, rows - r)) {
      case 1:
        rows_avx2<1, 1, 8>(weight, xr, in, out, yr, out);
        break;
      case 2:
        rows_avx2<2, 1, 4>(weight, xr, in, out, yr, out);
        break;
      case 3:
        rows_avx2<3, 1, 2>(weight, xr, in, out, yr, out);
        break;
      default:
        rows_avx2<4, 1, 2>(weight, xr, in, out, yr, out);
        break;
    }
  }
}

// max |x[i]|, NaN if an entry is NaN (max_ps alone would drop it).
__attribute__((target("avx2,fma"))) float max_abs_avx2(const float* x, int64_t n) {
  const __m256 sign = _mm256_set1_ps(-0.0f);
  __m256 top = _mm256_setzero_ps(), nan = _mm256_setzero_ps();
  int64_t i = 0;
  for (; i + 8 <= n; i += 8) {
    const __m256 v = _mm256_loadu_ps(x + i);
    top = _mm256_max_ps(top, _mm256_andnot_ps(sign, v));
    nan = _mm256_or_ps(nan, _mm256_cmp_ps(v, v, _CMP_UNORD_Q));
  }
  __m128 t = _mm_max_ps(_mm256_castps256_ps128(top), _mm256_extractf128_ps(top, 1));
  t = _mm_max_ps(t, _mm_movehl_ps(t, t));
  t = _mm_max_ss(t, _mm_shuffle_ps(t, t, 1));
  float m = _mm256_movemask_ps(nan) ? std::numeric_limits<float>::quiet_NaN() : _mm_cvtss_f32(t);
  for (; i < n; ++i) m = std::isnan(x[i]) ? x[i] : std::max(m, std::fabs(x[i]));
  return m;
}

// q = x * inverse rounded to the nearest (even) integer, 16 at a time; |x * inverse| <= 32767.
__attribute__((target("avx2,fma"))) void scale_to_int16_avx2(const float* x, int64_t n, float inverse, int16_t* q) {
  const __m256 k = _mm256_set1_ps(inverse);
  int64_t i = 0;
  for (; i + 16 <= n; i += 16) {
    const __m256i lo = _mm256_cvtps_epi32(_mm256_mul_ps(_mm256_loadu_ps(x + i), k));
    const __m256i hi = _mm256_cvtps_epi32(_mm256_mul_ps(_mm256_loadu_ps(x + i + 8), k));
    // packs works within 128-bit halves: lo0 hi0 lo1 hi1 -> lo0 lo1 hi0 hi1
    const __m256i packed = _mm256_permute4x64_epi64(_mm256_packs_epi32(lo, hi), 0xD8);
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(q + i), packed);
  }
  for (; i < n; ++i) q[i] = int16_t(std::nearbyint(x[i] * inverse));
}

float gelu_of(float x) { return 0.5f * x * (1.0f + std::erf(x * float(M_SQRT1_2))); }

__attribute__((target("avx2,fma"))) void gelu_avx2(float* x, int64_t n) {
  const __m256 half = _mm256_set1_ps(0.5f), one = _mm256_set1_ps(1.0f), root_half = _mm256_set1_ps(float(M_SQRT1_2));
  int64_t i = 0;
  for (; i + 8 <= n; i += 8) {
    const __m256 v = _mm256_loadu_ps(x + i);
    const __m256 phi = _mm256_add_ps(one, _ZGVdN8v_erff(_mm256_mul_ps(v, root_half)));
    _mm256_storeu_ps(x + i, _mm256_mul_ps(_mm256_mul_ps(half, v), phi));
  }
  for (; i < n; ++i) x[i] = gelu_of(x[i]);
}

// x[j] = exp(x[j] - top), 8 at a time -> their sum.
__attribute__((target("avx2,fma"))) float exp_shifted_avx2(float* x, int64_t n, float top) {
  const __m256 shift = _mm256_set1_ps(top);
  __m256 total = _mm256_setzero_ps();
  int64_t j = 0;
  for (; j + 8 <= n; j += 8) {
    const __m256 e = _ZGVdN8v_expf(_mm256_sub_ps(_mm256_loadu_ps(x + j), shift));
    _mm256_storeu_ps(x + j, e);
    total = _mm256_add_ps(total, e);
  }
  float s = sum8(total);
  for (; j < n; ++j) s += (x[j] = std::exp(x[j] - top));
  return s;
}

// Four dot products of q against keys k, k + dh, k + 2dh, k + 3dh (dh % 8 == 0), reduced together.
__attribute__((target("avx2,fma"))) __m128 four_dots_avx2(const float* q, const float* k, int64_t dh) {
  __m256 a0 = _mm256_setzero_ps(), a1 = _mm256_setzero_ps(), a2 = _mm256_setzero_ps(), a3 = _mm256_setzero_ps();
  for (int64_t i = 0; i < dh; i += 8) {
    const __m256 qi = _mm256_loadu_ps(q + i);
    a0 = _mm256_fmadd_ps(qi, _mm256_loadu_ps(k + i), a0);
    a1 = _mm256_fmadd_ps(qi, _mm256_loadu_ps(k + dh + i), a1);
    a2 = _mm256_fmadd_ps(qi, _mm256_loadu_ps(k + 2 * dh + i), a2);
    a3 = _mm256_fmadd_ps(qi, _mm256_loadu_ps(k + 3 * dh + i), a3);
  }
  const __m256 pairs = _mm256_hadd_ps(_mm256_hadd_ps(a0, a1), _mm256_hadd_ps(a2, a3));  // lanes: 4 sums, twice
  return _mm_add_ps(_mm256_castps256_ps128(pairs), _mm256_extractf128_ps(pairs, 1));
}

// One head of attend_cached (dh % 8 == 0): scores four keys at a time, then the softmax-weighted sum
// of the values, 32 dimensions at a time in registers over all n keys.
__attribute__((target("avx2,fma"))) void attend_head_avx2(const float* q, const float* k, const float* v, int64_t dh,
                                                          int64_t n, float scale, float* scores, float* out) {
  int64_t j = 0;
  for (; j + 4 <= n; j += 4)
    _mm_storeu_ps(scores + j, _mm_mul_ps(four_dots_avx2(q, k + j * dh, dh), _mm_set1_ps(scale)));
  for (; j < n; ++j) scores[j] = dot_avx2(q, k + j * dh, dh) * scale;
  float top = -INFINITY;
  for (j = 0; j < n; ++j) top = std::max(top, scores[j]);
  const __m256 inverse = _mm256_set1_ps(1.0f / exp_shifted_avx2(scores, n, top));
  for (int64_t i = 0; i < dh; i += 32) {
    const int64_t blocks = std::min<int64_t>(4, (dh - i) / 8);
    __m256 acc[4] = {_mm256_setzero_ps(), _mm256_setzero_ps(), _mm256_setzero_ps(), _mm256_setzero_ps()};
    for (j = 0; j < n; ++j) {
      const __m256 p = _mm256_set1_ps(scores[j]);
      for (int64_t b = 0; b < blocks; ++b) acc[b] = _mm256_fmadd_ps(p, _mm256_loadu_ps(v + j * dh + i + 8 * b), acc[b]);
    }
    for (int64_t b = 0; b < blocks; ++b) _mm256_storeu_ps(out + i + 8 * b, _mm256_mul_ps(acc[b], inverse));
  }
}

}  // namespace

int activation_levels(int64_t n) {
  const int64_t per_lane = std::max<int64_t>(1, (n + 7) / 8);  // products summed in one int32 lane
  return int(std::min<int64_t>(32767, (int64_t(1) << 31) / (127 * per_lane) - 1));
}

float quantize_activations(const float* x, int64_t n, int levels, int16_t* q) {
  float top = 0;
  if (has_avx2()) {
    top = max_abs_avx2(x, n);
  } else {
    for (int64_t i = 0; i < n; ++i) top = std::isnan(x[i]) ? x[i] : std::max(top, std::fabs(x[i]));
  }
  if (!(top > 0 && std::isfinite(top))) {  // all zero, or not finite (then the products are NaN)
    std::fill(q, q + n, int16_t(0));
    return top == 0 ? 0.0f : std::numeric_limits<float>::quiet_NaN();
  }
  const float inverse = float(levels) / top;
  if (!std::isfinite(inverse)) {  // a row of tiny (subnormal) entries: zero at int16's resolution
    std::fill(q, q + n, int16_t(0));
    return 0.0f;
  }
  if (has_avx2()) {
    scale_to_int16_avx2(x, n, inverse, q);
  } else {
    for (int64_t i = 0; i < n; ++i) q[i] = int16_t(std::nearbyint(x[i] * inverse));
  }
  return top / float(levels);
}

RowLinear::RowLinear(const torch::Tensor& weight, const torch::Tensor& bias, WeightFormat format)
    : format_(format), in_(weight.size(1)), out_(weight.size(0)) {
  if (weight.dim() != 2) fail("model", "RowLinear takes a weight [out,in]");
  auto w = weight.detach().to(torch::kCPU, torch::kFloat32).contiguous();
  bias_ = bias.defined() ? bias.detach().to(torch::kCPU, torch::kFloat32).contiguous() : torch::zeros({out_});
  if (format == WeightFormat::Int8) {
    std::tie(weight_, scale_) = quantize_rows(w);
    weight_ = weight_.contiguous();
    scale_ = scale_.contiguous();
    levels_ = activation_levels(in_);
  } else {
    weight_ = w;
  }
}

int64_t RowLinear::bytes() const { return weight_.numel() * int64_t(weight_.element_size()); }

void RowLinear::apply(const float* x, int64_t rows, float* y) const {
  const float* b = bias_.data_ptr<float>();
  if (format_ == WeightFormat::Fp32 && rows > kRowBlock) {  // many rows: sgemm's arithmetic rate wins
    auto yt = torch::from_blob(y, {rows, out_});
    torch::addmm_out(yt, bias_, torch::from_blob(const_cast<float*>(x), {rows, in_}), weight_.t());
    return;
  }
  if (format_ == WeightFormat::Int8) {  // y = scale_w[o] scale_x[r] (q_w . q_x) + b
    thread_local std::vector<int16_t> xq;
    thread_local std::vector<float> x_scale;
    if (int64_t(xq.size()) < rows * in_) xq.resize(size_t(rows * in_));
    if (int64_t(x_scale.size()) < rows) x_scale.resize(size_t(rows));
    for (int64_t r = 0; r < rows; ++r)
      x_scale[r] = quantize_activations(x + r * in_, in_, levels_, xq.data() + r * in_);
    rows_product_int16(weight_.data_ptr<int8_t>(), xq.data(), rows, in_, out_, y);
    const float* s = scale_.data_ptr<float>();
    for (int64_t r = 0; r < rows; ++r)
      for (int64_t o = 0; o < out_; ++o) y[r * out_ + o] = y[r * out_ + o] * (s[o] * x_scale[r]) + b[o];
    return;
  }
  rows_product(weight_.data_ptr<float>(), x, rows, in_, out_, y);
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
  const bool vectors = has_avx2() && head_dim % 8 == 0;
  for (int64_t h = 0; h < heads; ++h) {
    const float* qh = q + h * head_dim;
    const float* kh = keys + h * capacity * head_dim;
    const float* vh = values + h * capacity * head_dim;
    float* oh = out + h * head_dim;
    if (vectors) {
      attend_head_avx2(qh, kh, vh, head_dim, n, scale, scores, oh);
      continue;
    }
    float top = -INFINITY;
    for (int64_t j = 0; j < n; ++j) {
      scores[j] = dot(qh, kh + j * head_dim, head_dim) * scale;
      top = std::max(top, scores[j]);
    }
    float total = 0;
    for (int64_t j = 0; j < n; ++j) total += (scores[j] = std::exp(scores[j] - top));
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
  if (has_avx2()) return gelu_avx2(x, n);
  for (int64_t i = 0; i < n; ++i) x[i] = gelu_of(x[i]);
}

}  // namespace arflow
