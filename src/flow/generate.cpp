#include "arflow/errors.h"
#include "arflow/pair_layout.h"
#include "arflow/train.h"

namespace arflow {

torch::Tensor generate_partner(const Run& run, const torch::Tensor& person, const torch::Tensor& origin, int count,
                               int steps, bool reverse, int label) {
  if (count < 1) fail("sample", "--count must be at least 1");
  const int64_t T = person.size(0);
  if (T > run.config.model.max_frames)
    fail("sample", "the motion has " + std::to_string(T) + " frames, the model takes at most " +
                       std::to_string(run.config.model.max_frames));
  torch::NoGradGuard no_grad;
  auto known = normalise(person_to_features(person, origin).reshape({1, T, kFeatureDim}), run.stats)
                   .expand({count, T, kFeatureDim}).contiguous().to(run.device);
  torch::Tensor labels;
  if (run.config.model.num_classes > 0) labels = torch::full({count}, label, torch::kLong);
  const auto type = run.config.model.predict_v ? PredictionType::V : PredictionType::X1;
  auto G = run.predictor(labels);
  auto generated = reverse ? sample_reverse(G, known, steps, type, run.config.sigma_min)
                           : sample_forward(G, known, steps, type, run.config.sigma_min);
  auto features = denormalise(generated, run.stats).to(torch::kCPU).reshape({count, T, kNumRows, 6});
  return features_to_person(features, origin.expand({count, 3}));
}

}  // namespace arflow
