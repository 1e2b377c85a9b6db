#pragma once
// ReGenNet-format datasets (.h5): reading, writing and the labels of their keys (docs/io.md).
// The training clips and batches made from them are loader.h.
//
// File: one float32 dataset [T,56,6] (axis-angle pair, ReGenNet layout) per sequence at the root.
// Labels come from the keys, as ReGenNet's feeders read them (data_loaders/a2m/feeder.py):
// NTU120-AS: the 3 digits after the last 'A' minus 1, A001..A026 -> 0..25 (NTU's own numbers
// A050-A060, A106-A120 are read too, in that order); Chi3D-AS: the integer after the last '_',
// 0..7 (Grab, Handshake, Hit, HoldingHands, Hug, Kick, Posing, Push; the class name is read too);
// ours "N<index:06d>A<class:03d>" with the class names in the root attribute `classes` (JSON list).
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include <torch/torch.h>

namespace arflow {

enum class Flavour { Auto, Ntu, Chi3d, Synth };
Flavour parse_flavour(const std::string& name);  // "auto" | "ntu" | "chi3d" | "synth"
const char* flavour_name(Flavour f);

struct RawSequence {
  std::string key;
  torch::Tensor motion;                      // [T,56,6] float32 axis-angle pair
  int label;                                 // 0-based class index
  std::map<std::string, double> attributes;  // numeric per-sequence attributes, if any
};

struct RawDataset {
  std::string path;
  Flavour flavour;
  std::vector<std::string> classes;
  std::vector<RawSequence> sequences;
};

// Label of a key for a flavour (0-based); UserError "<file>[<key>]: ..." when the key has none.
int label_from_key(const std::string& key, Flavour flavour, const std::vector<std::string>& classes,
                   const std::string& file);
const std::vector<std::string>& ntu_class_names();    // NTU's "A050" ... "A120" for labels 0..25 (26)
const std::vector<std::string>& chi3d_class_names();  // Grab ... Push (8)

// The sequence with this key; UserError "<file>: no sequence with key '<key>'" when absent.
const RawSequence& find_sequence(const RawDataset& data, const std::string& key);

// Reads every sequence. Bad sequences (wrong rank/shape/dtype, NaN, no label) are a UserError
// naming file and key, or, with skip_bad, skipped with a warning on stderr. The file's structure is
// first walked in a forked child: a file that crashes HDF5 itself (Debian's 1.10.8 does on some
// corrupt files, inside H5Fopen) is a UserError, not a crash of the caller.
RawDataset read_dataset(const std::string& path, Flavour flavour = Flavour::Auto, bool skip_bad = false);
// The same without the motion: flavour, classes, and per sequence the key, label and attributes,
// its motion undefined. The header checks (rank, shape, dtype, size, label) are read_dataset's;
// the values are not read, so a sequence with NaN is not refused here. For what a command needs
// before the data (the class count), without reading every frame twice.
RawDataset read_dataset_structure(const std::string& path, Flavour flavour = Flavour::Auto, bool skip_bad = false);
// Writes sequences (atomic). `classes` goes to the root attribute when non-empty.
void write_dataset(const std::string& path, const std::vector<std::string>& classes,
                   const std::vector<RawSequence>& sequences);

}  // namespace arflow
