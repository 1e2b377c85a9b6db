// Role-switching sequences as data (role_annotation.h).
#include "role_annotation.h"

#include <cmath>
#include <cstdio>

#include "arflow/errors.h"
#include "arflow/pair_layout.h"

namespace arflow {

const std::vector<std::string>& role_class_names() {
  static const std::vector<std::string> names = {"acting", "reacting"};
  return names;
}

torch::Tensor acting_person(int first_actor, const std::vector<int64_t>& switches, int64_t frames) {
  auto out = torch::full({frames}, first_actor, torch::kLong);
  for (int64_t from : switches)
    if (from < frames) {
      auto after = out.narrow(0, from, frames - from);
      after.copy_(1 - after);  // the other person from here on
    }
  return out;
}

std::map<std::string, double> RoleAnnotation::attributes() const {
  std::map<std::string, double> out = {{"first_actor", double(first_actor)}, {"segments", double(switches.size() + 1)}};
  for (size_t s = 1; s <= switches.size(); ++s) out["switch_" + std::to_string(s)] = double(switches[s - 1]);
  return out;
}

RoleAnnotation RoleAnnotation::read(const RawSequence& sequence, const std::string& where) {
  auto value = [&](const std::string& name) {
    const auto it = sequence.attributes.find(name);
    if (it == sequence.attributes.end())
      fail(where, "has no role annotation (attribute " + name + ": a role-switching synth set writes it)");
    if (!(it->second >= 0) || it->second != std::floor(it->second) || it->second > 1e9)
      fail(where, "role annotation " + name + " is not a whole number >= 0");
    return static_cast<int64_t>(it->second);
  };
  const int64_t first = value("first_actor"), segments = value("segments");
  if (first > 1) fail(where, "role annotation first_actor must be 0 or 1");
  std::vector<int64_t> switches;
  for (int64_t s = 1; s < segments; ++s) {
    switches.push_back(value("switch_" + std::to_string(s)));
    if (switches.size() > 1 && switches.back() <= switches[switches.size() - 2])
      fail(where, "role annotation switch_" + std::to_string(s) + " is not after the previous switch");
  }
  return {static_cast<int>(first), switches};
}

torch::Tensor acting_person(const RawSequence& sequence, const std::string& where) {
  const auto roles = RoleAnnotation::read(sequence, where);
  return acting_person(roles.first_actor, roles.switches, sequence.motion.size(0));
}

torch::Tensor person_windows(const torch::Tensor& person, int64_t window, int64_t stride) {
  const auto ends = torch::arange(0, person.size(0), stride, torch::kLong);  // the windows' frames h
  // frame index of window h's slot i: h - W + 1 + i, clamped at 0
  auto index = (ends.unsqueeze(1) + torch::arange(window, torch::kLong).unsqueeze(0) - (window - 1)).clamp_min(0);
  auto frames = person.index_select(0, index.flatten()).view({ends.size(0), window, kNumRows, 3});
  return torch::cat({frames, frames}, -1);  // the person in both channel halves
}

std::vector<RawSequence> role_windows(const RawDataset& data, int64_t window, int64_t stride) {
  if (window < 1 || stride < 1) fail_field("roles", "the window and the stride must be at least 1 frame");
  std::vector<RawSequence> out;
  for (const auto& seq : data.sequences) {
    const auto acting = acting_person(seq, data.path + "[" + seq.key + "]");
    const size_t kept = 2 * size_t((seq.motion.size(0) + stride - 1) / stride);  // both persons' windows
    if (out.size() + kept > 999999)
      fail(data.path, "more than 999,999 role windows: use a larger window or fewer sequences");
    for (int p = 0; p < 2; ++p) {
      const auto windows = person_windows(seq.motion.narrow(-1, 3 * p, 3), window, stride);
      for (int64_t h = 0; h < seq.motion.size(0); h += stride) {
        const int label = acting[h].item<int64_t>() == p ? 0 : 1;
        char key[64];
        std::snprintf(key, sizeof key, "N%06zuA%03d", out.size(), label + 1);
        out.push_back({key, windows[h / stride].contiguous(), label, {{"person", double(p)}, {"frame", double(h)}}});
      }
    }
  }
  return out;
}

}  // namespace arflow
