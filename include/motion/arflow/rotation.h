#pragma once
// Rotation representations, batched over any leading dimensions and differentiable (autograd works
// through every function, including at angle 0). Any floating dtype; results keep the input's.
//
// Conventions (docs/conventions.md):
//  - axis-angle r = theta * axis, radians, right-handed; R = exp([r]_x) (Rodrigues).
//  - quaternion (w, x, y, z), unit norm; q and -q are the same rotation, we return w >= 0.
//  - 6D (Zhou et al. 2019) as ReGenNet / pytorch3d store it: the FIRST TWO ROWS of R, i.e.
//    [R00 R01 R02 R10 R11 R12]; decoding is Gram-Schmidt on those rows, third row = cross product.
#include <torch/torch.h>

namespace arflow {

// aa: [...,3] -> R: [...,3,3]
torch::Tensor axis_angle_to_matrix(const torch::Tensor& aa);
// R: [...,3,3] -> aa: [...,3], angle in [0, pi]
torch::Tensor matrix_to_axis_angle(const torch::Tensor& R);
// R: [...,3,3] -> q: [...,4] (w,x,y,z), w >= 0. Shepperd's method (largest diagonal pivot).
torch::Tensor matrix_to_quaternion(const torch::Tensor& R);
// q: [...,4] (w,x,y,z), unit -> aa: [...,3]
torch::Tensor quaternion_to_axis_angle(const torch::Tensor& q);
// R: [...,3,3] -> d6: [...,6] (first two rows)
torch::Tensor matrix_to_rotation_6d(const torch::Tensor& R);
// d6: [...,6] -> R: [...,3,3] (Gram-Schmidt; any non-degenerate 6-vector maps to a rotation)
torch::Tensor rotation_6d_to_matrix(const torch::Tensor& d6);

// Conveniences: aa [...,3] <-> d6 [...,6]
torch::Tensor axis_angle_to_rotation_6d(const torch::Tensor& aa);
torch::Tensor rotation_6d_to_axis_angle(const torch::Tensor& d6);

// Spherical linear interpolation of unit quaternions, the shorter way round:
// q0, q1: [...,4] (w,x,y,z); w: [...] in [0,1] (0 -> q0, 1 -> q1) -> [...,4], unit.
torch::Tensor slerp(const torch::Tensor& q0, const torch::Tensor& q1, const torch::Tensor& w);

// Skew-symmetric cross-product matrix: v [...,3] -> [v]_x [...,3,3]
torch::Tensor skew(const torch::Tensor& v);

}  // namespace arflow
