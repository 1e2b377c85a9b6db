#pragma once
// Role-switching sequences as data (paper App. B.5; docs/roles.md): who acts at each frame, and
// the causal windows a role classifier trains on.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include <torch/torch.h>

#include "arflow/dataset.h"

namespace arflow {

// The role annotation of a role-switching sequence (paper App. B.5): who acts first and the frames
// where the acting person changes. It owns the dataset attributes that carry it: first_actor,
// segments, switch_1 .. switch_<segments-1> (arflow synth --role-switching writes them).
struct RoleAnnotation {
  int first_actor = 0;            // who acts from frame 0: 0 = A (channels 0:3), 1 = B
  std::vector<int64_t> switches;  // ascending frames where the other person starts acting
  // The attributes above, for a RawSequence's attributes map.
  std::map<std::string, double> attributes() const;
  // Read back from a sequence's attributes; UserError naming `where` when it has none or they are
  // not whole numbers, first_actor is not 0 or 1, or the switches are not ascending.
  static RoleAnnotation read(const RawSequence& sequence, const std::string& where);
};

// Which person acts at each frame: [frames] int64, 0 = A (channels 0:3), 1 = B: first_actor until
// switches[0], then the other, and so on (switches ascending).
torch::Tensor acting_person(int first_actor, const std::vector<int64_t>& switches, int64_t frames);
// The same from a dataset sequence's attributes (first_actor, segments, switch_1 ..
// switch_<segments-1>: arflow synth --role-switching); UserError naming `where` when it has none.
torch::Tensor acting_person(const RawSequence& sequence, const std::string& where);

// The classifier's classes (the "classes" of its training windows): 0 acting, 1 reacting.
const std::vector<std::string>& role_class_names();

// The role classifier's training windows, causal: for each sequence, each person p and every
// `stride`-th frame h, the W = `window` frames h-W+1..h of person p alone (frames before 0 repeat
// frame 0), as a pair [W,56,6] with p in both channel halves, labelled 0 when p acts at frame h
// (the sequence's role annotation, acting_person in synth.h), 1 when it reacts. UserError for a
// sequence without annotation.
std::vector<RawSequence> role_windows(const RawDataset& data, int64_t window, int64_t stride);
// The window of frames h = 0, stride, 2·stride, ... of one person: person [T,56,3] ->
// [ceil(T / stride),W,56,6] (as role_windows; stride 1: every frame).
torch::Tensor person_windows(const torch::Tensor& person, int64_t window, int64_t stride = 1);

}  // namespace arflow
