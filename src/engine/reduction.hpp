#pragma once
// Deterministic parallel sums: fixed blocks (independent of the thread count), each summed in
// index order, then the block sums in block order. Same bits at any number of threads.

#include "core/parallel.hpp"
#include <cstddef>
#include <vector>

namespace granlab::engine {

inline constexpr std::size_t kReductionBlock = 2048;
// Particles per block of the force phase (step.cpp): the unit its threads share and that of
// the ledger's damping sums; small enough to balance two threads.
inline constexpr std::size_t kParticleBlock = 256;

// Σ_{i<n} term(i) for a T with a default constructor (zero) and +=.
template <class T, class F>
T block_sum(std::size_t n, F&& term) {
  const std::size_t nb = (n + kReductionBlock - 1) / kReductionBlock;
  std::vector<T> part(nb);
#pragma omp parallel for schedule(static) if (n >= parallel_min_items())
  for (std::size_t b = 0; b < nb; ++b) {
    T s{};
    const std::size_t end = (b + 1) * kReductionBlock < n ? (b + 1) * kReductionBlock : n;
    for (std::size_t i = b * kReductionBlock; i < end; ++i) s += term(i);
    part[b] = s;
  }
  T total{};
  for (const T& s : part) total += s;
  return total;
}

}  // namespace granlab::engine
