#pragma once
// Simple, recognizer-free reaction metrics (the ST-GCN metrics come with the evaluation issue):
// joint-position error to the ground truth and a Fréchet distance between feature distributions.
#include <torch/torch.h>

#include "arflow/skeleton.h"

namespace arflow {

// Joint positions of both persons of pairs [N,T,56,6] in each pair's actor frame at frame 0 (origin
// under the actor's pelvis, actor facing +z): [N,2,T,55,3] float64.
torch::Tensor canonical_joints(const Skeleton& skeleton, const torch::Tensor& pairs);

// Mean per-joint position error of the reactor (person 1), metres: a, b: [N,2,T,55,3].
double reactor_mpjpe(const torch::Tensor& a, const torch::Tensor& b);

// A per-sequence descriptor of the reactor in the actor's frame: 12 body joints x 8 evenly spaced
// frames x 3 -> [N,288]. joints: [N,2,T,55,3].
torch::Tensor reaction_descriptor(const torch::Tensor& joints);

// Diversity (as Guo et al. 2020, on any features [N,F]): the mean distance between the features of
// N/2 random disjoint pairs of rows (torch's global generator). N >= 2.
double diversity(const torch::Tensor& features);

// Fréchet distance between Gaussians fitted to two feature sets [N,F] and [M,F] (as FID):
// |mu_a - mu_b|^2 + tr(S_a + S_b - 2 (S_a^1/2 S_b S_a^1/2)^1/2), in float64.
double frechet_distance(const torch::Tensor& a, const torch::Tensor& b);

}  // namespace arflow
