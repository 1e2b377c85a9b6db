// A trained ST-GCN recognizer, read-only (recognizer.h).
#include "arflow/recognizer.h"

#include "arflow/checkpoint.h"
#include "arflow/errors.h"
#include "stgcn.h"

namespace arflow {

Recognizer Recognizer::load(const std::string& dir, const std::string& device) {
  Recognizer r;
  r.config_ = read_run_config(dir);
  if (r.config_.method != "stgcn")
    fail(dir + "/config.json",
         "is a '" + r.config_.method + "' run, not a recognizer (train one with arflow recognizer train)");
  r.device_ = parse_device(device);
  r.net_ = make_stgcn(r.config_.model).ptr();
  auto info = load_checkpoint(dir + "/model.pt", r.config_, {{"model", r.net_.get()}}, nullptr, false);
  r.step_ = info.step;
  r.net_->to(r.device_);
  r.net_->eval();
  return r;
}

Recognition Recognizer::run(const torch::Tensor& pairs, int64_t batch) const {
  torch::NoGradGuard no_grad;
  std::vector<torch::Tensor> features, logits;
  for (int64_t first = 0; first < pairs.size(0); first += batch) {
    auto f = pair_to_features(pairs.narrow(0, first, std::min(batch, pairs.size(0) - first)).to(torch::kFloat32));
    auto flat = [&](const torch::Tensor& x) { return x.flatten(-2).to(device_); };  // [b,T,336]
    auto out = net_->forward(flat(f.actor), flat(f.reactor));
    features.push_back(out.features.cpu());
    logits.push_back(out.logits.cpu());
  }
  return {torch::cat(features), torch::cat(logits)};
}

}  // namespace arflow
