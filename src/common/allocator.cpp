#include "allocator.h"

#include <dlfcn.h>

#include <torch/torch.h>

#ifdef __GLIBC__
#include <malloc.h>
#endif

namespace arflow {

void set_compute_threads(int n) {
  torch::set_num_threads(n);
  using SetThreads = void (*)(int);
  if (auto set_blas_threads = reinterpret_cast<SetThreads>(dlsym(RTLD_DEFAULT, "openblas_set_num_threads")))
    set_blas_threads(n);
}

void use_steady_allocator() {
#ifdef __GLIBC__
  mallopt(M_MMAP_THRESHOLD, 32 << 20);  // the largest value glibc accepts on 64-bit
  mallopt(M_TRIM_THRESHOLD, 256 << 20);
#endif
}

}  // namespace arflow
