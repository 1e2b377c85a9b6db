#pragma once
// Switches for the fuzzer and the tests, not for library users.
#include <cstdint>

namespace arflow {

// read_dataset first walks a file in a forked child, so that a file that crashes HDF5 itself is a
// UserError (dataset.h). That probe is on by default. fuzz_h5 turns it off: it looks for what HDF5
// and our reader do in-process, and a fork per input (~50 ms) would cut its speed about tenfold.
void set_hdf5_probe(bool enabled);

// The most frames of all of a file's sequences together (default 2,000,000: 2.7 GB as float32):
// a test sets a small one instead of writing gigabytes.
void set_hdf5_total_frames_cap(uint64_t frames);

}  // namespace arflow
