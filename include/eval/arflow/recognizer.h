#pragma once
// The action recognizer of the paper's evaluation (section 4.1, App. H): a trained ST-GCN,
// read-only. Its 256-d features give FID, diversity and multimodality; its logits the
// accuracy. Trained by the shared training loop as the method "stgcn" (train.h).
#include <memory>
#include <string>

#include <torch/torch.h>

#include "arflow/config.h"
#include "arflow/pair_layout.h"
#include "arflow/prediction.h"

namespace arflow {

struct STGCNImpl;  // the network (an internal header of the model layer)

// A trained recognizer, read-only, in eval mode.
class Recognizer {
 public:
  // REC/config.json + REC/model.pt; UserError "<dir>/...: ..." for a missing or corrupt run or a
  // run of another method.
  static Recognizer load(const std::string& dir, const std::string& device = "cpu");
  // Pairs in the file layout, axis-angle [N,T,56,6] (actor channels 0:3) -> features and logits,
  // batched by `batch`, on CPU.
  Recognition run(const torch::Tensor& pairs, int64_t batch = 64) const;
  int num_classes() const { return config_.model.num_classes; }
  int clip_frames() const { return config_.train.clip_frames; }
  int64_t step() const { return step_; }
  const Config& config() const { return config_; }

 private:
  Config config_;
  std::shared_ptr<STGCNImpl> net_;
  int64_t step_ = 0;
  torch::Device device_ = torch::kCPU;
};

}  // namespace arflow
