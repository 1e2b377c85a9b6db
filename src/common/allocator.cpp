#include "allocator.h"

#ifdef __GLIBC__
#include <malloc.h>
#endif

namespace arflow {

void use_steady_allocator() {
#ifdef __GLIBC__
  mallopt(M_MMAP_THRESHOLD, 32 << 20);  // the largest value glibc accepts on 64-bit
  mallopt(M_TRIM_THRESHOLD, 256 << 20);
#endif
}

}  // namespace arflow
