#include "cli/core_latency.hpp"

#include <omp.h>

#include <atomic>
#include <cstdint>

namespace granlab::cli {

std::optional<double> cross_thread_transfer_ns(int round_trips) {
  if (round_trips < 1 || omp_get_max_threads() < 2) return std::nullopt;
  // One counter on its own line: thread 0 writes odd values, thread 1 answers with the next
  // even one; each write is read by the other core, so a round trip is two transfers.
  struct alignas(64) Line {
    std::atomic<std::int64_t> value{0};
    std::atomic<bool> give_up{false};
  };
  Line line;
  constexpr double kLimit_s = 0.5;  // a thread that waits longer than this gives up
  double elapsed = -1.0;
  int team = 0;
#pragma omp parallel num_threads(2)
  {
    const int me = omp_get_thread_num();
    if (me == 0) team = omp_get_num_threads();
    const double start = omp_get_wtime();
    bool ok = true;
    // Waits until the counter holds `want` (or the other side gave up, or the time ran out).
    auto wait_for = [&](std::int64_t want) {
      for (std::uint32_t spin = 1;; ++spin) {
        if (line.value.load(std::memory_order_acquire) == want) return true;
        if ((spin & 0xFFFu) == 0 &&
            (line.give_up.load(std::memory_order_relaxed) || omp_get_wtime() - start > kLimit_s)) {
          line.give_up.store(true, std::memory_order_relaxed);
          return false;
        }
      }
    };
    if (omp_get_num_threads() == 2) {
      for (std::int64_t r = 0; r < round_trips && ok; ++r) {
        if (me == 0) {
          line.value.store(2 * r + 1, std::memory_order_release);
          ok = wait_for(2 * r + 2);
        } else {
          ok = wait_for(2 * r + 1);
          if (ok) line.value.store(2 * r + 2, std::memory_order_release);
        }
      }
      if (me == 0 && ok) elapsed = omp_get_wtime() - start;
    }
  }
  if (team != 2 || elapsed < 0.0 || line.give_up.load()) return std::nullopt;
  return elapsed / (2.0 * round_trips) * 1e9;
}

}  // namespace granlab::cli
