#include "core/memory_policy.hpp"

#include <cstdlib>  // defines __GLIBC__ where the C library is glibc
#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace granlab {

void keep_freed_memory() {
#if defined(__GLIBC__)
  // Blocks up to 32 MiB (DEFAULT_MMAP_THRESHOLD_MAX on 64-bit) from the heap, not mmap; a
  // fixed threshold also turns off glibc's own adjustment of it.
  mallopt(M_MMAP_THRESHOLD, 32 * 1024 * 1024);
  // The heaps (the main one and each thread's arena) trimmed only past 1 GiB free at the top.
  mallopt(M_TRIM_THRESHOLD, 1024 * 1024 * 1024);
#endif
}

}  // namespace granlab
