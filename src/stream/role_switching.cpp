// Role switching: one model, two directions, a crossfade at each switch (role_switching.h).
#include "role_switching.h"

#include "arflow/checkpoint.h"
#include "arflow/errors.h"
#include "arflow/pair_layout.h"
#include "progress.h"

namespace arflow {

void check_role_request(const std::string& roles, bool has_classifier, bool reverse, const Config& run,
                        bool baseline_forward) {
  if (roles != "auto" && roles != "forward" && roles != "reverse")
    fail_field("roles", "must be auto, forward or reverse, not '" + roles + "'");
  if (reverse) fail_field("reverse", "does not go with roles (the direction follows the roles)");
  if (roles == "auto" && !has_classifier) fail_field("role_classifier", "is needed with roles auto");
  if (roles != "auto" && has_classifier) fail_field("role_classifier", "is used only with roles auto");
  if (run.method != "arflow" && !(baseline_forward && roles == "forward"))
    fail_field("roles", "the " + run.method +
                            " baseline is conditional: it generates only forward and cannot switch roles" +
                            (baseline_forward ? " (roles forward)" : ""));
  if (run.method == "arflow" && run.model.num_classes > 0)
    fail_field("roles", "needs an unconstrained model (no label condition)");
}

RoleRun load_role_run(const std::string& dir, const std::string& device) {
  if (read_run_config(dir).method != "arflow") return {load_model(dir, device), nullptr};
  auto run = load_arflow_run(dir, device);
  auto model = make_arflow_model(run.config, run.net, run.stats, run.step, run.device);
  return {std::move(model), std::make_shared<StreamEngine>(std::move(run))};
}

RoleSwitcher::RoleSwitcher(const std::shared_ptr<const StreamEngine>& engine, const StreamOptions& options,
                           int64_t blend, std::array<bool, 2> needed)
    : blend_(blend) {
  for (int d = 0; d < 2; ++d) {
    if (!needed[d]) continue;
    StreamOptions o = options;
    o.generate.reverse = d == 1;
    o.seed = options.seed + uint64_t(d);
    sessions_[d] = std::make_unique<Reactor>(engine, o);
  }
}

torch::Tensor RoleSwitcher::push(const torch::Tensor& frame, int64_t reverse) {
  if (reverse != 0 && reverse != 1) fail_field("roles", "a direction is 0 (forward) or 1 (reverse)");
  if (!sessions_[reverse]) fail_field("roles", "this switcher was made without that direction");
  torch::Tensor partner[2];
  for (int d = 0; d < 2; ++d)
    if (sessions_[d]) partner[d] = sessions_[d]->push(frame);
  if (last_ >= 0 && reverse != last_) switched_at_ = frames_, ++switches_;
  last_ = reverse;
  const int64_t h = frames_++;
  if (switched_at_ < 0 || h - switched_at_ + 1 >= blend_) return partner[reverse];
  const double w = crossfade_weight(h - switched_at_ + 1, blend_);
  // Both partners as features in one frame (at the given person's translation now), mixed.
  const auto at = translation_frame(frame[kTranslationRow]);
  const auto old_features = person_to_features(partner[1 - reverse].unsqueeze(0), at);
  const auto new_features = person_to_features(partner[reverse].unsqueeze(0), at);
  return features_to_person((1 - w) * old_features + w * new_features, at)[0];
}

torch::Tensor generate_with_roles(const std::shared_ptr<const StreamEngine>& engine, const torch::Tensor& person,
                                  const torch::Tensor& reverse, const StreamOptions& options, int64_t blend,
                                  bool progress) {
  const int64_t T = person.size(0);
  if (reverse.numel() != T) fail_field("roles", "one direction per frame is needed");
  auto direction = reverse.to(torch::kLong).contiguous();
  if (T > 0 && (direction.min().item<int64_t>() < 0 || direction.max().item<int64_t>() > 1))
    fail_field("roles", "a direction is 0 (forward) or 1 (reverse)");
  const int64_t* dir = direction.data_ptr<int64_t>();
  RoleSwitcher switcher(engine, options, blend,
                        {(direction == 0).any().item<bool>(), (direction == 1).any().item<bool>()});
  auto out = torch::empty({T, kNumRows, 3});
  std::unique_ptr<Progress> bar;
  if (progress) bar = std::make_unique<Progress>("roles", T);
  for (int64_t h = 0; h < T; ++h) {
    check_interrupted();
    out[h] = switcher.push(person[h], dir[h]);
    if (bar) bar->update(h + 1);
  }
  if (bar) bar->finish();
  return out;
}

}  // namespace arflow
