#pragma once
// The body as capsules on the skeleton's bones (docs/physics.md): bone j is the segment from joint
// parent(j) to joint j with radius kCapsuleRadius[j]. Used by the viewer and GIF (what is drawn),
// by the physical metrics (IV/IF: what intersects, physics.h) and, as a coarser body without the
// fingers, by the penetration loss of guidance. Radii are an adult's, in metres.
#include <array>
#include <vector>

#include <torch/torch.h>

#include "arflow/skeleton.h"

namespace arflow {

// Radius of bone parent(j) -> j, metres; 0 for the pelvis (no bone). Head: the head -> eye bones
// are the skull (0.09), jaw 0.06; fingers 0.01, the palm bones (wrist -> finger base) 0.02.
extern const std::array<float, kNumJoints> kCapsuleRadius;

// A set of C capsules per frame: segments start -> end [...,C,3] with radius [C] (metres). A
// capsule whose segment has length 0 is a sphere.
struct Capsules {
  torch::Tensor start, end;  // [...,C,3]
  torch::Tensor radius;      // [C], same dtype and device
};

// The full body: the 54 bones with kCapsuleRadius. joints: [...,55,3] -> C = 54.
Capsules body_capsules(const torch::Tensor& joints);

// The collision body of guidance: the 24 bones of the body and head (no fingers) and one palm
// capsule per hand (wrist -> middle finger base, radius 0.04). joints: [...,55,3] -> C = 26.
// Fingers are 1 cm thin; leaving them out makes the loss 2x cheaper at the cost of fingertips.
Capsules collision_capsules(const torch::Tensor& joints);
// collision_capsules as joint pairs: capsule c runs from joint from[c] to joint to[c], radius[c].
struct CapsuleTable {
  std::vector<int64_t> from, to;
  std::vector<float> radius;
};
const CapsuleTable& collision_capsule_table();

// k points evenly inside every capsule's axis, at u = (i + 0.5)/k: points [...,C*k,3] (capsule
// major: capsule c's points are c*k .. c*k+k-1) and their capsule's radius [C*k].
struct AxisPoints {
  torch::Tensor points;  // [...,C*k,3]
  torch::Tensor radius;  // [C*k]
};
AxisPoints axis_points(const Capsules& capsules, int k);

// Distance from points to segments a -> b, broadcasting: p, a, b: [...,3] -> [...]. Differentiable
// (a distance of exactly 0 gets gradient 0).
torch::Tensor point_segment_distance(const torch::Tensor& p, const torch::Tensor& a, const torch::Tensor& b);
// The least squared length the distances above divide by (or take the root of), per dtype.
double dot_clamp_eps(torch::ScalarType t);

// Closest distance between segments p1 -> q1 and p2 -> q2, broadcasting [...,3] -> [...]; either
// may have length 0 (a point). Not differentiated (metrics only).
torch::Tensor segment_segment_distance(const torch::Tensor& p1, const torch::Tensor& q1, const torch::Tensor& p2,
                                       const torch::Tensor& q2);

// Signed distance from points to a union of capsules: min over capsules of (distance to the
// segment − radius); negative inside. points: [...,P,3]; capsules [...,C,3] (same leading dims)
// -> [...,P].
torch::Tensor capsule_sdf(const torch::Tensor& points, const Capsules& capsules);

// capsule_sdf to the full body. points: [...,P,3]; joints: [...,55,3] -> [...,P].
torch::Tensor body_sdf(const torch::Tensor& points, const torch::Tensor& joints);

// How deep one body reaches into the other, per frame: the largest (radius − SDF of body A) over
// points sampled along body B's capsule axes (5 per bone), clamped at 0. The viewer's red frames
// (physics.h has the intersection volume). Runs 128 frames at a time, so memory stays bounded
// (~0.3 GB) for clips of any length.
// a_joints, b_joints: [...,T,55,3] -> [...,T]
torch::Tensor penetration_depth(const torch::Tensor& a_joints, const torch::Tensor& b_joints);

}  // namespace arflow
