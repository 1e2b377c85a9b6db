#include "fuzz_target.h"

#include <unistd.h>

#include <cstdio>
#include <fstream>

namespace arflow::fuzz {

namespace {
// The process's input file, removed when the process ends normally (-max_total_time, -runs). A
// crash leaves it: libFuzzer keeps the crashing input itself in findings/.
struct InputFile {
  std::string path;
  ~InputFile() { std::remove(path.c_str()); }
};
}  // namespace

std::string as_file(const uint8_t* data, size_t size, const char* suffix) {
  static const InputFile file{"/tmp/arflow-fuzz-" + std::to_string(getpid()) + suffix};
  std::ofstream(file.path, std::ios::binary | std::ios::trunc)
      .write(reinterpret_cast<const char*>(data), std::streamsize(size));
  return file.path;
}

}  // namespace arflow::fuzz
