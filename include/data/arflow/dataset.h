#pragma once
// ReGenNet-format datasets (.h5) and the training data pipeline (DESIGN.md §2).
//
// File: one float32 dataset [T,56,6] (axis-angle pair, ReGenNet layout) per sequence at the root.
// Labels come from the keys, as ReGenNet's feeders read them (data_loaders/a2m/feeder.py):
// NTU120-AS: the 3 digits after the last 'A' minus 1, A001..A026 -> 0..25 (NTU's own numbers
// A050-A060, A106-A120 are read too, in that order); Chi3D-AS: the integer after the last '_',
// 0..7 (Grab, Handshake, Hit, HoldingHands, Hug, Kick, Posing, Push; the class name is read too);
// ours "N<index:06d>A<class:03d>" with the class names in the root attribute `classes` (JSON list).
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <map>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include <torch/torch.h>

#include "arflow/pair_layout.h"

namespace arflow {

enum class Flavour { Auto, Ntu, Chi3d, Synth };
Flavour parse_flavour(const std::string& name);  // "auto" | "ntu" | "chi3d" | "synth"
const char* flavour_name(Flavour f);

struct RawSequence {
  std::string key;
  torch::Tensor motion;                      // [T,56,6] float32 axis-angle pair
  int label;                                 // 0-based class index
  std::map<std::string, double> attributes;  // numeric per-sequence attributes, if any
};

struct RawDataset {
  std::string path;
  Flavour flavour;
  std::vector<std::string> classes;
  std::vector<RawSequence> sequences;
};

// Label of a key for a flavour (0-based); UserError "<file>[<key>]: ..." when the key has none.
int label_from_key(const std::string& key, Flavour flavour, const std::vector<std::string>& classes,
                   const std::string& file);
const std::vector<std::string>& ntu_class_names();    // NTU's "A050" ... "A120" for labels 0..25 (26)
const std::vector<std::string>& chi3d_class_names();  // Grab ... Push (8)

// The sequence with this key; UserError "<file>: no sequence with key '<key>'" when absent.
const RawSequence& find_sequence(const RawDataset& data, const std::string& key);

// Reads every sequence. Bad sequences (wrong rank/shape/dtype, NaN, no label) are a UserError
// naming file and key, or, with skip_bad, skipped with a warning on stderr. The file's structure is
// first walked in a forked child: a file that crashes HDF5 itself (Debian's 1.10.8 does on some
// corrupt files, inside H5Fopen) is a UserError, not a crash of the caller.
RawDataset read_dataset(const std::string& path, Flavour flavour = Flavour::Auto, bool skip_bad = false);
// The same without the motion: flavour, classes, and per sequence the key, label and attributes,
// its motion undefined. The header checks (rank, shape, dtype, size, label) are read_dataset's;
// the values are not read, so a sequence with NaN is not refused here. For what a command needs
// before the data (the class count), without reading every frame twice.
RawDataset read_dataset_structure(const std::string& path, Flavour flavour = Flavour::Auto, bool skip_bad = false);
// That probe is on by default. fuzz_h5 turns it off: it looks for what HDF5 and our reader do
// in-process, and a fork per input (~50 ms) would cut its speed about tenfold.
void set_hdf5_probe(bool enabled);
// Writes sequences (atomic). `classes` goes to the root attribute when non-empty.
void write_dataset(const std::string& path, const std::vector<std::string>& classes,
                   const std::vector<RawSequence>& sequences);

// ---------------------------------------------------------------- training examples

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
  void produce();
  const MotionDataset& data_;
  LoaderOptions options_;
  int64_t next_batch_;
  std::mutex mutex_;
  std::condition_variable cv_;
  std::deque<std::pair<int64_t, Batch>> ready_;
  std::exception_ptr error_;
  std::atomic<bool> stop_{false};
  std::thread worker_;
};

}  // namespace arflow
