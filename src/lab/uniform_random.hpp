#pragma once
// Portable random numbers for particle generation. std::uniform_real_distribution's output is
// implementation-defined (it differs between libstdc++, libc++ and MSVC), so granlab draws its
// uniform doubles directly from the bits of std::mt19937_64, whose sequence the C++ standard
// fixes exactly ([rand.eng.mers]): the same seed gives the same particles everywhere.

#include <cstdint>
#include <random>

namespace granlab::lab {

using Rng = std::mt19937_64;

// Uniform double in [0, 1): the top 53 bits of one 64-bit draw, times 2^-53 (every value is an
// exact multiple of 2^-53; 1 is never returned).
inline double uniform01(Rng& rng) {
  return static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

// Uniform double in [lo, hi).
inline double uniform(Rng& rng, double lo, double hi) { return lo + (hi - lo) * uniform01(rng); }

}  // namespace granlab::lab
