// One line of `arflow stream --format jsonl` input, and a raw f32 frame.
#include <cstring>

#include "arflow/stream.h"
#include "fuzz_target.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  arflow::fuzz::guarded([&] { arflow::parse_json_frame(std::string(reinterpret_cast<const char*>(data), size)); });
  if (size >= 168 * sizeof(float)) {
    float values[168];
    std::memcpy(values, data, sizeof values);
    arflow::fuzz::guarded([&] { arflow::f32_frame(values); });
  }
  return 0;
}
