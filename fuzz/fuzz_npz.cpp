// .npz: a zip of .npy members, through libzip; every member read (NpzReader takes a path).
#include "arflow/npz.h"
#include "fuzz_target.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const auto path = arflow::fuzz::as_file(data, size, ".npz");
  return arflow::fuzz::guarded([&] {
    arflow::NpzReader npz(path);
    for (const auto& name : npz.names()) arflow::fuzz::guarded([&] { npz.read(name); });
  });
}
