#pragma once
// Internals of the synthetic benchmark, exposed for tests (causality, plausibility) and for the
// experiments that redraw parts of a sequence (scripts/experiments/reaction_floor.cpp).
#include <cstdint>
#include <string>
#include <vector>

#include "synth.h"
#include "synth_rig.h"

namespace arflow::synth {

// Deterministic random numbers (splitmix64-seeded xorshift), identical on every platform.
class Random {
 public:
  explicit Random(uint64_t seed);
  uint64_t next();
  double uniform(double lo = 0, double hi = 1);
  double normal();
  int integer(int n);  // uniform in [0, n)
  bool coin(double p = 0.5) { return uniform() < p; }

 private:
  uint64_t state_;
};

// Everything random about one sequence, drawn once up front.
struct Params {
  int class_index = 0;
  int style = 0;
  double fps = 30;
  int64_t frames = 60;
  double tempo = 1;                                   // > 1 slower
  double onset = 0.3;                                 // s, when the actor starts
  double reaction_time = 0.25;                        // s, the reactor's delay line
  double distance = 1.2;                              // m, initial pelvis distance
  double lateral = 0;                                 // m, reactor's sideways offset
  double facing = 0;                                  // rad, reactor's yaw away from facing the actor
  double amplitude = 1;                               // scales the actors' gestures
  double actor_height = 0.89, reactor_height = 0.89;  // standing pelvis heights
  double penetration = 0.02;                          // m, how far contact targets go into the other body
  double side = 1;                                    // +1 / -1 choices (pointing side, ...)
  double world_yaw = 0;                               // rigid transform of the whole scene
  double world_x = 0, world_z = 0;
  uint64_t noise_seed = 0;
};

Params sample_params(int class_index, uint64_t seed, const SynthOptions& options);

// Sequence `index` of a split (0 train, 1 test) of write_synth_dataset's files: its class (round
// robin), the seed synth_sequence draws it from and its key in the file.
struct DatasetEntry {
  int class_index;
  uint64_t seed;
  std::string key;  // N<index:06d>A<class + 1:03d>
};
DatasetEntry dataset_entry(uint64_t dataset_seed, int split, int64_t index);

using Joints = std::array<Vec3, kNumJoints>;

// The actor's poses: a function of the parameters only.
std::vector<Pose> generate_actor(const Params& p, const Rig& rig);
// The reactor's poses. Frame k reads actor_joints[j] only for j <= k - delay (j clamped at 0),
// delay = round(reaction_time * fps): the reactor never sees the actor's future.
std::vector<Pose> generate_reactor(const Params& p, const Rig& rig, const std::vector<Joints>& actor_joints);
int64_t delay_frames(const Params& p);

// Poses of both persons -> [T,56,6] axis-angle pair, after the scene's rigid transform.
torch::Tensor to_pair(const Params& p, const Rig& rig, const std::vector<Pose>& actor,
                      const std::vector<Pose>& reactor);

}  // namespace arflow::synth
