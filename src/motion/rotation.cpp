#include "arflow/rotation.h"

#include <cmath>

#include "arflow/cpu_loops.h"
#include "arflow/errors.h"
#include "arflow/skeleton.h"

namespace arflow {

using torch::indexing::Ellipsis;
using torch::indexing::Slice;

namespace {

void check_last_dims(const torch::Tensor& x, std::initializer_list<int64_t> dims, const char* what) {
  const auto n = static_cast<int64_t>(dims.size());
  bool ok = x.dim() >= n;
  int64_t i = 0;
  for (int64_t d : dims) {
    ok = ok && x.size(x.dim() - n + i) == d;
    ++i;
  }
  if (!ok) fail(what, "unexpected shape " + c10::str(x.sizes()));
}

// sqrt(max(x, 0)) with a zero (not infinite) gradient where x <= 0.
torch::Tensor sqrt_positive_part(const torch::Tensor& x) {
  auto positive = x > 0;
  return torch::where(positive, torch::sqrt(torch::where(positive, x, torch::ones_like(x))), torch::zeros_like(x));
}

// Whether a conversion of `x` ([...,item]) takes plain loops: at most the rotations of
// kMostFramesInLoops frames (each of LibTorch's ~60 small ops per conversion costs more than the
// arithmetic there). The same numbers as the ops, computed in double (tests: 1e-6 in float, 1e-12
// in double).
bool in_loops(const torch::Tensor& x, int64_t item) { return takes_cpu_loops({x}, item * kNumRows, true); }

// x [...,in_shape] -> [...,out_shape] in x's dtype, by f(in, out) on each item's doubles.
template <class F>
torch::Tensor per_item(const torch::Tensor& x, std::initializer_list<int64_t> in_shape,
                       std::initializer_list<int64_t> out_shape, F f) {
  auto in = x.to(torch::kFloat64).contiguous();
  auto shape = x.sizes().vec();
  int64_t item_in = 1;
  for (int64_t d : in_shape) {
    shape.pop_back();
    item_in *= d;
  }
  int64_t item_out = 1;
  for (int64_t d : out_shape) {
    shape.push_back(d);
    item_out *= d;
  }
  auto out = torch::empty(shape, in.options());
  const double* a = in.data_ptr<double>();
  double* b = out.data_ptr<double>();
  const int64_t n = x.numel() / item_in;
  for (int64_t i = 0; i < n; ++i) f(a + i * item_in, b + i * item_out);
  return out.to(x.scalar_type());
}

// The loops' items, each what its tensor function below computes.
void axis_angle_to_matrix_of(const double* r, double* R) {  // [3] -> [3,3]
  const double x = r[0], y = r[1], z = r[2], t2 = x * x + y * y + z * z;
  const bool small = t2 < 1e-6;
  const double t = std::sqrt(small ? 1.0 : t2);
  const double A = small ? 1 - t2 / 6 : std::sin(t) / t, B = small ? 0.5 - t2 / 24 : (1 - std::cos(t)) / t2;
  // R = I + A K + B K^2, K = [r]_x, K^2 = r r^T - t2 I
  const double rows[9] = {1 + B * (x * x - t2), -A * z + B * x * y,   A * y + B * x * z,
                          A * z + B * x * y,    1 + B * (y * y - t2), -A * x + B * y * z,
                          -A * y + B * x * z,   A * x + B * y * z,    1 + B * (z * z - t2)};
  std::copy_n(rows, 9, R);
}

void matrix_to_quaternion_of(const double* m, double* q) {  // [3,3] -> [4]
  auto M = [&](int i, int j) { return m[3 * i + j]; };
  auto spp = [](double v) { return v > 0 ? std::sqrt(v) : 0.0; };
  const double q_abs[4] = {spp(1 + M(0, 0) + M(1, 1) + M(2, 2)), spp(1 + M(0, 0) - M(1, 1) - M(2, 2)),
                           spp(1 - M(0, 0) + M(1, 1) - M(2, 2)), spp(1 - M(0, 0) - M(1, 1) + M(2, 2))};
  const double cands[4][4] = {{q_abs[0] * q_abs[0], M(2, 1) - M(1, 2), M(0, 2) - M(2, 0), M(1, 0) - M(0, 1)},
                              {M(2, 1) - M(1, 2), q_abs[1] * q_abs[1], M(1, 0) + M(0, 1), M(0, 2) + M(2, 0)},
                              {M(0, 2) - M(2, 0), M(1, 0) + M(0, 1), q_abs[2] * q_abs[2], M(1, 2) + M(2, 1)},
                              {M(1, 0) - M(0, 1), M(2, 0) + M(0, 2), M(2, 1) + M(1, 2), q_abs[3] * q_abs[3]}};
  int best = 0;  // the first largest, as argmax
  for (int k = 1; k < 4; ++k)
    if (q_abs[k] > q_abs[best]) best = k;
  const double denom = 2 * std::max(q_abs[best], 0.1);
  double norm = 0;
  for (int k = 0; k < 4; ++k) norm += (cands[best][k] / denom) * (cands[best][k] / denom);
  norm = std::sqrt(norm);
  const double sign = cands[best][0] / denom / norm < 0 ? -1 : 1;
  for (int k = 0; k < 4; ++k) q[k] = sign * cands[best][k] / denom / norm;
}

void quaternion_to_axis_angle_of(const double* q_in, double* aa) {  // [4] -> [3]
  const double sign = q_in[0] < 0 ? -1 : 1, w = sign * q_in[0];
  const double x = sign * q_in[1], y = sign * q_in[2], z = sign * q_in[3], s2 = x * x + y * y + z * z;
  const bool small = s2 < 1e-12;
  const double s = std::sqrt(small ? 1.0 : s2);
  const double factor = small ? 2.0 / w : 2.0 * std::atan2(s, w) / s;
  aa[0] = x * factor;
  aa[1] = y * factor;
  aa[2] = z * factor;
}

void rotation_6d_to_matrix_of(const double* d, double* R) {  // [6] -> [3,3]
  const double* a1 = d;
  const double* a2 = d + 3;
  const double n1 = std::max(std::sqrt(a1[0] * a1[0] + a1[1] * a1[1] + a1[2] * a1[2]), 1e-8);
  const double b1[3] = {a1[0] / n1, a1[1] / n1, a1[2] / n1};
  const double along = b1[0] * a2[0] + b1[1] * a2[1] + b1[2] * a2[2];
  double b2[3] = {a2[0] - along * b1[0], a2[1] - along * b1[1], a2[2] - along * b1[2]};
  const double n2 = std::max(std::sqrt(b2[0] * b2[0] + b2[1] * b2[1] + b2[2] * b2[2]), 1e-8);
  for (double& v : b2) v /= n2;
  const double rows[9] = {b1[0],
                          b1[1],
                          b1[2],
                          b2[0],
                          b2[1],
                          b2[2],
                          b1[1] * b2[2] - b1[2] * b2[1],
                          b1[2] * b2[0] - b1[0] * b2[2],
                          b1[0] * b2[1] - b1[1] * b2[0]};
  std::copy_n(rows, 9, R);
}

}  // namespace

torch::Tensor skew(const torch::Tensor& v) {
  check_last_dims(v, {3}, "skew");
  auto x = v.select(-1, 0), y = v.select(-1, 1), z = v.select(-1, 2);
  auto o = torch::zeros_like(x);
  return torch::stack({o, -z, y, z, o, -x, -y, x, o}, -1).reshape([&] {
    auto s = v.sizes().vec();
    s.back() = 3;
    s.push_back(3);
    return s;
  }());
}

torch::Tensor axis_angle_to_matrix(const torch::Tensor& aa) {
  check_last_dims(aa, {3}, "axis_angle_to_matrix");
  if (in_loops(aa, 3)) return per_item(aa, {3}, {3, 3}, axis_angle_to_matrix_of);
  // R = I + A K + B K^2 with K = [aa]_x, A = sin(theta)/theta, B = (1-cos(theta))/theta^2.
  auto theta2 = (aa * aa).sum(-1, /*keepdim=*/true).unsqueeze(-1);  // [...,1,1]
  auto small = theta2 < 1e-6;
  auto safe2 = torch::where(small, torch::ones_like(theta2), theta2);
  auto theta = torch::sqrt(safe2);
  auto A = torch::where(small, 1.0 - theta2 / 6.0, torch::sin(theta) / theta);
  auto B = torch::where(small, 0.5 - theta2 / 24.0, (1.0 - torch::cos(theta)) / safe2);
  auto K = skew(aa);
  auto eye = torch::eye(3, aa.options()).expand_as(K);
  return eye + A * K + B * torch::matmul(K, K);
}

torch::Tensor matrix_to_quaternion(const torch::Tensor& R) {
  check_last_dims(R, {3, 3}, "matrix_to_quaternion");
  if (in_loops(R, 9)) return per_item(R, {3, 3}, {4}, matrix_to_quaternion_of);
  auto m = [&](int i, int j) { return R.select(-2, i).select(-1, j); };
  auto m00 = m(0, 0), m11 = m(1, 1), m22 = m(2, 2);
  // |q_k| * 2 for k = w, x, y, z
  auto q_abs = sqrt_positive_part(
      torch::stack({1 + m00 + m11 + m22, 1 + m00 - m11 - m22, 1 - m00 + m11 - m22, 1 - m00 - m11 + m22}, -1));
  auto w2 = q_abs.select(-1, 0), x2 = q_abs.select(-1, 1), y2 = q_abs.select(-1, 2), z2 = q_abs.select(-1, 3);
  // Four candidate quaternions (each scaled by 2|q_k|), one per pivot.
  auto cands = torch::stack({torch::stack({w2 * w2, m(2, 1) - m(1, 2), m(0, 2) - m(2, 0), m(1, 0) - m(0, 1)}, -1),
                             torch::stack({m(2, 1) - m(1, 2), x2 * x2, m(1, 0) + m(0, 1), m(0, 2) + m(2, 0)}, -1),
                             torch::stack({m(0, 2) - m(2, 0), m(1, 0) + m(0, 1), y2 * y2, m(1, 2) + m(2, 1)}, -1),
                             torch::stack({m(1, 0) - m(0, 1), m(2, 0) + m(0, 2), m(2, 1) + m(1, 2), z2 * z2}, -1)},
                            -2);  // [...,4,4]
  auto denom = 2.0 * q_abs.clamp_min(0.1).unsqueeze(-1);
  cands = cands / denom;
  auto best = q_abs.argmax(-1, /*keepdim=*/true);  // [...,1]
  auto index_shape = q_abs.sizes().vec();
  index_shape.back() = 1;
  index_shape.push_back(4);
  auto idx = best.unsqueeze(-1).expand(index_shape);  // [...,1,4]
  auto q = cands.gather(-2, idx).squeeze(-2);
  q = q / q.norm(2, -1, true);
  return torch::where(q.select(-1, 0).unsqueeze(-1) < 0, -q, q);
}

torch::Tensor quaternion_to_axis_angle(const torch::Tensor& q_in) {
  check_last_dims(q_in, {4}, "quaternion_to_axis_angle");
  if (in_loops(q_in, 4)) return per_item(q_in, {4}, {3}, quaternion_to_axis_angle_of);
  auto q = torch::where(q_in.select(-1, 0).unsqueeze(-1) < 0, -q_in, q_in);
  auto xyz = q.index({Ellipsis, Slice(1, 4)});
  auto w = q.index({Ellipsis, Slice(0, 1)});
  auto s2 = (xyz * xyz).sum(-1, true);
  auto small = s2 < 1e-12;
  auto s = torch::sqrt(torch::where(small, torch::ones_like(s2), s2));
  auto half = torch::atan2(s, w);
  // aa = xyz * angle / sin(half); as s -> 0: angle/sin(half) -> 2/w (1 + s^2/(6 w^2)) ~ 2/w.
  auto factor = torch::where(small, 2.0 / w, 2.0 * half / s);
  return xyz * factor;
}

torch::Tensor matrix_to_axis_angle(const torch::Tensor& R) { return quaternion_to_axis_angle(matrix_to_quaternion(R)); }

torch::Tensor matrix_to_rotation_6d(const torch::Tensor& R) {
  check_last_dims(R, {3, 3}, "matrix_to_rotation_6d");
  auto shape = R.sizes().vec();
  shape.pop_back();
  shape.back() = 6;
  return R.index({Ellipsis, Slice(0, 2), Slice()}).reshape(shape);
}

torch::Tensor rotation_6d_to_matrix(const torch::Tensor& d6) {
  check_last_dims(d6, {6}, "rotation_6d_to_matrix");
  if (in_loops(d6, 6)) return per_item(d6, {6}, {3, 3}, rotation_6d_to_matrix_of);
  auto a1 = d6.index({Ellipsis, Slice(0, 3)});
  auto a2 = d6.index({Ellipsis, Slice(3, 6)});
  auto b1 = a1 / a1.norm(2, -1, true).clamp_min(1e-8);
  auto b2 = a2 - (b1 * a2).sum(-1, true) * b1;
  b2 = b2 / b2.norm(2, -1, true).clamp_min(1e-8);
  auto b3 = torch::cross(b1, b2, -1);
  return torch::stack({b1, b2, b3}, -2);
}

torch::Tensor axis_angle_to_rotation_6d(const torch::Tensor& aa) {
  return matrix_to_rotation_6d(axis_angle_to_matrix(aa));
}

torch::Tensor rotation_6d_to_axis_angle(const torch::Tensor& d6) {
  return matrix_to_axis_angle(rotation_6d_to_matrix(d6));
}

torch::Tensor slerp(const torch::Tensor& q0, const torch::Tensor& q1_in, const torch::Tensor& w_in) {
  check_last_dims(q0, {4}, "slerp");
  check_last_dims(q1_in, {4}, "slerp");
  auto dot = (q0 * q1_in).sum(-1, true);
  auto q1 = torch::where(dot < 0, -q1_in, q1_in);  // q and -q are one rotation: take the short arc
  dot = dot.abs().clamp_max(1.0);
  auto w = w_in.unsqueeze(-1).to(q0.dtype());
  auto omega = torch::acos(dot);
  auto s = torch::sin(omega);
  auto near = s < 1e-6;  // (nearly) the same rotation: linear interpolation, then normalise
  auto safe_s = torch::where(near, torch::ones_like(s), s);
  auto a = torch::where(near, 1 - w, torch::sin((1 - w) * omega) / safe_s);
  auto b = torch::where(near, w, torch::sin(w * omega) / safe_s);
  auto q = a * q0 + b * q1;
  return q / q.norm(2, -1, true);
}

}  // namespace arflow
