#pragma once
// Role switching (paper App. B.5; docs/roles.md): one person is given, and which of the two acts
// changes over time. ARFlow runs forward (generate the reaction) or in reverse (generate the
// action) with the same model, and the generated partner is joined across a switch without a
// jump. The role classifier that decides the direction is role_classifier.h.
#include <array>
#include <cstdint>
#include <memory>
#include <string>

#include <torch/torch.h>

#include "arflow/config.h"
#include "arflow/generate.h"
#include "arflow/stream.h"

namespace arflow {

// The partner of a given person whose role changes: person [T,56,3] (world coordinates), reverse
// [T] int64 (0: the person acts, generate the reaction; 1: it reacts, generate the action) ->
// [T,56,3] the partner. Two streaming sessions (stream.h) see every frame, forward and reverse
// (only those a direction of `reverse` needs); after a switch at frame s the output crossfades
// from the old direction's partner to the new one's over `blend` frames (6D rotations and
// translations mixed linearly, weight crossfade_weight(h - s + 1, blend)), so it does not jump.
// options.generate.reverse is ignored. A progress bar when `progress`.
torch::Tensor generate_with_roles(const std::shared_ptr<const StreamEngine>& engine, const torch::Tensor& person,
                                  const torch::Tensor& reverse, const StreamOptions& options, int64_t blend = 10,
                                  bool progress = true);

// The same one frame at a time (generate_with_roles runs it; `arflow stream --roles` too): the
// direction of each frame is given as it comes.
class RoleSwitcher {
 public:
  // needed: the directions {forward, reverse} that will be asked for (a live stream: both; each
  // needed one is a session that sees every frame, seeded options.seed + its index).
  RoleSwitcher(const std::shared_ptr<const StreamEngine>& engine, const StreamOptions& options, int64_t blend = 10,
               std::array<bool, 2> needed = {true, true});
  // frame [56,3] of the given person (world coordinates), reverse: 0 (it acts) or 1 (it reacts)
  // -> the partner's frame [56,3], crossfaded from the old direction's for `blend` frames after a
  // switch.
  torch::Tensor push(const torch::Tensor& frame, int64_t reverse);
  int64_t frames() const { return frames_; }
  int64_t switches() const { return switches_; }
  const Reactor& session() const { return sessions_[0] ? *sessions_[0] : *sessions_[1]; }  // context, fade

 private:
  std::unique_ptr<Reactor> sessions_[2];
  int64_t blend_, frames_ = 0, switches_ = 0, switched_at_ = -1, last_ = -1;
};

// The role flags of sample and eval checked against a run's config before anything is loaded:
// roles is auto, forward or reverse; a role classifier with auto and only then; no --reverse (the
// direction follows the roles); an ARFlow run without label conditioning, or, where
// `baseline_forward`, the conditional baseline with forward. UserError naming the field (roles,
// reverse, role_classifier) otherwise.
void check_role_request(const std::string& roles, bool has_classifier, bool reverse, const Config& run,
                        bool baseline_forward);

// A run for role switching, read once: the PartnerModel (describe, the baseline's generation)
// and, for an ARFlow run, the streaming engine on the same weights (null for the baseline).
struct RoleRun {
  std::unique_ptr<PartnerModel> model;
  std::shared_ptr<StreamEngine> engine;
};
RoleRun load_role_run(const std::string& dir, const std::string& device = "cpu");

}  // namespace arflow
