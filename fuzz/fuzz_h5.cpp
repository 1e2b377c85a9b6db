// A ReGenNet-layout .h5 dataset: HDF5 parses the container; what is fuzzed is what our reader does
// with what HDF5 returns (keys, shapes, dtypes, attributes), with and without --skip-bad, in-process
// (read_dataset's forked probe off, so a crash of HDF5 itself is still seen).
#include <H5Cpp.h>

#include "arflow/dataset.h"
#include "fuzz_target.h"
#include "hdf5_probe.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const bool quiet = [] {
    H5::Exception::dontPrint();     // HDF5's own error stack would print for every bad input
    arflow::set_hdf5_probe(false);  // HDF5's crashes are findings here, and a fork per input is slow
    // HDF5's free lists unbounded: by default a closed file's metadata cache (H5C_t, over 64 KB)
    // is past its list's limit and is freed, so every open asked ASan for a fresh mapping, zeroed
    // it page by page and unmapped it later: half the time of an input (perf, 2026-12-15). Kept
    // on the list, the block is reused. Only HDF5's own blocks are kept; ours still go to ASan.
    H5set_free_list_limits(-1, -1, -1, -1, -1, -1);
    return true;
  }();
  (void)quiet;
  const auto path = arflow::fuzz::as_file(data, size, ".h5");
  arflow::fuzz::guarded([&] { arflow::read_dataset(path, arflow::Flavour::Auto, false); });
  return arflow::fuzz::guarded([&] { arflow::read_dataset(path, arflow::Flavour::Auto, true); });
}
