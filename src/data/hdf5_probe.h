#pragma once
// A switch for the fuzzer, not for library users.
namespace arflow {

// read_dataset first walks a file in a forked child, so that a file that crashes HDF5 itself is a
// UserError (dataset.h). That probe is on by default. fuzz_h5 turns it off: it looks for what HDF5
// and our reader do in-process, and a fork per input (~50 ms) would cut its speed about tenfold.
void set_hdf5_probe(bool enabled);

}  // namespace arflow
