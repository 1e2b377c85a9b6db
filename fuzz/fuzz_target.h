#pragma once
// What every harness checks: the reader either returns or throws arflow::UserError (the one
// exception for bad input, which the CLI prints as one line and exit 2). Anything else that
// escapes (c10::Error, std::exception) is a finding: abort, so libFuzzer saves the input.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <typeinfo>

#include "arflow/errors.h"

namespace arflow::fuzz {

template <typename F>
int guarded(F f) {
  try {
    f();
  } catch (const arflow::UserError&) {
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fuzz: not a UserError: %s: %s\n", typeid(e).name(), e.what());
    std::abort();
  }
  return 0;
}

// The input as a file under /tmp (readers that take a path: HDF5, checkpoints, npz), one per
// process, rewritten per input, removed when the process exits normally.
std::string as_file(const uint8_t* data, size_t size, const char* suffix);

}  // namespace arflow::fuzz
