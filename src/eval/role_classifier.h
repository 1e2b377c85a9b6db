#pragma once
// The role classifier of role switching (paper App. B.5; docs/roles.md): from the given person's
// recent frames, does that person act or react?
#include <cstdint>
#include <string>

#include <torch/torch.h>

#include "arflow/recognizer.h"

namespace arflow {

// A trained role classifier: an ST-GCN recognizer (arflow recognizer train --roles) on windows of
// its training window length, with REC/roles.json saying so.
class RoleClassifier {
 public:
  // UserError "<dir>/...: ..." for a missing or corrupt run, or a recognizer that is not one.
  static RoleClassifier load(const std::string& dir, const std::string& device = "cpu");
  // person: [T,56,3] -> [T] int64, the classifier's state at each frame (0 acting, 1 reacting),
  // from frames <= h only: the raw argmax, held (hold_roles) for `hold()` frames.
  torch::Tensor raw_roles(const torch::Tensor& person) const;
  // The raw state at the last frame of `recent` [L,56,3], the person's latest frames (live use:
  // the last window() frames suffice; fewer at a stream's start) -> 0 acting, 1 reacting. The same
  // as raw_roles(person)'s value at that frame.
  int64_t raw_role_now(const torch::Tensor& recent) const;
  torch::Tensor roles(const torch::Tensor& person) const;
  int64_t window() const { return recognizer_.clip_frames(); }
  int64_t hold() const { return hold_; }
  int64_t step() const { return recognizer_.step(); }

 private:
  explicit RoleClassifier(Recognizer r, int64_t hold) : recognizer_(std::move(r)), hold_(hold) {}
  Recognizer recognizer_;
  int64_t hold_;
};
// Writes RUN/roles.json (what makes a recognizer run a role classifier).
void write_role_classifier_marker(const std::string& dir, int64_t window, int64_t hold);

// How often a role classifier's state agrees with the annotation, summed over the persons added:
// raw [T] int64 (RoleClassifier::raw_roles), truth [T] int64 (0 acting, 1 reacting), the held
// state as hold_roles(raw, hold).
struct RoleAgreement {
  int64_t frames = 0, raw = 0, held = 0;  // frames seen, and those the raw / held state gets right
  void add(const torch::Tensor& raw_roles, const torch::Tensor& truth, int64_t hold);
  double raw_rate() const { return frames > 0 ? double(raw) / double(frames) : -1; }
  double held_rate() const { return frames > 0 ? double(held) / double(frames) : -1; }
};

// A causal debounce: the state changes to the other value only after `hold` consecutive frames of
// it. raw: [T] int64 -> [T] int64. hold <= 1 returns raw.
torch::Tensor hold_roles(const torch::Tensor& raw, int64_t hold);
// The same debounce one frame at a time (a live stream): push(raw) -> the held state.
class RoleHold {
 public:
  explicit RoleHold(int64_t hold) : hold_(hold) {}
  int64_t push(int64_t raw);

 private:
  int64_t hold_, state_ = -1, run_ = 0;  // state_ -1: no frame yet (the first frame sets it)
};

}  // namespace arflow
