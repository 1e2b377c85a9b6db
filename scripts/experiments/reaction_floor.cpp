// What one recorded reaction allows (docs/results.md, "What one recorded reaction allows"): how close,
// by MPJPE, can any model come to the one recorded reaction of a synthetic test actor?
//
//   build/experiments/reaction_floor [SEED=7] [TEST=200] [DRAWS=16] [GENERATED_DIR]
//
// For each test sequence of `arflow synth --seed SEED --test TEST` (the default 60 frames at 30 fps), the reactor is
// drawn again DRAWS times against the same actor motion, with some of its parameters redrawn from the generator's own
// distributions (sample_params with fresh seeds):
//   style:     the reactor's response style (no actor gesture reads it);
//   timing:    its reaction time, its standing pelvis height and its idle-life noise (no actor
//              motion reads them);
//   placement: where it stands and faces at the start (distance, lateral offset, facing). The
//              actor's motion does read these (it looks at the reactor, walks up to it): a causal
//              model learns them only as the actor's frames show them, so redrawing them
//              overstates what is hidden, most at the end of a clip.
// Printed per class and over all, in metres over the reactor's 55 joints and every frame:
//   sampler: a redrawn reactor against the recorded one (what a generator that samples those
//            parts perfectly scores);
//   mean:    the joint-wise mean of the DRAWS redraws against the recorded one: what one fixed
//            answer per actor scores, an estimate from above of the best such answer (16 draws;
//            the joint-wise mean is not quite what minimises a mean distance).
//   spread:  the real spread per actor for the style + timing and the all-three redraws: eval
//            --per-actor's measure (per_actor_diversity of reaction_descriptor in the actor's
//            clip frame) over the DRAWS redraws of each actor, what a model's "spread per actor"
//            is to be read against (the first bounds it from below, the second from above);
//   model:   with GENERATED_DIR (a folder of `arflow sample --key KEY --out GENERATED_DIR/KEY.npy`
//            outputs, KEY the test file's N<index:06d>A<class:03d>), the generated reactor
//            against the recorded one: what `arflow eval` calls MPJPE, by class.
// Style and timing are hidden for certain: their sampler columns bound from below what a model that
// samples them as the benchmark does can score (a model with one fixed answer: the mean column).
// The contact depth is not redrawn, though handshake and high five hide it from the actor, so
// these are a little low there. The columns with placement are what a model that reads nothing
// of the placement from the actor would score.
#include <array>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include "arflow/errors.h"
#include "arflow/metrics.h"
#include "arflow/npy.h"
#include "arflow/pair_layout.h"
#include "../../src/data/synth_internal.h"

using namespace arflow;
using namespace arflow::synth;

namespace {

enum Redraw { kStyle = 1, kTiming = 2, kPlacement = 4 };

// `p` with the parts named by `what` taken from `fresh`.
Params redrawn(Params p, const Params& fresh, int what) {
  if (what & kStyle) p.style = fresh.style;
  if (what & kTiming) {
    p.reaction_time = fresh.reaction_time;
    p.reactor_height = fresh.reactor_height;
    p.noise_seed = fresh.noise_seed;  // the reactor's idle life (the actor is drawn already)
  }
  if (what & kPlacement) {
    p.distance = fresh.distance;
    p.lateral = fresh.lateral;
    p.facing = fresh.facing;
  }
  return p;
}

struct Actor {
  std::vector<Pose> poses;
  std::vector<Joints> seen;  // what the reactor's delay line reads
};

// The pair [T,56,6] of `actor` and the reactor drawn against it with `p`.
torch::Tensor drawn_pair(const Rig& rig, const Params& p, const Actor& actor) {
  return to_pair(p, rig, actor.poses, generate_reactor(p, rig, actor.seen));
}
// Its reactor's joints [T,55,3] (the scene's world frame).
torch::Tensor reactor_of(const Skeleton& skeleton, const torch::Tensor& pair) {
  return pair_joints(skeleton, pair).select(-3, 1);
}

// The redraw sets, in column order; the last two also get the joint-wise mean's column.
constexpr int kSets[] = {kStyle, kTiming, kPlacement, kStyle | kTiming, kStyle | kTiming | kPlacement};
constexpr int kNumSets = 5, kNumColumns = kNumSets + 5;  // + the two means, the two spreads, the model
using Sums = std::array<double, kNumColumns>;            // summed over pairs

// `generated`: the pair file [T,56,6] of a model's reactor to this actor, or "" (no model column).
Sums one_pair(const Skeleton& skeleton, const Rig& rig, const DatasetEntry& entry, const SynthOptions& options,
              int draws, const std::string& generated) {
  const Params p = sample_params(entry.class_index, entry.seed, options);
  Actor actor{generate_actor(p, rig), {}};
  for (const auto& pose : actor.poses) actor.seen.push_back(pose.joints);
  const auto recorded = reactor_of(skeleton, drawn_pair(rig, p, actor));
  Random seeds(entry.seed ^ 0x9E3779B97F4A7C15ULL);
  Sums out{};
  for (int set = 0; set < kNumSets; ++set) {
    std::vector<torch::Tensor> all, pairs;
    for (int k = 0; k < draws; ++k) {
      const auto fresh = sample_params(entry.class_index, seeds.next(), options);
      pairs.push_back(drawn_pair(rig, redrawn(p, fresh, kSets[set]), actor));
      const auto joints = reactor_of(skeleton, pairs.back());
      out[set] += mean_joint_error(joints, recorded) / draws;
      all.push_back(joints);
    }
    if (set >= kNumSets - 2) {
      out[set + 2] = mean_joint_error(torch::stack(all).mean(0), recorded);
      if (draws >= 2) {  // [1,DRAWS,288]: eval --per-actor's measure
        const auto descriptors = reaction_descriptor(canonical_joints(skeleton, torch::stack(pairs)));
        out[set + 4] = per_actor_diversity(descriptors.unsqueeze(0));
      }
    }
  }
  if (!generated.empty()) {
    const auto pair = read_npy(generated);
    if (pair.dim() != 3 || pair.size(0) != recorded.size(0))
      fail(generated, "expected the generated pair [" + std::to_string(recorded.size(0)) + ",56,6] of " + entry.key +
                          ", got " + c10::str(pair.sizes()));
    out[kNumColumns - 1] = mean_joint_error(pair_joints(skeleton, pair).select(-3, 1), recorded);
  }
  return out;
}

// argv[i] as a whole number >= lowest, or `otherwise` when absent.
int64_t whole_argument(int argc, char** argv, int i, const char* name, int64_t otherwise, int64_t lowest) {
  if (argc <= i) return otherwise;
  size_t used = 0;
  int64_t v = 0;
  try {
    v = std::stoll(argv[i], &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || argv[i][used] != 0 || v < lowest)
    fail(name, "must be a whole number >= " + std::to_string(lowest) + ", got '" + std::string(argv[i]) + "'");
  return v;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const auto seed = static_cast<uint64_t>(whole_argument(argc, argv, 1, "SEED", 7, 0));
    const int64_t count = whole_argument(argc, argv, 2, "TEST", 200, 1);
    const int draws = static_cast<int>(whole_argument(argc, argv, 3, "DRAWS", 16, 1));
    const std::string generated_dir = argc > 4 ? argv[4] : "";
    torch::NoGradGuard no_grad;
    SynthOptions options;
    options.seed = seed;
    const Skeleton skeleton = Skeleton::default_adult();
    const Rig rig(skeleton);
    const auto& names = synth_class_names();
    std::vector<Sums> sums(names.size() + 1, Sums{});
    std::vector<int64_t> pairs(names.size() + 1, 0);
    std::vector<double> model_per_pair;  // for the interval of the model's mean
    for (int64_t i = 0; i < count; ++i) {
      const auto entry = dataset_entry(seed, 1, i);
      const Sums s = one_pair(skeleton, rig, entry, options, draws,
                              generated_dir.empty() ? "" : generated_dir + "/" + entry.key + ".npy");
      for (size_t row : {size_t(entry.class_index), names.size()}) {
        for (int m = 0; m < kNumColumns; ++m) sums[row][m] += s[m];
        ++pairs[row];
      }
      if (!generated_dir.empty()) model_per_pair.push_back(s[kNumColumns - 1]);
    }
    std::printf(
        "synth --seed %llu, the first %lld test sequences, %d redraws each; reactor MPJPE against the "
        "recorded reaction, m\n",
        static_cast<unsigned long long>(seed), static_cast<long long>(count), draws);
    std::printf(
        "| class | pairs | style: sampler | timing: sampler | placement: sampler | style + timing: sampler | "
        "all three: sampler | style + timing: mean | all three: mean | style + timing: spread | all three: spread "
        "|%s\n",
        generated_dir.empty() ? "" : " model |");
    std::printf("|---|---|---|---|---|---|---|---|---|---|---|%s\n", generated_dir.empty() ? "" : "---|");
    for (size_t row = 0; row <= names.size(); ++row) {
      if (pairs[row] == 0) continue;
      const double n = static_cast<double>(pairs[row]);
      std::printf("| %s | %lld |", row < names.size() ? names[row].c_str() : "all", static_cast<long long>(pairs[row]));
      for (int m = 0; m < kNumColumns - (generated_dir.empty() ? 1 : 0); ++m) std::printf(" %.3f |", sums[row][m] / n);
      std::printf("\n");
    }
    if (!model_per_pair.empty()) {
      const auto v = torch::tensor(model_per_pair, torch::kFloat64);
      std::printf("model: MPJPE %.3f m, 95%% interval of the mean over these test actors +- %.3f (1.96 sd / sqrt(n))\n",
                  v.mean().item<double>(),
                  1.96 * v.std().item<double>() / std::sqrt(static_cast<double>(model_per_pair.size())));
    }
  } catch (const std::exception& e) {
    std::cerr << "reaction_floor: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
