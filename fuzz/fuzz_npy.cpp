// .npy: parse_npy on the bytes (read_npy reads the whole file and calls it).
#include "arflow/npy.h"
#include "fuzz_target.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return arflow::fuzz::guarded(
      [&] { arflow::parse_npy(std::string(reinterpret_cast<const char*>(data), size), "fuzz.npy"); });
}
