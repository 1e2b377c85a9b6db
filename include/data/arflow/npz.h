#pragma once
// NumPy .npz archives (a zip of .npy members, as numpy.savez / savez_compressed write them), via
// libzip. Members are read on demand, so an archive with arrays we cannot read (pickled objects, as
// in SMPL-X model files) is fine as long as we do not ask for those.
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <torch/torch.h>

namespace arflow {

class NpzReader {
 public:
  explicit NpzReader(const std::string& path);  // UserError if missing / not a zip
  ~NpzReader();
  NpzReader(const NpzReader&) = delete;
  NpzReader& operator=(const NpzReader&) = delete;

  std::vector<std::string> names() const;  // array names, without ".npy"
  bool contains(const std::string& name) const;
  torch::Tensor read(const std::string& name) const;  // UserError "<path>[<name>]: ..."

 private:
  std::string path_;
  struct Zip;
  std::unique_ptr<Zip> zip_;
};

// Reads every entry of the zip archive at `path` to its end, so that libzip checks each entry's
// CRC-32 (and ZIP_CHECKCONS the directory): what is wrong with a damaged one ("Not a zip archive",
// "CRC error", ...), or "" when it is whole. Checkpoints are zip archives and LibTorch's reader skips the CRCs; a
// damaged checkpoint crashed inside LibTorch's TorchScript parser (found by fuzz_checkpoint), so load_checkpoint checks
// first.
std::string zip_integrity_error(const std::string& path);

using NamedArrays = std::vector<std::pair<std::string, torch::Tensor>>;

// Writes arrays as "<name>.npy" members; atomic (temporary name, then rename).
// compress = false gives numpy.savez's layout, true numpy.savez_compressed's (deflate).
void write_npz(const std::string& path, const NamedArrays& arrays, bool compress = false);

}  // namespace arflow
