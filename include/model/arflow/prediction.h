#pragma once
// What a network of the flow predicts at (x_t, t) (model.h computes it, sampler.h consumes it).
#include <functional>

#include <torch/torch.h>

namespace arflow {

// What the network predicts at (x_t, t): x1_hat (and x0_hat when the model has that head), or v.
struct Prediction {
  torch::Tensor x1_hat;  // [B,T,D] or undefined
  torch::Tensor x0_hat;  // [B,T,D] or undefined
  torch::Tensor v;       // [B,T,D] or undefined
};
using Predictor = std::function<Prediction(const torch::Tensor& x_t, const torch::Tensor& t)>;

enum class PredictionType { X1, V };

}  // namespace arflow
