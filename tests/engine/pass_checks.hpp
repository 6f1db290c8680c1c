#pragma once
// For the tests of the engine's pack paths against their one-contact paths (test_pair_pass.cpp,
// test_wall_pass.cpp): bit-for-bit comparisons (the same bits, not merely equal values: ±0
// and NaNs count), the spheres' random motion, and what a run of steps covered.

#include <bit>
#include <cstdint>
#include <cstring>
#include <algorithm>
#include <random>
#include <vector>

#include "contact/law.hpp"
#include "contact/state.hpp"
#include "core/vec3.hpp"
#include "engine/contact_table.hpp"

namespace granlab::engine::testing {

inline bool same_bits(double a, double b) {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}
inline bool same_bits(const Vec3& a, const Vec3& b) {
  return same_bits(a.x, b.x) && same_bits(a.y, b.y) && same_bits(a.z, b.z);
}
inline bool same_bits(const contact::ContactState& a, const contact::ContactState& b) {
  return same_bits(a.F_s, b.F_s) && same_bits(a.M_r, b.M_r) && same_bits(a.M_t, b.M_t) &&
         same_bits(a.n, b.n);
}
inline bool same_bits(const contact::Dissipation& a, const contact::Dissipation& b) {
  return same_bits(a.D_s, b.D_s) && same_bits(a.D_r, b.D_r) && same_bits(a.D_t, b.D_t) &&
         same_bits(a.D_visc, b.D_visc);
}
template <class T>
bool same_bytes(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

// Random motion of the spheres for a step of dt [s]: velocities and spins kicked at random,
// positions drifted, so that contacts open, close and slide (no wrap into a box).
inline void jiggle(std::vector<Vec3>& x, std::vector<Vec3>& v, std::vector<Vec3>& w,
                   std::mt19937_64& g, double dt) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (std::size_t q = 0; q < x.size(); ++q) {
    v[q] += Vec3{u(g), u(g), u(g)} * 2e-4;
    w[q] += Vec3{u(g), u(g), u(g)} * 4.0;
    x[q] += v[q] * dt;
  }
}

// What a run of steps covered, from the table's active and flags after each step: the most
// contacts touching at once, the contacts that formed, and the sliding ones (contact-steps).
struct Coverage {
  int touching_max = 0, opened = 0, sliding = 0;
  std::vector<std::uint8_t> was;
  void after_step(const std::vector<std::uint8_t>& active, const std::vector<std::uint8_t>& flags) {
    was.resize(active.size(), 0);
    int touching = 0;
    for (std::size_t k = 0; k < active.size(); ++k) {
      if (!active[k]) continue;
      ++touching;
      opened += was[k] ? 0 : 1;
      sliding += flags[k] & kSliding ? 1 : 0;
    }
    touching_max = std::max(touching_max, touching);
    was = active;
  }
};

}  // namespace granlab::engine::testing
