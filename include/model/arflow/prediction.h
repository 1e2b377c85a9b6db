#pragma once
// What the networks return: the flow network G at (x_t, t) (model.h computes it, sampler.h
// consumes it), and the action recognizer's ST-GCN (recognizer.h).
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

// The ST-GCN recognizer on N pairs.
struct Recognition {
  torch::Tensor features;  // [N,width] after global pooling and the mean over the 2 persons
  torch::Tensor logits;    // [N,classes]
};

}  // namespace arflow
