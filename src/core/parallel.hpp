#pragma once
// When a loop is worth an OpenMP parallel region. Below this many items a region costs more
// than it saves (and on a shared, oversubscribed machine every barrier may wait a scheduler
// time slice), so small loops run on one thread. Results never depend on it: every parallel
// loop in granlab is thread-count independent.

#include <cstddef>
#include <cstdint>

namespace granlab {

// The threshold [items]; a tuning knob (tests set 0 to force the parallel paths).
inline std::size_t& parallel_min_items() {
  static std::size_t items = 4096;
  return items;
}

// A hint to the processor that this thread is spinning on a value another thread will write
// (x86: PAUSE, which also frees the core's resources for a sibling thread); elsewhere nothing.
inline void spin_pause() {
#if defined(__x86_64__) || defined(__i386__)
  __builtin_ia32_pause();
#endif
}

// Starts taking the cache lines of [p, p + bytes) for writing (a prefetch for write: PREFETCHW
// where the CPU has it). Where another core has read those lines since they were last written
// here (the pair pass's records that other threads read, docs/engine.md "Threads"),
// each store would otherwise wait for its line to be invalidated there, one after the other;
// fetched ahead, many are under way at once. Changes no result.
inline void prefetch_for_write(const void* p, std::size_t bytes) {
  if (bytes == 0) return;
  const char* const a = static_cast<const char*>(p);
  constexpr std::size_t kLine = 64;  // bytes
  const std::size_t skew = reinterpret_cast<std::uintptr_t>(a) % kLine;
  for (std::size_t o = 0; o < bytes + skew; o += kLine) __builtin_prefetch(a - skew + o, 1);
}

}  // namespace granlab
