#include "arflow/physics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "arflow/errors.h"

namespace arflow {

namespace {

constexpr int64_t kChunkFrames = 256;      // frames at a time: pair tables [256,54,54] stay small
constexpr int64_t kCellBudget = 250'000;  // blocks of 8 cells at once: [blocks,8,3] float32 is 24 MB, below the mmap threshold (memory.h)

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
  auto gap = (centre(a).unsqueeze(-2) - centre(b).unsqueeze(-3)).norm(2, -1) - bound(a).unsqueeze(-1) - bound(b).unsqueeze(-2);
  auto near = (gap < 0).nonzero();  // [K',3]
  if (near.size(0) == 0) return near;
  auto f = near.select(1, 0), i = near.select(1, 1), j = near.select(1, 2);
  auto d = segment_segment_distance(a.start.index({f, i}), a.end.index({f, i}), b.start.index({f, j}), b.end.index({f, j}));
  auto keep = (d < a.radius.index_select(0, i) + b.radius.index_select(0, j)).nonzero().squeeze(-1);
  auto pairs = near.index_select(0, keep);
  pairs.select(1, 0).copy_(frames.index_select(0, pairs.select(1, 0)));  // back to the caller's frame numbers
  return pairs;
}

// The box [lo, hi] (each [K,3]) around the part of capsule p -> q (radius r: [K,1]) that can be
// within `reach` ([K,1]) of segment s -> e: the axis is sampled at 9 points; a point farther than
// reach + spacing/2 from s -> e has no qualifying axis point within spacing/2 (distances are
// 1-Lipschitz), so the kept samples widened by spacing/2 bound the part that matters.
std::pair<torch::Tensor, torch::Tensor> reach_box(const torch::Tensor& p, const torch::Tensor& q, const torch::Tensor& r,
                                                  const torch::Tensor& s, const torch::Tensor& e, const torch::Tensor& reach) {
  constexpr int kSamples = 9;
  auto u = torch::linspace(0, 1, kSamples, p.options()).view({1, kSamples, 1});                 // [1,9,1]
  auto axis = p.unsqueeze(1) + u * (q - p).unsqueeze(1);                                          // [K,9,3]
  auto d = point_segment_distance(axis, s.unsqueeze(1), e.unsqueeze(1));                          // [K,9]
  auto half = (q - p).norm(2, -1, true) / (2 * (kSamples - 1));                                   // [K,1]
  auto kept = d < reach + half;                                                                   // [K,9]
  auto us = u.view({1, kSamples}).expand_as(d);
  const double step = 0.5 / (kSamples - 1);
  auto lo_u = (torch::where(kept, us, torch::full_like(us, 2)).amin(1, true) - step).clamp(0, 1);  // [K,1]
  auto hi_u = (torch::where(kept, us, torch::full_like(us, -1)).amax(1, true) + step).clamp(0, 1);
  auto from = p + lo_u * (q - p), to = p + hi_u * (q - p);
  return {torch::minimum(from, to) - r, torch::maximum(from, to) + r};
}

void check_capsules(const Capsules& a, const Capsules& b, const char* who) {
  if (a.start.dim() != 3 || b.start.dim() != 3 || a.start.size(0) != b.start.size(0) || a.start.size(-1) != 3)
    fail(who, "capsules must be [N,C,3] with the same N, got " + c10::str(a.start.sizes()) + " and " +
                  c10::str(b.start.sizes()));
}

// The integer cells of boxes: first, count: [K,3] -> the box of each cell [M] and the cell [M,3].
std::pair<torch::Tensor, torch::Tensor> box_cells(const torch::Tensor& first, const torch::Tensor& count) {
  auto cells = count.prod(-1);                                                      // [K]
  auto owner = torch::repeat_interleave(cells);                                    // [M]
  auto local = torch::arange(owner.size(0), torch::kLong) - (cells.cumsum(0) - cells).index_select(0, owner);
  auto n = count.index_select(0, owner);
  auto nyz = n.select(1, 1) * n.select(1, 2);
  auto ix = torch::div(local, nyz, "floor"), rest = local - ix * nyz;
  auto iy = torch::div(rest, n.select(1, 2), "floor"), iz = rest - iy * n.select(1, 2);
  return {owner, first.index_select(0, owner) + torch::stack({ix, iy, iz}, 1)};
}

// Consecutive ranges [s, e) of items whose sizes add up to at most `budget` (one item at least).
std::vector<std::pair<int64_t, int64_t>> budget_groups(const torch::Tensor& sizes, int64_t budget) {
  std::vector<std::pair<int64_t, int64_t>> groups;
  auto size = sizes.accessor<int64_t, 1>();
  for (int64_t s = 0, K = sizes.size(0); s < K;) {
    int64_t e = s, total = 0;
    while (e < K && (e == s || total + size[e] <= budget)) total += size[e++];
    groups.push_back({s, e});
    s = e;
  }
  return groups;
}

// The capsules of overlapping pairs, one row per pair: [K,3] ends, [K,1] radii.
struct PairCapsules {
  torch::Tensor sa, ea, ra, sb, eb, rb;
  PairCapsules select(const torch::Tensor& rows) const {
    return {sa.index_select(0, rows), ea.index_select(0, rows), ra.index_select(0, rows),
            sb.index_select(0, rows), eb.index_select(0, rows), rb.index_select(0, rows)};
  }
  // Whether points p [m,k,3] (k points per row) are inside both capsules of their row, allowing
  // `margin` -> [m,k] bool.
  torch::Tensor inside_both(const torch::Tensor& p, double margin) const {
    return (point_segment_distance(p, sa.unsqueeze(1), ea.unsqueeze(1)) < ra + margin) &
           (point_segment_distance(p, sb.unsqueeze(1), eb.unsqueeze(1)) < rb + margin);
  }
};

// Lattice keys of the cells inside both capsules of each overlapping pair: [M] int64
// frame * 2^48 + (cell - anchor + 2^15) packed in 16 bits per axis. The anchor (a lattice cell of
// the frame's first capsule of a) keeps the packed cells in range; it is an integer shift, so the
// lattice stays the world's and equal cells of one frame get equal keys. Coarse to fine: blocks
// of 2x2x2 cells around where the two capsules can meet are kept when their centre is within
// the block's half-diagonal of both capsules (distances are 1-Lipschitz, so a block farther away
// has no cell inside), and only their 8 cells are tested (in float32: cells are >= 5 mm).
torch::Tensor cells_inside_both(const Capsules& a, const Capsules& b, const torch::Tensor& pairs, double h) {
  constexpr int64_t kBlock = 2;
  auto f = pairs.select(1, 0), i = pairs.select(1, 1), j = pairs.select(1, 2);
  const PairCapsules c{a.start.index({f, i}), a.end.index({f, i}), a.radius.index_select(0, i).unsqueeze(-1),
                       b.start.index({f, j}), b.end.index({f, j}), b.radius.index_select(0, j).unsqueeze(-1)};
  auto [lo_a, hi_a] = reach_box(c.sa, c.ea, c.ra, c.sb, c.eb, c.ra + c.rb);  // the parts of each capsule that can meet the other
  auto [lo_b, hi_b] = reach_box(c.sb, c.eb, c.rb, c.sa, c.ea, c.ra + c.rb);
  auto lo = torch::maximum(lo_a, lo_b), hi = torch::minimum(hi_a, hi_b);
  auto first = torch::ceil(lo / h - 0.5).to(torch::kLong), last = torch::floor(hi / h - 0.5).to(torch::kLong);
  auto empty = (last < first).any(-1, true);
  auto block_first = torch::div(first, kBlock, "floor"), block_last = torch::div(last, kBlock, "floor");
  auto block_count = torch::where(empty, torch::zeros_like(first), block_last - block_first + 1);  // [K,3]
  auto anchor = torch::floor(a.start.select(1, 0) / h).to(torch::kLong).index_select(0, f);        // [K,3]
  auto offsets = torch::stack(torch::meshgrid({torch::arange(kBlock), torch::arange(kBlock), torch::arange(kBlock)}, "ij"), -1)
                     .reshape({1, -1, 3});  // [1,8,3]
  const double half_diagonal = std::sqrt(3.0) * kBlock * h / 2;
  std::vector<torch::Tensor> keys;
  for (auto [s, e] : budget_groups(block_count.prod(-1), kCellBudget)) {
    auto [owner, block] = box_cells(block_first.slice(0, s, e), block_count.slice(0, s, e));
    owner = owner + s;
    auto centre = ((block.to(torch::kFloat64) * kBlock + kBlock / 2.0) * h).unsqueeze(1);  // [m,1,3]
    auto near = c.select(owner).inside_both(centre, half_diagonal).squeeze(1).nonzero().squeeze(-1);
    owner = owner.index_select(0, near);
    block = block.index_select(0, near);
    auto cell = block.unsqueeze(1) * kBlock + offsets;  // [m,8,3]
    auto rows = c.select(owner);
    auto to32 = [](const torch::Tensor& x) { return x.to(torch::kFloat32); };
    const PairCapsules c32{to32(rows.sa), to32(rows.ea), to32(rows.ra), to32(rows.sb), to32(rows.eb), to32(rows.rb)};
    auto in = c32.inside_both((cell.to(torch::kFloat32) + 0.5f) * float(h), 0);  // [m,8]
    auto where = in.nonzero();                                                     // [M,2] (block, cell)
    auto kept = cell.index({where.select(1, 0), where.select(1, 1)});              // [M,3]
    auto o = owner.index_select(0, where.select(1, 0));
    auto rel = kept - anchor.index_select(0, o) + (1 << 15);
    if ((rel < 0).any().item<bool>() || (rel >= (1 << 16)).any().item<bool>())
      fail("intersection_volume", "bodies more than 300 m across at this resolution");
    auto frame = f.index_select(0, o);
    keys.push_back(((frame * (int64_t(1) << 16) + rel.select(1, 0)) * (int64_t(1) << 16) + rel.select(1, 1)) *
                       (int64_t(1) << 16) + rel.select(1, 2));
  }
  return keys.empty() ? torch::zeros({0}, torch::kLong) : torch::cat(keys);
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
  for (int64_t first = 0; first < N; first += kChunkFrames) {
    const int64_t n = std::min(kChunkFrames, N - first);
    auto a = narrow_frames(a_all, first, n), b = narrow_frames(b_all, first, n);
    auto pairs = overlapping_pairs(a, b);
    if (pairs.size(0) == 0) continue;
    out.intersects.narrow(0, first, n).index_fill_(0, pairs.select(1, 0), true);
    if (h == std::numeric_limits<double>::infinity()) continue;
    auto keys = std::get<0>(torch::unique_consecutive(std::get<0>(cells_inside_both(a, b, pairs, h).sort())));
    auto frame = torch::div(keys, int64_t(1) << 48, "floor");
    out.volume.narrow(0, first, n).copy_(torch::bincount(frame, {}, n).to(torch::kFloat64) * (h * h * h));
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

torch::Tensor foot_floor(const torch::Tensor& joints, bool causal) {
  auto height = foot_joints(joints).select(-1, 1);  // [...,T,4]
  if (causal) return std::get<0>(height.cummin(-2));
  return std::get<0>(height.min(-2, true));
}

torch::Tensor foot_contacts(const torch::Tensor& joints, const torch::Tensor& floor) {
  auto height = foot_joints(joints).select(-1, 1);
  return height < floor + kFootContactHeight;
}

namespace {

// Horizontal moves of the foot joints between adjacent frames and whether the joint is in contact
// at both: joints [...,T,55,3] -> move [...,T-1,4,3] (y = 0), both [...,T-1,4] bool.
struct FootSteps {
  torch::Tensor move, both;
};
FootSteps foot_steps(const torch::Tensor& joints, const torch::Tensor& floor) {
  const int64_t T = joints.size(-3);
  auto feet = foot_joints(joints);
  auto contact = foot_contacts(joints.detach(), floor);
  auto both = contact.narrow(-2, 1, T - 1) & contact.narrow(-2, 0, T - 1);
  auto move = (feet.narrow(-3, 1, T - 1) - feet.narrow(-3, 0, T - 1)) * torch::tensor({1.0, 0.0, 1.0}, joints.options());
  return {move, both};
}

}  // namespace

PhysicalMetrics physical_metrics(const torch::Tensor& joints_in) {
  if (joints_in.dim() != 5 || joints_in.size(1) != 2 || joints_in.size(3) != kNumJoints || joints_in.size(4) != 3)
    fail("physical_metrics", "joints must be [N,2,T,55,3], got " + c10::str(joints_in.sizes()));
  torch::NoGradGuard no_grad;
  auto joints = joints_in.to(torch::kCPU, torch::kFloat64);
  auto known = joints.select(1, 0), other = joints.select(1, 1);  // [N,T,55,3]
  auto a = body_capsules(known.reshape({-1, kNumJoints, 3})), b = body_capsules(other.reshape({-1, kNumJoints, 3}));
  PhysicalMetrics m;
  m.frames = a.start.size(0);
  if (m.frames == 0) return m;
  const auto both = intersect(a, b);
  m.iv_cm3 = both.volume.mean().item<double>() * 1e6;
  m.if_percent = both.intersects.to(torch::kFloat64).mean().item<double>() * 100;
  if (joints.size(2) > 1) {
    auto steps = foot_steps(other, foot_floor(known));
    const auto contacts = steps.both.sum().item<int64_t>();
    if (contacts > 0)
      m.skate_cm = (steps.move.norm(2, -1) * steps.both).sum().item<double>() / double(contacts) * 100;
  }
  return m;
}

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
    fail(who, "two [...,T,55,3] of the same shape, got " + c10::str(joints.sizes()) + " and " + c10::str(other.sizes()));
}

}  // namespace

torch::Tensor penetration_frames(const torch::Tensor& joints, const torch::Tensor& other, double zeta) {
  check_pair_joints(joints, other, "penetration_frames");
  torch::NoGradGuard no_grad;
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
  if (candidates.size(0) == 0) return (joints * 0).sum();  // zero, and still connected to `joints`
  auto f = candidates.select(1, 0), i = candidates.select(1, 1), j = candidates.select(1, 2);
  auto index = i.unsqueeze(-1) * k + torch::arange(k, i.options());                                  // [K,k] my points
  auto p = points.points.index({f.unsqueeze(-1), index});                                             // [K,k,3]
  auto clearance = point_segment_distance(p, them.start.index({f, j}).unsqueeze(1), them.end.index({f, j}).unsqueeze(1)) -
                   them.radius.index_select(0, j).unsqueeze(-1) - points.radius.index_select(0, index.flatten()).view_as(index);
  // Each point's nearest candidate capsule (the SDF is the minimum over capsules), one per point
  // (ties, as at a joint where two capsules meet, keep the first): the candidates of one of my
  // capsules are consecutive rows, laid out densely over their capsules for an argmin.
  torch::Tensor nearest;  // [K,k] bool
  {
    torch::NoGradGuard no_grad;
    auto rank = std::get<1>(torch::unique_consecutive(f * int64_t(me.start.size(1)) + i, true));  // [K] my capsule's row
    const int64_t groups = rank.max().item<int64_t>() + 1, C = them.start.size(1);
    auto dense = torch::full({groups, C, k}, std::numeric_limits<double>::infinity(), clearance.options());
    dense.index_put_({rank, j}, clearance.detach());
    auto best = dense.argmin(1);                                        // [groups,k]
    nearest = best.index_select(0, rank) == j.unsqueeze(-1);           // [K,k]
  }
  const auto touch = touch_capsules().to(i.device());
  auto pair_zeta = torch::where(touch.index_select(0, i) | touch.index_select(0, j), torch::full_like(clearance.select(-1, 0), zeta_touch),
                                torch::full_like(clearance.select(-1, 0), zeta_body));  // [K]
  auto hinge = torch::relu(pair_zeta.unsqueeze(-1) - clearance / kPenetrationUnit) * nearest;
  return hinge.sum() / (double(P) * kGuidanceFrames);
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
