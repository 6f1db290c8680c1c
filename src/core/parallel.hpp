#pragma once
// When a loop is worth an OpenMP parallel region. Below this many items a region costs more
// than it saves (and on a shared, oversubscribed machine every barrier may wait a scheduler
// time slice), so small loops run on one thread. Results never depend on it: every parallel
// loop in granlab is thread-count independent.

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <cstring>
#if defined(__SSE2__)
#include <immintrin.h>
#endif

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

// Stores the 64 bytes at `from` into the 64-byte aligned line `to` past the caches (a
// non-temporal store: x86 MOVNTPD; elsewhere a plain copy). For a line that one core writes
// and another reads at every step: a plain store waits each time for the reader's copy to be
// invalidated (about 10 ns a line on the project's machines), a streamed one does not (about
// 1.5 ns; the reader then reads it from memory, about 2 ns a line in order). The reader must
// see a streaming_fence() of the writer's before it reads (streamed stores are not ordered
// with the others).
inline void store_line_streaming(void* to, const void* from) {
#if defined(__AVX512F__)
  _mm512_stream_pd(static_cast<double*>(to), _mm512_loadu_pd(static_cast<const double*>(from)));
#elif defined(__AVX__)
  for (int h = 0; h < 2; ++h)
    _mm256_stream_pd(static_cast<double*>(to) + 4 * h,
                     _mm256_loadu_pd(static_cast<const double*>(from) + 4 * h));
#elif defined(__SSE2__)
  for (int h = 0; h < 4; ++h)
    _mm_stream_pd(static_cast<double*>(to) + 2 * h,
                  _mm_loadu_pd(static_cast<const double*>(from) + 2 * h));
#else
  std::memcpy(to, from, 64);
#endif
}
// Orders this thread's streamed stores before its later stores (a release that another thread
// acquires then sees them).
inline void streaming_fence() {
#if defined(__SSE2__)
  _mm_sfence();
#else
  std::atomic_thread_fence(std::memory_order_seq_cst);
#endif
}

}  // namespace granlab
