// The process's memory policy (core/memory_policy.hpp): a large block, once freed, stays with the
// process for the next allocations instead of going back to the operating system.

#include "core/memory_policy.hpp"

#include <gtest/gtest.h>

#include <cstddef>
#include <cstdlib>
#include <cstring>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace granlab {
namespace {

#if defined(__GLIBC__) && !defined(__SANITIZE_ADDRESS__) && !defined(__SANITIZE_THREAD__)
// Allocates, fills and frees `bytes`; returns the free bytes the allocator holds after the free.
std::size_t held_after_freeing(std::size_t bytes) {
  char* const block = static_cast<char*>(std::malloc(bytes));
  if (block == nullptr) return 0;
  std::memset(block, 1, bytes);
  asm volatile("" : : "r"(block) : "memory");  // the block is used: the pair is not elided
  std::free(block);
  return mallinfo2().fordblks;
}
#endif

// Runs before any other call of keep_freed_memory() in the process (no other test makes one).
TEST(KeepFreedMemory, AFreedLargeBlockStaysWithTheProcess) {
#if !defined(__GLIBC__) || defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
  GTEST_SKIP() << "the policy is glibc's allocator's (a sanitizer replaces it)";
#else
  // The engine's pattern: a table freed at a rebuild, then one a little larger.
  constexpr std::size_t kMiB = std::size_t{1} << 20;
  // By default glibc maps such blocks on their own and unmaps them when they are freed (the
  // second is above the threshold that the first one's free raised).
  EXPECT_LT(held_after_freeing(8 * kMiB), 8 * kMiB);
  EXPECT_LT(held_after_freeing(9 * kMiB), 9 * kMiB);
  keep_freed_memory();
  // Now they come from the heap, which keeps them when they are freed: the next, larger one
  // is made mostly of the memory of the one before.
  EXPECT_GE(held_after_freeing(10 * kMiB), 10 * kMiB);
  EXPECT_GE(held_after_freeing(11 * kMiB), 11 * kMiB);
  EXPECT_EQ(mallinfo2().hblkhd, 0u) << "no block is mapped on its own";
#endif
}

}  // namespace
}  // namespace granlab
