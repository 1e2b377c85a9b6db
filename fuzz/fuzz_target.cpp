#include "fuzz_target.h"

#include <unistd.h>

#include <fstream>

namespace arflow::fuzz {

std::string as_file(const uint8_t* data, size_t size, const char* suffix) {
  static const std::string path = "/tmp/arflow-fuzz-" + std::to_string(getpid()) + suffix;
  std::ofstream(path, std::ios::binary | std::ios::trunc).write(reinterpret_cast<const char*>(data), std::streamsize(size));
  return path;
}

}  // namespace arflow::fuzz
