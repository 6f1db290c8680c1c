#pragma once
// When a loop is worth an OpenMP parallel region. Below this many items a region costs more
// than it saves (and on a shared, oversubscribed machine every barrier may wait a scheduler
// time slice), so small loops run on one thread. Results never depend on it: every parallel
// loop in granlab is thread-count independent.

#include <cstddef>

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

}  // namespace granlab
