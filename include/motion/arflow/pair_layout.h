#pragma once
// The ReGenNet motion layout and the model's per-person features (docs/conventions.md).
//
// Pair file layout, axis-angle: [...,T,56,6]; rows 0..54 joint rotations (row 0 global orientation),
// row 55 root translation (metres); channels 0:3 actor, 3:6 reactor. One person: [...,T,56,3].
//
// Model features of one person, 6D: [...,T,56,6]; rows 0..54 the 6D rotation (first two rows of
// the matrix), row 55 [tx,ty,tz,0,0,0]. Flattened per frame this is kFeatureDim = 336 numbers.
// Features are expressed in a clip frame (below); the "world features" are those in the zero frame.
#include <torch/torch.h>

#include "arflow/skeleton.h"

namespace arflow {

constexpr int kFeatureDim = kNumRows * 6;  // 336

// The clip frame (InterGen's canonical frame): [...,4] = (o_x, o_y, o_z, yaw), the known person's
// first-frame root translation o and heading yaw (the angle about +y from +z to the horizontal
// direction its root faces, atan2(R02, R22) of the root rotation R). Expressed in it, that person's
// first frame stands at translation 0 facing +z; both persons of a clip share it, so the map is one
// rigid motion of the scene, turned about the vertical only:
//   root rotation R -> R_y(-yaw) R,   translation t -> R_y(-yaw) (t - o).
constexpr int kClipFrameDim = 4;
// person axis-angle [...,T,56,3] (or a pair [...,T,56,6], whose actor is read) -> [...,4]
torch::Tensor clip_frame_of(const torch::Tensor& person);
// world features [...,T,56,6] -> [...,4] (the same frame as clip_frame_of on the axis-angle motion)
torch::Tensor clip_frame_of_features(const torch::Tensor& features);
// A frame that only moves the origin: translation [...,3] -> [...,4] with yaw 0.
torch::Tensor translation_frame(const torch::Tensor& translation);
// The yaw rotation about +y: yaw [...] -> R_y(yaw) [...,3,3], R_y e_z = (sin yaw, 0, cos yaw).
torch::Tensor yaw_rotation(const torch::Tensor& yaw);

// World features [...,T,56,6] -> the same motion in `frame` [...,4] (rows 1..54 are unchanged).
torch::Tensor features_to_clip_frame(const torch::Tensor& world, const torch::Tensor& frame);
// Inverse: features in `frame` [...,4] -> world features [...,T,56,6]. The root's 6D is decoded to a
// rotation (Gram-Schmidt) before it is turned back, so a predicted 6D off the manifold is fine.
torch::Tensor features_from_clip_frame(const torch::Tensor& features, const torch::Tensor& frame);

struct PairFeatures {
  torch::Tensor actor;    // [...,T,56,6]
  torch::Tensor reactor;  // [...,T,56,6]
  torch::Tensor frame;    // [...,4] the actor's clip frame (both persons are expressed in it)
};

// One person, axis-angle [...,T,56,3] -> features [...,T,56,6] in the clip frame `frame` [...,4].
torch::Tensor person_to_features(const torch::Tensor& person, const torch::Tensor& frame);
// Inverse: features [...,T,56,6] in `frame` [...,4] -> world axis-angle [...,T,56,3].
torch::Tensor features_to_person(const torch::Tensor& features, const torch::Tensor& frame);

// pair: [...,T,56,6] axis-angle -> features of both persons in the actor's clip frame.
PairFeatures pair_to_features(const torch::Tensor& pair);
// Inverse of pair_to_features: -> [...,T,56,6] axis-angle.
torch::Tensor features_to_pair(const PairFeatures& features);

// Features [...,T,56,6] -> rotation matrices [...,T,55,3,3] and translation [...,T,3], for FK.
struct RotationsAndTranslation {
  torch::Tensor rotations;    // [...,55,3,3]
  torch::Tensor translation;  // [...,3]
};
RotationsAndTranslation features_to_rotations(const torch::Tensor& features);
// One person, axis-angle [...,56,3] -> rotation matrices and translation.
RotationsAndTranslation person_to_rotations(const torch::Tensor& person);
// World joint positions of one person: axis-angle [...,56,3] -> [...,55,3] (FK on `skeleton`).
torch::Tensor person_joints(const Skeleton& skeleton, const torch::Tensor& person);
// The same from one person's model features, flattened per frame (what the network reads and
// writes): features [...,336] -> its joints, in the features' frame, and the rotations and
// translation decoded on the way.
struct FeatureJoints {
  torch::Tensor joints;        // [...,55,3]
  RotationsAndTranslation rt;  // rotations [...,55,3,3], translation [...,3]
};
FeatureJoints feature_joints(const Skeleton& skeleton, const torch::Tensor& features);

// The joints' vector-Jacobian product through features_to_rotations (6D -> matrices) and
// forward_kinematics: d/d features of sum(joints_grad * joints(features)), the transpose of the
// chain rule applied by hand (reverse over the kinematic tree, then through Gram-Schmidt), in
// plain loops in double. What RE-GUID's gradient needs for a stream step's few frames, where
// autograd's ~200 small LibTorch ops per call cost more than the arithmetic.
// features [N,56,6], joints_grad [N,55,3] (CPU, float or double) -> [N,56,6] (row 55: the
// translation's 3, then 3 zeros).
torch::Tensor feature_joints_vjp(const Skeleton& skeleton, const torch::Tensor& features,
                                 const torch::Tensor& joints_grad);
// World joint positions of both persons, one FK call: pair axis-angle [...,T,56,6] ->
// [...,T,2,55,3] (actor, reactor).
torch::Tensor pair_joints(const Skeleton& skeleton, const torch::Tensor& pair);

// Per-feature normalisation of model features, computed on training clips and stored with a run.
struct FeatureStats {
  torch::Tensor mean;  // [336]
  torch::Tensor std;   // [336]
};
// Features <-> normalised features: x: [...,336] (on any device); stats mean/std: [336].
torch::Tensor normalise(const torch::Tensor& x, const FeatureStats& s);
torch::Tensor denormalise(const torch::Tensor& x, const FeatureStats& s);

// Checks a motion tensor read from `where` (a file name for messages): float, finite, and of shape
// [T,56,6] or [K,T,56,6] (pairs) or [T,56,3] (one person) with T >= 1. Returns it as float32.
enum class MotionKind { Pair, PairSamples, Person };
struct CheckedMotion {
  torch::Tensor data;
  MotionKind kind;
  double fps = 0;        // the frame rate the file states (BVH's Frame Time); 0 where it states none (.npy)
  std::string detected;  // a BVH retargeted to SMPL-X: what was detected (retarget.h), else ""
};
CheckedMotion check_motion(const torch::Tensor& motion, const std::string& where);

}  // namespace arflow

namespace arflow {
// Resamples a motion to another frame rate: rotations by slerp between the two nearest frames,
// the translation linearly; frame k of the result is at time k / to_fps.
// motion: [T,56,C] axis-angle, C = 3 (a person) or 6 (a pair) -> [floor((T-1) to/from) + 1,56,C]
torch::Tensor resample_motion(const torch::Tensor& motion, double from_fps, double to_fps);

}  // namespace arflow
