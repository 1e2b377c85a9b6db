// BVH text, against the SMPL-X skeleton (what arflow sample --actor X.bvh does).
#include "arflow/bvh.h"
#include "fuzz_target.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const arflow::Skeleton skeleton = arflow::Skeleton::default_adult();
  return arflow::fuzz::guarded(
      [&] { arflow::parse_bvh(std::string(reinterpret_cast<const char*>(data), size), "fuzz.bvh", skeleton); });
}
