#include "arflow/physics.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <cmath>
#include <limits>
#include <vector>

#include "arflow/cpu_loops.h"
#include "arflow/errors.h"

namespace arflow {

namespace {

constexpr int64_t kChunkFrames = 256;  // frames at a time: pair tables [256,54,54] stay small

Capsules narrow_frames(const Capsules& c, int64_t first, int64_t n) {
  return {c.start.narrow(0, first, n), c.end.narrow(0, first, n), c.radius};
}

// Capsule pairs that overlap: [K,3] rows (frame, capsule of a, capsule of b). Three tests, each
// on what the cheaper one before it kept: the two bodies' bounding boxes per frame, the capsules'
// bounding spheres per pair, then the exact segment distance.
torch::Tensor overlapping_pairs(const Capsules& a_in, const Capsules& b_in) {
  auto box = [](const Capsules& c) {  // [n,3] each
    auto r = c.radius.view({1, -1, 1});
    return std::make_pair(std::get<0>(torch::minimum(c.start, c.end).sub(r).min(1)),
                          std::get<0>(torch::maximum(c.start, c.end).add(r).max(1)));
  };
  auto [lo_a, hi_a] = box(a_in);
  auto [lo_b, hi_b] = box(b_in);
  auto frames = ((lo_a < hi_b) & (lo_b < hi_a)).all(-1).nonzero().squeeze(-1);  // [n']
  if (frames.size(0) == 0) return torch::zeros({0, 3}, torch::kLong);
  const Capsules a{a_in.start.index_select(0, frames), a_in.end.index_select(0, frames), a_in.radius};
  const Capsules b{b_in.start.index_select(0, frames), b_in.end.index_select(0, frames), b_in.radius};
  auto centre = [](const Capsules& c) { return (c.start + c.end) / 2; };
  auto bound = [](const Capsules& c) { return (c.end - c.start).norm(2, -1) / 2 + c.radius; };  // [n',C]
  auto gap =
      (centre(a).unsqueeze(-2) - centre(b).unsqueeze(-3)).norm(2, -1) - bound(a).unsqueeze(-1) - bound(b).unsqueeze(-2);
  auto near = (gap < 0).nonzero();  // [K',3]
  if (near.size(0) == 0) return near;
  auto f = near.select(1, 0), i = near.select(1, 1), j = near.select(1, 2);
  auto d =
      segment_segment_distance(a.start.index({f, i}), a.end.index({f, i}), b.start.index({f, j}), b.end.index({f, j}));
  auto keep = (d < a.radius.index_select(0, i) + b.radius.index_select(0, j)).nonzero().squeeze(-1);
  auto pairs = near.index_select(0, keep);
  pairs.select(1, 0).copy_(frames.index_select(0, pairs.select(1, 0)));  // back to the caller's frame numbers
  return pairs;
}

void check_capsules(const Capsules& a, const Capsules& b, const char* who) {
  if (a.start.dim() != 3 || b.start.dim() != 3 || a.start.size(0) != b.start.size(0) || a.start.size(-1) != 3)
    fail(who, "capsules must be [N,C,3] with the same N, got " + c10::str(a.start.sizes()) + " and " +
                  c10::str(b.start.sizes()));
}

constexpr double kInfinity = std::numeric_limits<double>::infinity();
constexpr int64_t kMaxColumns = 50'000'000;  // lattice columns of one frame: 500 m² of floor at 1 cm

struct Span {  // heights lo <= y <= hi
  double lo, hi;
};

// The heights where the vertical line through (x, z) is inside the capsule s -> e (radius r): one
// span, since a capsule is convex, and the union of the parts inside its two end spheres and its
// finite cylinder, each in closed form. s, e: 3 doubles each. Empty (lo > hi) when the line misses.
Span vertical_span(double x, double z, const double* s, const double* e, double r) {
  Span span{kInfinity, -kInfinity};
  auto add = [&](double lo, double hi) {
    span.lo = std::min(span.lo, lo);
    span.hi = std::max(span.hi, hi);
  };
  for (const double* c : {s, e}) {  // end spheres
    const double q = r * r - (x - c[0]) * (x - c[0]) - (z - c[2]) * (z - c[2]);
    if (q >= 0) add(c[1] - std::sqrt(q), c[1] + std::sqrt(q));
  }
  const double d[3] = {e[0] - s[0], e[1] - s[1], e[2] - s[2]};
  const double dd = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
  if (dd < 1e-18) return span;  // a sphere
  // The point p(y) = (x, y, z): w = p - s = w0 + y e_y; its axis parameter u = (a0 + y d_y) / dd must
  // be in [0, 1], and its squared distance to the axis, A y² + B y + C0, at most r².
  const double w0[3] = {x - s[0], -s[1], z - s[2]};
  const double a0 = w0[0] * d[0] + w0[1] * d[1] + w0[2] * d[2];
  double lo = -kInfinity, hi = kInfinity;
  if (d[1] != 0) {
    const double u0 = -a0 / d[1], u1 = (dd - a0) / d[1];
    lo = std::min(u0, u1);
    hi = std::max(u0, u1);
  } else if (a0 < 0 || a0 > dd) {
    return span;  // a level axis: the line passes beside the cylinder's ends
  }
  const double A = 1 - d[1] * d[1] / dd, B = 2 * (w0[1] - a0 * d[1] / dd);
  const double C0 = w0[0] * w0[0] + w0[1] * w0[1] + w0[2] * w0[2] - a0 * a0 / dd - r * r;
  if (A > 1e-12) {
    const double disc = B * B - 4 * A * C0;
    if (disc < 0) return span;
    lo = std::max(lo, (-B - std::sqrt(disc)) / (2 * A));
    hi = std::min(hi, (-B + std::sqrt(disc)) / (2 * A));
  } else if (C0 > 0) {
    return span;  // a vertical axis: the distance to it does not change with y
  }
  if (lo <= hi) add(lo, hi);
  return span;
}

// The lattice indices k whose cell centres (k + 1/2) h lie in [lo, hi]: first and last (last < first
// when none).
std::pair<int64_t, int64_t> lattice_range(double lo, double hi, double h) {
  return {int64_t(std::ceil(lo / h - 0.5)), int64_t(std::floor(hi / h - 0.5))};
}

// Sorts spans and merges the overlapping ones: in place, returns the merged count.
size_t merge_spans(std::vector<Span>& spans) {
  std::sort(spans.begin(), spans.end(), [](const Span& p, const Span& q) { return p.lo < q.lo; });
  size_t n = 0;
  for (const auto& sp : spans) {
    if (n > 0 && sp.lo <= spans[n - 1].hi)
      spans[n - 1].hi = std::max(spans[n - 1].hi, sp.hi);
    else
      spans[n++] = sp;
  }
  spans.resize(n);
  return n;
}

// The capsules of one body in one frame that take part: pointers to their ends, radius, and their
// lattice column ranges in x and z.
struct FrameCapsule {
  const double *s, *e;
  double r;
  int64_t x0, x1, z0, z1;
};

std::vector<FrameCapsule> frame_capsules(const Capsules& c, int64_t frame, const std::vector<bool>& used, double h) {
  const int64_t C = c.start.size(1);
  const double* start = c.start.data_ptr<double>() + frame * C * 3;
  const double* end = c.end.data_ptr<double>() + frame * C * 3;
  const double* radius = c.radius.data_ptr<double>();
  std::vector<FrameCapsule> out;
  for (int64_t k = 0; k < C; ++k) {
    if (!used[k]) continue;
    const double *s = start + 3 * k, *e = end + 3 * k, r = radius[k];
    auto [x0, x1] = lattice_range(std::min(s[0], e[0]) - r, std::max(s[0], e[0]) + r, h);
    auto [z0, z1] = lattice_range(std::min(s[2], e[2]) - r, std::max(s[2], e[2]) + r, h);
    out.push_back({s, e, r, x0, x1, z0, z1});
  }
  return out;
}

// The vertical spans of a body's capsules in each lattice column of the box [x0, x1] x [z0, z1]
// (column (ix, iz) at index (ix - x0) * nz + iz - z0), merged per column.
void column_spans(const std::vector<FrameCapsule>& body, int64_t x0, int64_t x1, int64_t z0, int64_t z1, double h,
                  std::vector<std::vector<Span>>& columns) {
  const int64_t nz = z1 - z0 + 1;
  for (auto& column : columns) column.clear();
  for (const auto& c : body) {
    for (int64_t ix = std::max(x0, c.x0); ix <= std::min(x1, c.x1); ++ix)
      for (int64_t iz = std::max(z0, c.z0); iz <= std::min(z1, c.z1); ++iz) {
        auto span = vertical_span((double(ix) + 0.5) * h, (double(iz) + 0.5) * h, c.s, c.e, c.r);
        if (span.lo <= span.hi) columns[(ix - x0) * nz + iz - z0].push_back(span);
      }
  }
  for (auto& column : columns)
    if (column.size() > 1) merge_spans(column);
}

// The lattice cells (centres at (i + 1/2) h on the world grid) inside both bodies in one frame,
// counted column by column: in each vertical lattice column, each body's capsules cover merged
// spans of heights in closed form, and the cells inside both are the centres in the overlap of
// the two. Only the capsules in `used_a` / `used_b` (those of overlapping pairs: a point inside
// both bodies is inside a capsule of a and a capsule of b that overlap) and the columns inside
// both of their boxes are visited, so the cost grows with the footprint, not the volume.
int64_t cells_inside_both(const Capsules& a, const Capsules& b, int64_t frame, const std::vector<bool>& used_a,
                          const std::vector<bool>& used_b, double h, std::vector<std::vector<Span>> (&columns)[2]) {
  const auto ca = frame_capsules(a, frame, used_a, h), cb = frame_capsules(b, frame, used_b, h);
  auto box = [](const std::vector<FrameCapsule>& body) {
    std::array<int64_t, 4> out{INT64_MAX, INT64_MIN, INT64_MAX, INT64_MIN};
    for (const auto& c : body) {
      out[0] = std::min(out[0], c.x0), out[1] = std::max(out[1], c.x1);
      out[2] = std::min(out[2], c.z0), out[3] = std::max(out[3], c.z1);
    }
    return out;
  };
  const auto ba = box(ca), bb = box(cb);
  const int64_t x0 = std::max(ba[0], bb[0]), x1 = std::min(ba[1], bb[1]);
  const int64_t z0 = std::max(ba[2], bb[2]), z1 = std::min(ba[3], bb[3]);
  if (x1 < x0 || z1 < z0) return 0;
  if ((x1 - x0 + 1) > kMaxColumns / (z1 - z0 + 1))
    fail("intersection_volume", "bodies over 500 m² of floor at this resolution");
  const int64_t n = (x1 - x0 + 1) * (z1 - z0 + 1);
  for (auto& c : columns) c.resize(size_t(n));
  column_spans(ca, x0, x1, z0, z1, h, columns[0]);
  column_spans(cb, x0, x1, z0, z1, h, columns[1]);
  int64_t cells = 0;
  for (int64_t k = 0; k < n; ++k) {
    const auto &p = columns[0][size_t(k)], &q = columns[1][size_t(k)];
    for (size_t i = 0, j = 0; i < p.size() && j < q.size();) {  // the overlaps of two sorted, disjoint span lists
      auto [first, last] = lattice_range(std::max(p[i].lo, q[j].lo), std::min(p[i].hi, q[j].hi), h);
      cells += std::max<int64_t>(0, last - first + 1);
      if (p[i].hi < q[j].hi)
        ++i;
      else
        ++j;
    }
  }
  return cells;
}

}  // namespace

Intersection intersect(const Capsules& a_in, const Capsules& b_in, double h) {
  check_capsules(a_in, b_in, "intersect");
  if (!(h > 0)) fail("intersect", "the resolution must be positive");
  torch::NoGradGuard no_grad;
  auto to64 = [](const Capsules& c) {
    return Capsules{c.start.to(torch::kCPU, torch::kFloat64), c.end.to(torch::kCPU, torch::kFloat64),
                    c.radius.to(torch::kCPU, torch::kFloat64)};
  };
  const auto a_all = to64(a_in), b_all = to64(b_in);
  const int64_t N = a_all.start.size(0);
  Intersection out{torch::zeros({N}, torch::kFloat64), torch::zeros({N}, torch::kBool)};
  auto a_data = Capsules{a_all.start.contiguous(), a_all.end.contiguous(), a_all.radius.contiguous()};
  auto b_data = Capsules{b_all.start.contiguous(), b_all.end.contiguous(), b_all.radius.contiguous()};
  auto volume = out.volume.accessor<double, 1>();
  const int64_t Ca = a_all.start.size(1), Cb = b_all.start.size(1);
  std::vector<std::vector<Span>> columns[2];
  for (int64_t first = 0; first < N; first += kChunkFrames) {
    const int64_t n = std::min(kChunkFrames, N - first);
    auto pairs = overlapping_pairs(narrow_frames(a_all, first, n), narrow_frames(b_all, first, n));  // sorted by frame
    if (pairs.size(0) == 0) continue;
    out.intersects.narrow(0, first, n).index_fill_(0, pairs.select(1, 0), true);
    if (h == std::numeric_limits<double>::infinity()) continue;
    auto rows = pairs.accessor<int64_t, 2>();
    for (int64_t k = 0; k < rows.size(0);) {  // one frame's pairs at a time
      const int64_t frame = rows[k][0];
      std::vector<bool> used_a(size_t(Ca), false), used_b(size_t(Cb), false);
      for (; k < rows.size(0) && rows[k][0] == frame; ++k)
        used_a[size_t(rows[k][1])] = used_b[size_t(rows[k][2])] = true;
      volume[first + frame] =
          double(cells_inside_both(a_data, b_data, first + frame, used_a, used_b, h, columns)) * h * h * h;
    }
  }
  return out;
}

torch::Tensor capsules_intersect(const Capsules& a, const Capsules& b) {
  return intersect(a, b, std::numeric_limits<double>::infinity()).intersects;
}

torch::Tensor intersection_volume(const Capsules& a, const Capsules& b, double h) { return intersect(a, b, h).volume; }

namespace {

// The foot joints of a person: joints [...,T,55,3] -> [...,T,4,3] (kFootJoints order).
torch::Tensor foot_joints(const torch::Tensor& joints) {
  return joints.index_select(-2, torch::tensor(std::vector<int64_t>(kFootJoints, kFootJoints + 4)).to(joints.device()));
}

}  // namespace

torch::Tensor foot_floor(const torch::Tensor& joints, bool causal, const torch::Tensor& real) {
  auto height = foot_joints(joints).select(-1, 1);  // [...,T,4]
  if (real.defined()) height = height.masked_fill(~real.to(torch::kBool).unsqueeze(-1), 1e9);
  if (causal) return std::get<0>(height.cummin(-2));
  return std::get<0>(height.min(-2, true));
}

torch::Tensor foot_contacts(const torch::Tensor& joints, const torch::Tensor& floor) {
  auto height = foot_joints(joints).select(-1, 1);
  return height < floor + kFootContactHeight;
}

FootSteps foot_steps(const torch::Tensor& joints, const torch::Tensor& floor, const torch::Tensor& planted_by) {
  const int64_t T = joints.size(-3);
  auto feet = foot_joints(joints);
  auto contact = foot_contacts((planted_by.defined() ? planted_by : joints).detach(), floor);
  auto both = contact.narrow(-2, 1, T - 1) & contact.narrow(-2, 0, T - 1);
  auto move =
      (feet.narrow(-3, 1, T - 1) - feet.narrow(-3, 0, T - 1)) * torch::tensor({1.0, 0.0, 1.0}, joints.options());
  return {move, both};
}

namespace {

// Second differences of joint positions along time: [...,T,55,3] -> [...,T-2,55,3].
torch::Tensor joint_acceleration(const torch::Tensor& joints) {
  const int64_t T = joints.size(-3);
  return joints.narrow(-3, 2, T - 2) - 2 * joints.narrow(-3, 1, T - 2) + joints.narrow(-3, 0, T - 2);
}

}  // namespace

PhysicalSums physical_sums(const torch::Tensor& joints_in) {
  if (joints_in.dim() != 5 || joints_in.size(1) != 2 || joints_in.size(3) != kNumJoints || joints_in.size(4) != 3)
    fail("physical_metrics", "joints must be [N,2,T,55,3], got " + c10::str(joints_in.sizes()));
  torch::NoGradGuard no_grad;
  auto joints = joints_in.to(torch::kCPU, torch::kFloat64);
  const int64_t N = joints.size(0), T = joints.size(2);
  auto known = joints.select(1, 0), other = joints.select(1, 1);  // [N,T,55,3]
  auto zeros = [&] { return torch::zeros({N}, torch::kFloat64); };
  PhysicalSums s{zeros(), zeros(), zeros(), zeros(), zeros(), zeros(), T};
  if (N * T == 0) return s;
  auto a = body_capsules(known.reshape({-1, kNumJoints, 3})), b = body_capsules(other.reshape({-1, kNumJoints, 3}));
  const auto both = intersect(a, b);
  s.volume_m3 = both.volume.reshape({N, T}).sum(1);
  s.intersecting = both.intersects.reshape({N, T}).to(torch::kFloat64).sum(1);
  if (T > 1) {
    auto steps = foot_steps(other, foot_floor(known));  // move [N,T-1,4,3], both [N,T-1,4]
    s.contacts = steps.both.to(torch::kFloat64).sum({1, 2});
    s.slide_m = (steps.move.norm(2, -1) * steps.both).sum({1, 2});
  }
  if (T > 2) {
    auto accel = joint_acceleration(other).norm(2, -1);  // [N,T-2,55]
    s.acceleration_m = accel.sum({1, 2});
    s.accelerations = torch::full({N}, double(accel.size(1) * accel.size(2)), torch::kFloat64);
  }
  return s;
}

PhysicalMetrics physical_metrics(const PhysicalSums& s, const torch::Tensor& rows) {
  auto total = [&](const torch::Tensor& x) {
    return (rows.defined() ? x.index_select(0, rows) : x).sum().item<double>();
  };
  PhysicalMetrics m;
  m.frames = (rows.defined() ? rows.size(0) : s.volume_m3.size(0)) * s.frames_each;
  if (m.frames == 0) return m;
  m.iv_cm3 = total(s.volume_m3) / double(m.frames) * 1e6;
  m.if_percent = total(s.intersecting) / double(m.frames) * 100;
  const double contacts = total(s.contacts), accelerations = total(s.accelerations);
  if (contacts > 0) m.skate_cm = total(s.slide_m) / contacts * 100;
  if (accelerations > 0) m.jitter_mm = total(s.acceleration_m) / accelerations * 1000;
  return m;
}

PhysicalMetrics physical_metrics(const torch::Tensor& joints) { return physical_metrics(physical_sums(joints)); }

namespace {

// Capsule pairs (frame, my capsule, their capsule) of two collision bodies [F,26,3] whose surfaces
// come within `reach` metres: bounding spheres first, then the exact segment distance. Only their
// axis points can have clearance < reach (clearance >= segment distance - both radii).
torch::Tensor reach_candidates(const Capsules& me, const Capsules& them, double reach) {
  torch::NoGradGuard no_grad;
  auto sphere = [](const Capsules& c) {  // bounding sphere of each capsule: centre [F,C,3], radius [F,C]
    return std::make_pair((c.start + c.end) / 2, (c.end - c.start).norm(2, -1) / 2 + c.radius);
  };
  auto [c_me, r_me] = sphere(me);
  auto [c_them, r_them] = sphere(them);
  auto gap = (c_me.unsqueeze(-2) - c_them.unsqueeze(-3)).norm(2, -1) - r_me.unsqueeze(-1) - r_them.unsqueeze(-2);
  auto near = (gap < reach).nonzero();
  if (near.size(0) == 0) return near;
  auto f = near.select(1, 0), i = near.select(1, 1), j = near.select(1, 2);
  auto d = segment_segment_distance(me.start.index({f, i}), me.end.index({f, i}), them.start.index({f, j}),
                                    them.end.index({f, j}));
  auto keep = (d - me.radius.index_select(0, i) - them.radius.index_select(0, j) < reach).nonzero().squeeze(-1);
  return near.index_select(0, keep);  // still ordered by frame, then my capsule
}

void check_pair_joints(const torch::Tensor& joints, const torch::Tensor& other, const char* who) {
  if (joints.sizes() != other.sizes() || joints.dim() < 3 || joints.size(-2) != kNumJoints || joints.size(-1) != 3)
    fail(who,
         "two [...,T,55,3] of the same shape, got " + c10::str(joints.sizes()) + " and " + c10::str(other.sizes()));
}

// The distance between segments p1 -> q1 and p2 -> q2 (3 doubles each): segment_segment_distance's
// closest points (Ericson 5.1.9), case by case.
double segment_distance(const double* p1, const double* q1, const double* p2, const double* q2) {
  constexpr double eps = 1e-24;
  double d1[3], d2[3], r[3];
  for (int k = 0; k < 3; ++k) d1[k] = q1[k] - p1[k], d2[k] = q2[k] - p2[k], r[k] = p1[k] - p2[k];
  auto dot = [](const double* x, const double* y) { return x[0] * y[0] + x[1] * y[1] + x[2] * y[2]; };
  const double a = dot(d1, d1), e = dot(d2, d2), f = dot(d2, r);
  double s = 0, t = 0;
  if (a <= eps && e <= eps) {
    s = t = 0;
  } else if (a <= eps) {
    t = std::clamp(f / e, 0.0, 1.0);
  } else {
    const double c = dot(d1, r);
    if (e <= eps) {
      s = std::clamp(-c / a, 0.0, 1.0);
    } else {
      const double b = dot(d1, d2), denom = a * e - b * b;
      s = denom > 1e-9 * a * e ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
      t = (b * s + f) / e;
      if (t < 0) {
        t = 0, s = std::clamp(-c / a, 0.0, 1.0);
      } else if (t > 1) {
        t = 1, s = std::clamp((b - c) / a, 0.0, 1.0);
      }
    }
  }
  double gap = 0;
  for (int k = 0; k < 3; ++k) {
    const double g = p1[k] + s * d1[k] - p2[k] - t * d2[k];
    gap += g * g;
  }
  return std::sqrt(gap);
}

// Whether penetration_frames and penetration_loss_gradient take their loops (both run without
// autograd: the gradient is the loops' own).
bool few_cpu_frames(const torch::Tensor& joints, const torch::Tensor& other) {
  return takes_cpu_loops({joints, other}, kNumJoints * 3, false);
}

// The collision capsules' ends of two persons' joints (55 x 3 each) as doubles: ends [4C,3] =
// my starts, my ends, their starts, their ends.
template <typename T>
void capsule_ends(const T* mine, const T* theirs, std::vector<double>& ends) {
  const auto& table = collision_capsule_table();
  const size_t C = table.from.size();
  for (int person = 0; person < 2; ++person) {
    const T* J = person ? theirs : mine;
    for (size_t c = 0; c < C; ++c)
      for (int k = 0; k < 3; ++k) {
        ends[((2 * person) * C + c) * 3 + k] = J[table.from[c] * 3 + k];
        ends[((2 * person + 1) * C + c) * 3 + k] = J[table.to[c] * 3 + k];
      }
  }
}

// Whether my capsule i and their capsule j come within `reach` metres (capsule_ends' layout).
bool within_reach(const std::vector<double>& ends, size_t i, size_t j, double reach) {
  const auto& table = collision_capsule_table();
  const size_t C = table.from.size();
  return segment_distance(&ends[i * 3], &ends[(C + i) * 3], &ends[(2 * C + j) * 3], &ends[(3 * C + j) * 3]) -
             table.radius[i] - table.radius[j] <
         reach;
}

// v = p minus its nearest point on segment a -> b (point_segment_distance's, in double, with its
// clamp eps of the input's type) -> |v|^2.
double point_segment_offset(const double* p, const double* a, const double* b, double eps, double* v) {
  double ab[3], ap[3];
  for (int k = 0; k < 3; ++k) ab[k] = b[k] - a[k], ap[k] = p[k] - a[k];
  const double length2 = ab[0] * ab[0] + ab[1] * ab[1] + ab[2] * ab[2];
  const double u = std::clamp((ap[0] * ab[0] + ap[1] * ab[1] + ap[2] * ab[2]) / std::max(length2, eps), 0.0, 1.0);
  for (int k = 0; k < 3; ++k) v[k] = ap[k] - u * ab[k];
  return v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
}

// penetration_frames of a few CPU frames in plain loops (a stream step's 1-16: there the tensor
// version's ~40 small LibTorch ops cost more than the 26 x 26 segment distances). The same test,
// without the bounding spheres that only prune it. joints, other: [N,55,3] -> frames [N] bool.
template <typename T>
torch::Tensor penetration_frames_loops(const torch::Tensor& joints_in, const torch::Tensor& other_in, double reach) {
  auto joints = joints_in.contiguous(), other = other_in.contiguous();
  const int64_t N = joints.numel() / (kNumJoints * 3);
  auto frames = torch::zeros({N}, torch::kBool);
  bool* hit = frames.data_ptr<bool>();
  const auto& table = collision_capsule_table();
  const size_t C = table.from.size();
  std::vector<double> ends(4 * C * 3);
  for (int64_t n = 0; n < N; ++n) {
    capsule_ends(joints.template data_ptr<T>() + n * kNumJoints * 3, other.template data_ptr<T>() + n * kNumJoints * 3,
                 ends);
    for (size_t i = 0; i < C && !hit[n]; ++i)
      for (size_t j = 0; j < C && !hit[n]; ++j) hit[n] = within_reach(ends, i, j, reach);
  }
  return frames;
}

// The gradient of penetration_loss in `joints` in plain loops, for a few CPU frames (RE-GUID per
// stream step), in double: the same candidate pairs, nearest capsule per point (the first of
// equals) and hinge as penetration_loss, the other person fixed. A point's clearance moves along
// v / |v|, v = the point minus its nearest point on the other's axis, whether or not that nearest
// point is an end (point_segment_distance). joints, other: [N,55,3] -> [N,55,3].
template <typename T>
torch::Tensor penetration_gradient_loops(const torch::Tensor& joints_in, const torch::Tensor& other_in,
                                         double zeta_body, double zeta_touch) {
  auto joints = joints_in.contiguous(), other = other_in.contiguous();
  const int64_t N = joints.numel() / (kNumJoints * 3);
  auto grad = torch::zeros({N, kNumJoints, 3}, torch::kFloat64);
  const auto& table = collision_capsule_table();
  const size_t C = table.from.size();
  const auto touch_tensor = touch_capsules();
  const bool* touch = touch_tensor.data_ptr<bool>();
  const double reach = std::max(zeta_body, zeta_touch) * kPenetrationUnit;
  const double weight = 1.0 / (kPenetrationUnit * double(kCollisionPoints) * kGuidanceFrames);  // d hinge / d clearance
  const double eps = dot_clamp_eps(joints_in.scalar_type());  // point_segment_distance's clamp
  std::vector<double> ends(4 * C * 3);
  std::vector<char> candidate(C * C);
  for (int64_t n = 0; n < N; ++n) {
    capsule_ends(joints.template data_ptr<T>() + n * kNumJoints * 3, other.template data_ptr<T>() + n * kNumJoints * 3,
                 ends);
    for (size_t i = 0; i < C; ++i)
      for (size_t j = 0; j < C; ++j) candidate[i * C + j] = within_reach(ends, i, j, reach);
    double* g = grad.data_ptr<double>() + n * kNumJoints * 3;
    for (size_t i = 0; i < C; ++i)
      for (int k = 0; k < kPointsPerCapsule; ++k) {
        const double u = (k + 0.5) / kPointsPerCapsule;
        double p[3];
        for (int a = 0; a < 3; ++a) p[a] = ends[i * 3 + a] + u * (ends[(C + i) * 3 + a] - ends[i * 3 + a]);
        double best = std::numeric_limits<double>::infinity(), v[3] = {0, 0, 0}, d2_best = 0;
        size_t nearest = C;
        for (size_t j = 0; j < C; ++j) {
          if (!candidate[i * C + j]) continue;
          double w[3];
          const double d2 = point_segment_offset(p, &ends[(2 * C + j) * 3], &ends[(3 * C + j) * 3], eps, w);
          const double clearance = (d2 > 0 ? std::sqrt(std::max(d2, eps)) : 0.0) - table.radius[j] - table.radius[i];
          if (clearance < best) best = clearance, nearest = j, d2_best = d2, std::copy_n(w, 3, v);
        }
        if (nearest == C || d2_best <= eps) continue;  // the clamp's (or sqrt's at 0) zero gradient
        const double zeta = touch[i] || touch[nearest] ? zeta_touch : zeta_body;
        if (!(zeta - best / kPenetrationUnit > 0)) continue;  // the hinge is flat
        const double scale = -weight / std::sqrt(d2_best);
        for (int a = 0; a < 3; ++a) {
          g[table.from[i] * 3 + a] += (1 - u) * scale * v[a];
          g[table.to[i] * 3 + a] += u * scale * v[a];
        }
      }
  }
  return grad.to(joints_in.scalar_type()).view(joints_in.sizes());
}

}  // namespace

torch::Tensor penetration_frames(const torch::Tensor& joints, const torch::Tensor& other, double zeta) {
  check_pair_joints(joints, other, "penetration_frames");
  torch::NoGradGuard no_grad;
  const auto type = joints.scalar_type();
  if (few_cpu_frames(joints, other)) {
    auto sizes = joints.sizes().vec();
    sizes.resize(sizes.size() - 2);
    auto frames = type == torch::kFloat64 ? penetration_frames_loops<double>(joints, other, zeta * kPenetrationUnit)
                                          : penetration_frames_loops<float>(joints, other, zeta * kPenetrationUnit);
    return frames.reshape(sizes);
  }
  auto flat = [](const torch::Tensor& x) { return collision_capsules(x.reshape({-1, kNumJoints, 3})); };
  auto frames = torch::zeros({joints.numel() / (kNumJoints * 3)}, torch::dtype(torch::kBool).device(joints.device()));
  auto candidates = reach_candidates(flat(joints), flat(other), zeta * kPenetrationUnit);
  if (candidates.size(0) > 0) frames.index_fill_(0, candidates.select(1, 0), true);
  auto sizes = joints.sizes().vec();
  sizes.resize(sizes.size() - 2);
  return frames.reshape(sizes);
}

torch::Tensor touch_capsules() {
  // collision_capsules: capsule c < 24 is the bone ending at joint c + 1; 24, 25 are the hands.
  auto touch = torch::zeros({26}, torch::kBool);
  for (int c : {joint_index("left_wrist") - 1, joint_index("right_wrist") - 1, 24, 25}) touch[c] = true;
  return touch;
}

torch::Tensor penetration_loss(const torch::Tensor& joints, const torch::Tensor& other, double zeta_body,
                               double zeta_touch) {
  check_pair_joints(joints, other, "penetration_loss");
  if (zeta_touch < 0) zeta_touch = zeta_body;
  const double zeta = std::max(zeta_body, zeta_touch);  // the reach of the candidate pairs
  const auto me = collision_capsules(joints.reshape({-1, kNumJoints, 3}));
  const auto them = collision_capsules(other.detach().reshape({-1, kNumJoints, 3}));
  const auto points = axis_points(me, kPointsPerCapsule);  // [F,P,3]
  const int64_t P = points.points.size(1), k = kPointsPerCapsule;
  const auto candidates = reach_candidates(me, them, zeta * kPenetrationUnit);  // [K,3]
  if (candidates.size(0) == 0) return (joints * 0).sum();                       // zero, and still connected to `joints`
  auto f = candidates.select(1, 0), i = candidates.select(1, 1), j = candidates.select(1, 2);
  auto index = i.unsqueeze(-1) * k + torch::arange(k, i.options());  // [K,k] my points
  auto p = points.points.index({f.unsqueeze(-1), index});            // [K,k,3]
  auto clearance =
      point_segment_distance(p, them.start.index({f, j}).unsqueeze(1), them.end.index({f, j}).unsqueeze(1)) -
      them.radius.index_select(0, j).unsqueeze(-1) - points.radius.index_select(0, index.flatten()).view_as(index);
  // Each point's nearest candidate capsule (the SDF is the minimum over capsules), one per point
  // (ties, as at a joint where two capsules meet, keep the first): the candidates of one of my
  // capsules are consecutive rows, laid out densely over their capsules for an argmin.
  torch::Tensor nearest;  // [K,k] bool
  {
    torch::NoGradGuard no_grad;
    auto rank =
        std::get<1>(torch::unique_consecutive(f * int64_t(me.start.size(1)) + i, true));  // [K] my capsule's row
    const int64_t groups = rank.max().item<int64_t>() + 1, C = them.start.size(1);
    auto dense = torch::full({groups, C, k}, std::numeric_limits<double>::infinity(), clearance.options());
    dense.index_put_({rank, j}, clearance.detach());
    auto best = dense.argmin(1);                              // [groups,k]
    nearest = best.index_select(0, rank) == j.unsqueeze(-1);  // [K,k]
  }
  const auto touch = touch_capsules().to(i.device());
  auto pair_zeta = torch::where(touch.index_select(0, i) | touch.index_select(0, j),
                                torch::full_like(clearance.select(-1, 0), zeta_touch),
                                torch::full_like(clearance.select(-1, 0), zeta_body));  // [K]
  auto hinge = torch::relu(pair_zeta.unsqueeze(-1) - clearance / kPenetrationUnit) * nearest;
  return hinge.sum() / (double(P) * kGuidanceFrames);
}

torch::Tensor penetration_loss_gradient(const torch::Tensor& joints, const torch::Tensor& other, double zeta_body,
                                        double zeta_touch) {
  check_pair_joints(joints, other, "penetration_loss_gradient");
  if (zeta_touch < 0) zeta_touch = zeta_body;
  torch::NoGradGuard no_grad;
  if (few_cpu_frames(joints, other)) {
    auto flat = [](const torch::Tensor& x) { return x.reshape({-1, kNumJoints, 3}); };
    auto g = joints.scalar_type() == torch::kFloat64
                 ? penetration_gradient_loops<double>(flat(joints), flat(other), zeta_body, zeta_touch)
                 : penetration_gradient_loops<float>(flat(joints), flat(other), zeta_body, zeta_touch);
    return g.view(joints.sizes());
  }
  torch::AutoGradMode with_grad(true);
  auto j = joints.detach().requires_grad_(true);
  return torch::autograd::grad({penetration_loss(j, other, zeta_body, zeta_touch)}, {j})[0];
}

torch::Tensor foot_slide_loss(const torch::Tensor& joints, const torch::Tensor& floor) {
  if (joints.dim() < 3 || joints.size(-2) != kNumJoints || joints.size(-1) != 3)
    fail("foot_slide_loss", "joints must be [...,T,55,3], got " + c10::str(joints.sizes()));
  if (joints.size(-3) < 2) return (joints * 0).sum();
  auto steps = foot_steps(joints, floor);
  auto slide = (steps.move / kPenetrationUnit).pow(2).sum(-1);  // [...,T-1,4] squared, in (0.1 m)^2
  return (slide * steps.both).sum() / (double(kCollisionPoints) * kGuidanceFrames);
}

}  // namespace arflow
