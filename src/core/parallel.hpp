#pragma once
// When a loop is worth an OpenMP parallel region. Below this many items a region costs more
// than it saves (and on a shared, oversubscribed machine every barrier may wait a scheduler
// time slice), so small loops run on one thread. Results never depend on it: every parallel
// loop in granlab is thread-count independent.

#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>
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
// fetched ahead, many are under way at once. Changes no result. Always inlined, as every helper
// that only prefetches: GCC 12 finds such a helper without side effects and deletes the calls
// to it where it does not inline it, so that its prefetches are never issued (seen in the
// optimiser's dumps: the prefetches are there before inlining, gone after).
[[gnu::always_inline]] inline void prefetch_for_write(const void* p, std::size_t bytes) {
  if (bytes == 0) return;
  const char* const a = static_cast<const char*>(p);
  constexpr std::size_t kLine = 64;  // bytes
  const std::size_t skew = reinterpret_cast<std::uintptr_t>(a) % kLine;
  for (std::size_t o = 0; o < bytes + skew; o += kLine) __builtin_prefetch(a - skew + o, 1);
}

// Stores the eight values `v` into the 64-byte aligned line `to` past the caches (a
// non-temporal store: x86 MOVNTPD; elsewhere plain stores). The line is made from the values
// in registers: built in memory by narrower stores and then loaded whole, it would wait for
// those stores (a wide load is not forwarded from narrow stores). For a line that one core writes
// and another reads at every step: a plain store waits each time for the reader's copy to be
// invalidated (about 10 ns a line on the project's machines), a streamed one does not (about
// 1.5 ns; the reader then reads it from memory, about 2 ns a line in order). The reader must
// see a streaming_fence() of the writer's before it reads (streamed stores are not ordered
// with the others).
[[gnu::always_inline]] inline void store_line_streaming(double* to, const std::array<double, 8> v) {
#if defined(__AVX512F__)
  _mm512_stream_pd(to, _mm512_set_pd(v[7], v[6], v[5], v[4], v[3], v[2], v[1], v[0]));
#elif defined(__AVX__)
  _mm256_stream_pd(to, _mm256_set_pd(v[3], v[2], v[1], v[0]));
  _mm256_stream_pd(to + 4, _mm256_set_pd(v[7], v[6], v[5], v[4]));
#elif defined(__SSE2__)
  for (int h = 0; h < 4; ++h) _mm_stream_pd(to + 2 * h, _mm_set_pd(v[2 * h + 1], v[2 * h]));
#else
  for (int e = 0; e < 8; ++e) to[e] = v[e];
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
