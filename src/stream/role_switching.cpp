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
  if (reverse) fail_field("reverse", "does not go with --roles (the direction follows the roles)");
  if (roles == "auto" && !has_classifier) fail_field("role_classifier", "is needed with --roles auto");
  if (roles != "auto" && has_classifier) fail_field("role_classifier", "is used only with --roles auto");
  if (run.method != "arflow" && !(baseline_forward && roles == "forward"))
    fail_field("roles", "the " + run.method +
                            " baseline is conditional: it generates only forward and cannot switch roles" +
                            (baseline_forward ? " (--roles forward)" : ""));
  if (run.method == "arflow" && run.model.num_classes > 0)
    fail_field("roles", "needs an unconstrained model (no --condition label)");
}

RoleRun load_role_run(const std::string& dir, const std::string& device) {
  if (read_run_config(dir).method != "arflow") return {load_model(dir, device), nullptr};
  auto run = load_arflow_run(dir, device);
  auto model = make_arflow_model(run.config, run.net, run.stats, run.step, run.device);
  return {std::move(model), std::make_shared<StreamEngine>(std::move(run))};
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
  const bool any[2] = {(direction == 0).any().item<bool>(), (direction == 1).any().item<bool>()};
  std::unique_ptr<Reactor> sessions[2];
  for (int d = 0; d < 2; ++d) {
    if (!any[d]) continue;
    StreamOptions o = options;
    o.generate.reverse = d == 1;
    o.seed = options.seed + uint64_t(d);
    sessions[d] = std::make_unique<Reactor>(engine, o);
  }
  auto out = torch::empty({T, kNumRows, 3});
  std::unique_ptr<Progress> bar;
  if (progress) bar = std::make_unique<Progress>("roles", T);
  int64_t switched_at = -1;
  for (int64_t h = 0; h < T; ++h) {
    check_interrupted();
    torch::Tensor partner[2];
    for (int d = 0; d < 2; ++d)
      if (sessions[d]) partner[d] = sessions[d]->push(person[h]);
    const int64_t now = dir[h];
    if (h > 0 && now != dir[h - 1]) switched_at = h;
    torch::Tensor frame = partner[now];
    if (switched_at >= 0 && h - switched_at + 1 < blend) {
      const double w = crossfade_weight(h - switched_at + 1, blend);
      // Both partners as features in one frame (at the given person's translation now), mixed.
      const auto at = translation_frame(person[h][kTranslationRow]);
      const auto old_features = person_to_features(partner[1 - now].unsqueeze(0), at);
      const auto new_features = person_to_features(partner[now].unsqueeze(0), at);
      frame = features_to_person((1 - w) * old_features + w * new_features, at)[0];
    }
    out[h] = frame;
    if (bar) bar->update(h + 1);
  }
  if (bar) bar->finish();
  return out;
}

}  // namespace arflow
