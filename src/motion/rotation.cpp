#include "arflow/rotation.h"

#include "arflow/errors.h"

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
