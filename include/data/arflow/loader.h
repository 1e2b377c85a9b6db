#pragma once
// Training examples from a dataset (dataset.h): each sequence's features computed once
// (MotionDataset), clips in the clip frame of one person (pair_layout.h), the feature statistics
// training normalises with, and deterministic, resumable, optionally sharded batches (BatchLoader).
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <torch/torch.h>

#include "arflow/dataset.h"
#include "arflow/pair_layout.h"

namespace arflow {

struct Batch {
  torch::Tensor x_0;      // [B,T,336] actor features (6D rotations), in the clip frame
  torch::Tensor x_1;      // [B,T,336] reactor features
  torch::Tensor labels;   // [B] int64, 0-based
  torch::Tensor lengths;  // [B] int64, real frames before padding
  torch::Tensor mask;     // [B,T] bool, true on real frames
  torch::Tensor frame;    // [B,4] the clip frame (pair_layout.h): x_0's person's first frame (or x_1's)
  // [B] int64: each sample's own random seed, from (loader seed, its position in the stream): the
  // per-sample draws of a loss (t, noise) do not depend on the batch or the rank it is trained in.
  torch::Tensor sample_seeds;
  torch::Tensor owners;  // [B] int64: whose first frame the clip frame is, 0 = x_0's person's, 1 = x_1's
  // This batch's share of its global batch (1 unless the loader is one shard of it, as a rank of
  // data-parallel training): of the samples, and of the real frames. Scaling a rank's mean loss by
  // its share makes the sum over ranks the mean over the global batch.
  double sample_share = 1, frame_share = 1;
};

struct LoaderOptions {
  int64_t batch_size = 32;
  int64_t clip_frames = 60;  // 60 (NTU) or 150 (Chi3D)
  uint64_t seed = 0;
  bool shuffle = true;
  bool random_start = true;  // clip start: random (training) or 0 (evaluation)
  bool swap_roles = false;   // the reactor becomes x_0 (reverse generation)
  // Clip origin (train.origin): false = x_0's person's first frame (the actor's, as ReGenNet);
  // true = either person's, chosen per clip (seeded by the item's index).
  bool origin_either = false;
  int prefetch = 2;  // batches prepared ahead by a background thread (0 = none)
  // Data parallel: this loader makes shard `shard` of `shards` of every global batch of batch_size
  // (samples [shard*B/shards, (shard+1)*B/shards)); batch_size must be a multiple of shards.
  int shard = 0, shards = 1;
};

// Per-sequence world features, computed once: actor and reactor [T,56,6].
class MotionDataset {
 public:
  explicit MotionDataset(const RawDataset& raw);
  int64_t size() const { return static_cast<int64_t>(actor_.size()); }
  int num_classes() const { return static_cast<int>(classes_.size()); }
  const std::vector<std::string>& classes() const { return classes_; }
  struct Clip {
    torch::Tensor x_0, x_1;  // [frames,336]
    torch::Tensor frame;     // [4] the clip frame (pair_layout.h) of x_0's person's first frame (or of x_1's)
    int64_t length;          // real frames (the rest repeat the last frame)
  };
  // One clip of `frames` frames from `start` (padded with the last frame past the end).
  // Both persons are expressed in the clip frame of x_0's person (origin_from_x1: x_1's): it starts
  // at translation 0 facing +z.
  Clip clip(int64_t index, int64_t start, int64_t frames, bool swap_roles = false, bool origin_from_x1 = false) const;
  int64_t frames_of(int64_t index) const { return actor_[index].size(0); }
  int label(int64_t index) const { return labels_[index]; }

 private:
  std::vector<torch::Tensor> actor_, reactor_;  // [T,56,6] 6D features, translation in world
  std::vector<int> labels_;
  std::vector<std::string> classes_;
};

// Mean/std of the features as training sees them: over the real (unpadded) frames of both persons
// of one epoch of the loader's clips (origin at each clip's start). A feature whose std is below
// kConstantStd (0.01: 0.6 degrees of a rotation entry, 1 cm of translation) is constant in
// training: it is centred, not scaled (std 1), so that a small change at inference is not
// multiplied by 1/std; the padded translation channels get mean 0, std 1.
constexpr double kConstantStd = 0.01;
FeatureStats training_clip_stats(const MotionDataset& data, LoaderOptions options);

// A well-mixed 64-bit function of two integers (seeds derived from a seed and an index).
uint64_t mix_seeds(uint64_t a, uint64_t b);

// Deterministic batches: batch b is a pure function of (seed, b) (epoch permutations and clip
// starts are seeded by their indices), so resuming at batch b reproduces the same stream.
class BatchLoader {
 public:
  BatchLoader(const MotionDataset& data, LoaderOptions options, int64_t first_batch = 0);
  ~BatchLoader();
  BatchLoader(const BatchLoader&) = delete;
  BatchLoader& operator=(const BatchLoader&) = delete;
  Batch next();
  int64_t position() const { return next_batch_; }  // index of the batch next() returns
  int64_t batches_per_epoch() const;

 private:
  Batch make(int64_t b) const;
  const MotionDataset& data_;
  LoaderOptions options_;
  int64_t next_batch_;
  class Prefetcher;                         // the background thread and its queue (loader.cpp)
  std::unique_ptr<Prefetcher> prefetcher_;  // null when options.prefetch is 0
};

}  // namespace arflow
