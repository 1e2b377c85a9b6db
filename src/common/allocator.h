#pragma once
// Process-wide settings for LibTorch workloads: the allocator, the compute threads.
namespace arflow {

// glibc serves large blocks (tensors) with mmap and raises that threshold only when such a block
// is freed, so whether a loop's temporaries come from the heap or from fresh pages (a page fault
// for every 4 KB touched, every step) depends on what the process allocated before: a resumed
// training run that skipped the statistics pass ran at half speed (docs/benchmarks.md). This fixes
// the thresholds (mmap above 32 MB, trim above 256 MB) so the speed does not depend on history.
// Idempotent; does nothing on other C libraries.
void use_steady_allocator();

// n intra-op threads for LibTorch and for the BLAS under it. torch::set_num_threads does not reach
// OpenBLAS's own pthread pool (Debian's libopenblas0-pthread), whose idle workers then spin in
// sched_yield on the other cores (a third of a loaded arflow serve's samples with --threads 1).
// OpenBLAS is found at run time (dlsym), so another BLAS is left as it is.
void set_compute_threads(int n);

}  // namespace arflow
