#pragma once
// Process-wide allocator settings for LibTorch workloads.
namespace arflow {

// glibc serves large blocks (tensors) with mmap and raises that threshold only when such a block
// is freed, so whether a loop's temporaries come from the heap or from fresh pages (a page fault
// for every 4 KB touched, every step) depends on what the process allocated before: a resumed
// training run that skipped the statistics pass ran at half speed (docs/benchmarks.md). This fixes
// the thresholds (mmap above 32 MB, trim above 256 MB) so the speed does not depend on history.
// Idempotent; does nothing on other C libraries.
void use_steady_allocator();

}  // namespace arflow
