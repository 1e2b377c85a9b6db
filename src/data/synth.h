#pragma once
// The synthetic two-person interaction benchmark (docs/synthetic_benchmark.md): causal
// action -> reaction sequences on arflow's SMPL-X skeleton, in the ReGenNet pair layout.
#include <cstdint>
#include <string>
#include <vector>

#include <torch/torch.h>

namespace arflow {

struct SynthOptions {
  int64_t frames = 60;
  double fps = 30;
  uint64_t seed = 0;
};

// Class names, index = label - 1 in the file keys (N<index>A<label:03d>).
const std::vector<std::string>& synth_class_names();
// Number of response styles of each class (index = label - 1).
int synth_style_count(int class_index);

struct SynthSequence {
  torch::Tensor motion;  // [T,56,6] float32 axis-angle pair (actor 0:3, reactor 3:6)
  int class_index;       // 0-based
  int style;             // 0-based response style
  double reaction_time;  // seconds
  double distance;       // initial pelvis distance between the persons, metres
};

// One sequence, a pure function of (class, seed, options).
SynthSequence synth_sequence(int class_index, uint64_t seed, const SynthOptions& options);

// Writes DIR/synth_train.h5 and DIR/synth_test.h5 (keys N<index:06d>A<class:03d>, root attribute
// `classes`; per-dataset attributes style, reaction_time_s, distance_m). Classes are balanced
// (round robin); train and test use disjoint seeds. Progress on stderr. Atomic per file.
void write_synth_dataset(const std::string& dir, int64_t train, int64_t test, const SynthOptions& options);

// Role switching (paper App. B.5; docs/synthetic_benchmark.md, "Role switching"): segments of
// `options.frames` frames each, one class each, in which the acting person alternates; joined
// without a jump (src/data/synth_roles.cpp says how), causal for whoever acts in each segment.
struct RoleSwitchingSequence {
  torch::Tensor motion;           // [segments * L, 56, 6] float32: person A in channels 0:3, B in 3:6
  int first_actor = 0;            // who acts in the first segment: 0 = A, 1 = B
  int64_t segment_frames = 0;     // L: segment s is frames s*L .. (s+1)*L - 1
  std::vector<int> classes;       // each segment's class (0-based): push, punch, kick or point
  std::vector<int64_t> switches;  // segments - 1 frames: where the acting person changes (the new
                                  // segment's actor starts: its onset, 0.05-0.3 s into it)
};
RoleSwitchingSequence synth_role_switching_sequence(uint64_t seed, int segments, const SynthOptions& options);

// Writes DIR/roles_train.h5 and DIR/roles_test.h5: 3 or 4 segments per sequence (so at least two
// switches, >= 3 x options.frames frames), keys N<index:06d>A<first segment's class:03d>, attributes
// first_actor, segment_frames, segments, class_<s>, switch_<s> for s >= 1 (acting_person in roles.h
// reads them). Disjoint seeds from the plain benchmark's.
void write_role_switching_dataset(const std::string& dir, int64_t train, int64_t test, const SynthOptions& options);

}  // namespace arflow
