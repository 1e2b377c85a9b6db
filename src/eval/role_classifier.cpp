// The role classifier (role_classifier.h).
#include "role_classifier.h"

#include <algorithm>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "arflow/errors.h"
#include "files.h"
#include "json_file.h"
#include "role_annotation.h"

namespace arflow {

int64_t RoleHold::push(int64_t raw) {
  if (state_ < 0 || hold_ <= 1) return state_ = raw;
  run_ = raw != state_ ? run_ + 1 : 0;
  if (run_ >= hold_) state_ = raw, run_ = 0;
  return state_;
}

torch::Tensor hold_roles(const torch::Tensor& raw, int64_t hold) {
  auto r = raw.to(torch::kLong).contiguous();
  auto out = torch::empty_like(r);
  const int64_t* in = r.data_ptr<int64_t>();
  int64_t* o = out.data_ptr<int64_t>();
  RoleHold held(hold);
  for (int64_t h = 0; h < r.size(0); ++h) o[h] = held.push(in[h]);
  return out;
}

void RoleAgreement::add(const torch::Tensor& raw_roles, const torch::Tensor& truth, int64_t hold) {
  if (raw_roles.numel() != truth.numel()) fail("roles", "one annotated role per frame is needed");
  frames += truth.numel();
  raw += (raw_roles == truth).sum().item<int64_t>();
  held += (hold_roles(raw_roles, hold) == truth).sum().item<int64_t>();
}

void write_role_classifier_marker(const std::string& dir, int64_t window, int64_t hold) {
  nlohmann::json j = {{"window", window}, {"hold", hold}, {"classes", role_class_names()}};
  write_file_atomic(dir + "/roles.json", j.dump(2) + "\n");
}

RoleClassifier RoleClassifier::load(const std::string& dir, const std::string& device) {
  const std::string marker = dir + "/roles.json";
  if (!std::filesystem::exists(marker))
    fail(marker, "missing: not a role classifier (a recognizer trained for roles is)");
  const auto j = read_json_file(marker);
  if (!j.contains("hold") || !j["hold"].is_number_integer() || j["hold"].get<int64_t>() < 0)
    fail(marker, "needs \"hold\": a whole number of frames >= 0");
  auto recognizer = Recognizer::load(dir, device);
  if (recognizer.num_classes() != 2)
    fail(dir, "is a recognizer of " + std::to_string(recognizer.num_classes()) + " classes, not a role classifier (2)");
  return RoleClassifier(std::move(recognizer), j["hold"].get<int64_t>());
}

torch::Tensor RoleClassifier::raw_roles(const torch::Tensor& person) const {
  return recognizer_.run(person_windows(person, window())).logits.argmax(-1);
}

int64_t RoleClassifier::raw_role_now(const torch::Tensor& recent) const {
  const int64_t L = recent.size(0);
  if (L == 0) fail("roles", "the role classifier needs at least one frame");
  const auto start = std::max<int64_t>(0, L - window());  // frames before the last window are not read
  const auto last = recent.narrow(0, start, L - start);
  return recognizer_.run(person_windows(last, window()).narrow(0, last.size(0) - 1, 1))
      .logits.argmax(-1)
      .item<int64_t>();
}

torch::Tensor RoleClassifier::roles(const torch::Tensor& person) const { return hold_roles(raw_roles(person), hold_); }

}  // namespace arflow
