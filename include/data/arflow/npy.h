#pragma once
// NumPy .npy files (format versions 1.0-3.0 read, 1.0 written, exactly as numpy 1.24 writes them).
// dtypes: float16/32/64, int8/16/32/64, uint8, bool; little- or big-endian; C or Fortran order.
// Read tensors are always C-contiguous in native byte order.
#include <string>

#include <torch/torch.h>

namespace arflow {

// Parses the bytes of an .npy file; `where` names the source in error messages.
torch::Tensor parse_npy(const std::string& bytes, const std::string& where);
// Serialises a tensor (any supported dtype, any layout; written in C order, little-endian).
std::string serialize_npy(const torch::Tensor& tensor);

torch::Tensor read_npy(const std::string& path);
// Atomic: written to a temporary name and renamed.
void write_npy(const std::string& path, const torch::Tensor& tensor);

}  // namespace arflow
