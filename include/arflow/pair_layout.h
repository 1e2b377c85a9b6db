#pragma once
// The ReGenNet motion layout and the model's per-person features (DESIGN.md §2).
//
// Pair file layout, axis-angle: [...,T,56,6]; rows 0..54 joint rotations (row 0 global orientation),
// row 55 root translation (metres); channels 0:3 actor, 3:6 reactor. One person: [...,T,56,3].
//
// Model features of one person, 6D: [...,T,56,6]; rows 0..54 the 6D rotation (first two rows of
// the matrix), row 55 [tx,ty,tz,0,0,0] with the translation offset by the actor's first-frame root
// translation (the "origin"). Flattened per frame this is kFeatureDim = 336 numbers.
#include <torch/torch.h>

#include "arflow/skeleton.h"

namespace arflow {

constexpr int kFeatureDim = kNumRows * 6;  // 336

struct PairFeatures {
  torch::Tensor actor;    // [...,T,56,6]
  torch::Tensor reactor;  // [...,T,56,6]
  torch::Tensor origin;   // [...,3] actor's first-frame root translation (subtracted from both)
};

// One person, axis-angle [...,T,56,3] -> features [...,T,56,6]; origin: [...,3] is subtracted
// from the translation row.
torch::Tensor person_to_features(const torch::Tensor& person, const torch::Tensor& origin);
// Inverse: features [...,T,56,6] -> axis-angle [...,T,56,3], origin [...,3] added back.
torch::Tensor features_to_person(const torch::Tensor& features, const torch::Tensor& origin);

// The clip origin: the first-frame root translation of a person, [...,T,56,C] (axis-angle C = 3,
// features C = 6, or a pair C = 6 whose first three channels are the actor) -> [...,3]. The one
// place that says "origin = first-frame translation" (ReGenNet offsets both persons by it).
torch::Tensor origin_of(const torch::Tensor& person);

// pair: [...,T,56,6] axis-angle -> features of both persons, origin = actor's frame-0 translation.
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
  double fps = 0;  // the frame rate the file states (BVH's Frame Time); 0 where it states none (.npy)
};
CheckedMotion check_motion(const torch::Tensor& motion, const std::string& where);

}  // namespace arflow

namespace arflow {
// Resamples a motion to another frame rate: rotations by slerp between the two nearest frames,
// the translation linearly; frame k of the result is at time k / to_fps.
// motion: [T,56,C] axis-angle, C = 3 (a person) or 6 (a pair) -> [floor((T-1) to/from) + 1,56,C]
torch::Tensor resample_motion(const torch::Tensor& motion, double from_fps, double to_fps);

}  // namespace arflow
