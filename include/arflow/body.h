#pragma once
// The body as capsules on the skeleton's bones (DESIGN.md §5): bone j is the segment from joint
// parent(j) to joint j with radius kCapsuleRadius[j]. Used by the viewer and GIF (what is drawn)
// and by the penetration measures (what intersects). Radii are an adult's, in metres.
#include <array>

#include <torch/torch.h>

#include "arflow/skeleton.h"

namespace arflow {

// Radius of bone parent(j) -> j, metres; 0 for the pelvis (no bone). Head: the head -> eye bones
// are the skull (0.09), jaw 0.06; fingers 0.01, the palm bones (wrist -> finger base) 0.02.
extern const std::array<float, kNumJoints> kCapsuleRadius;

// Signed distance from points to a body: min over its capsules of (distance to the bone segment −
// radius); negative inside. points: [...,P,3]; joints: [...,55,3] (same leading dims) -> [...,P].
torch::Tensor body_sdf(const torch::Tensor& points, const torch::Tensor& joints);

// How deep one body reaches into the other, per frame: the largest (radius − SDF of body A) over
// points sampled along body B's capsule axes (5 per bone), clamped at 0. A joint-level stand-in for
// the intersection volume (metres of overlap, not litres). Runs 128 frames at a time, so memory
// stays bounded (~0.3 GB) for clips of any length.
// a_joints, b_joints: [...,T,55,3] -> [...,T]
torch::Tensor penetration_depth(const torch::Tensor& a_joints, const torch::Tensor& b_joints);

}  // namespace arflow
