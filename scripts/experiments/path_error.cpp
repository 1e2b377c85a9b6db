// G's error along the sampling path (docs/results.md, "The frame owner"): is a model's forward
// drift over the Euler steps G's own error at t > 0, or the sampler leaving the straight path?
//
//   build/path_error RUN TEST_H5 [PAIRS=50] [STEPS=5]
//
// For the first PAIRS test pairs, forward, without guidance or β, each Euler step's x1_hat is
// compared with the true reaction (MPJPE of the reactor's joints, metres, in the actor's clip
// frame), on two paths:
//   free:    the sampler's own states (what `arflow sample` does);
//   teacher: each next state replaced by the true straight path's point (Eq. 4,
//            x_t = t x1 + (1 - (1 - σ_min) t) x0), so G only ever sees states of its training.
// And the distance of the free state x_t from the true path's point at the same t (RMS over the
// normalised features). If the teacher's error stays low while the free one grows, the drift is
// the sampler leaving the path (exposure); if both grow, G itself is wrong at t > 0.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include "arflow/dataset.h"
#include "arflow/errors.h"
#include "arflow/flow.h"
#include "arflow/generate.h"
#include "arflow/metrics.h"
#include "arflow/pair_layout.h"

using namespace arflow;

namespace {

// Reactor joints [T,55,3] of features x [1,T,336] in the clip frame (normalised by `stats`).
torch::Tensor joints_of(const torch::Tensor& x, const FeatureStats& stats, const Skeleton& skeleton) {
  return feature_joints(skeleton, denormalise(x, stats)).joints.squeeze(0);
}

struct PerStep {
  std::vector<double> t, free_error, teacher_error, off_path;
};

// One pair [T,56,6]: each step's x1_hat MPJPE on the free and the teacher-forced path.
void measure(const PartnerModel& model, const FeatureStats& stats, double sigma_min, const Skeleton& skeleton,
             const torch::Tensor& pair, int steps, PerStep& sums) {
  const PairFeatures f = pair_to_features(pair.unsqueeze(0));
  const int64_t T = pair.size(0);
  const auto actor = f.actor.reshape({1, T, kFeatureDim}), reactor = f.reactor.reshape({1, T, kFeatureDim});
  const auto x0 = normalise(actor, stats), x1 = normalise(reactor, stats);
  const auto true_joints = joints_of(x1, stats, skeleton);
  auto on_path = [&](double t) { return t * x1 + (1 - (1 - sigma_min) * t) * x0; };
  for (bool teacher : {false, true}) {
    GenerateOptions g;
    g.steps = steps;
    g.guidance.kind = GuidanceKind::None;
    g.guidance.beta = 0;
    g.hook = [&](StepState& s) {
      const double e = mean_joint_error(joints_of(s.x1_hat.detach(), stats, skeleton), true_joints);
      (teacher ? sums.teacher_error : sums.free_error)[s.step] += e;
      sums.t[s.step] = s.t;
      if (!teacher) sums.off_path[s.step] += (s.x_t - on_path(s.t)).pow(2).mean().sqrt().item<double>();
      if (teacher) s.x_next = on_path(s.t_next);
    };
    model.generate(actor, {}, g);
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::cerr << "usage: path_error RUN TEST_H5 [PAIRS=50] [STEPS=5]\n";
    return 2;
  }
  try {
    torch::NoGradGuard no_grad;
    const ARFlowRun run = load_arflow_run(argv[1]);  // read once: the network for G, the statistics for the paths
    const auto model = make_arflow_model(run.config, run.net, run.stats, run.step, run.device);
    const Skeleton skeleton = Skeleton::default_adult();
    const RawDataset data = read_dataset(argv[2]);
    const int pairs = argc > 3 ? std::stoi(argv[3]) : 50, steps = argc > 4 ? std::stoi(argv[4]) : 5;
    PerStep sums{std::vector<double>(steps), std::vector<double>(steps), std::vector<double>(steps),
                 std::vector<double>(steps)};
    const int n = std::min<int>(pairs, static_cast<int>(data.sequences.size()));
    for (int i = 0; i < n; ++i)
      measure(*model, run.stats, run.config.sigma_min, skeleton, data.sequences[i].motion, steps, sums);
    std::printf("%s, %d test pairs, %d steps, no guidance, beta 0\n", argv[1], n, steps);
    std::printf("| step | t | x1_hat MPJPE free m | x1_hat MPJPE teacher m | free x_t off the path (RMS) |\n");
    std::printf("|---|---|---|---|---|\n");
    for (int k = 0; k < steps; ++k)
      std::printf("| %d | %.2f | %.3f | %.3f | %.3f |\n", k, sums.t[k], sums.free_error[k] / n,
                  sums.teacher_error[k] / n, sums.off_path[k] / n);
  } catch (const std::exception& e) {
    std::cerr << "path_error: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
