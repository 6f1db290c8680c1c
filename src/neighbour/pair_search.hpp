#pragma once
// Verlet pair search: every pair of spheres whose surface gap is below the skin, found with
// cell lists (cell_grid.hpp), periodic images by minimum image (core/box.hpp).

#include <cstdint>
#include <span>
#include <vector>

#include "core/box.hpp"
#include "core/vec3.hpp"

namespace granlab::neighbour {

// A candidate pair of point indices, a < b.
struct Pair {
  std::uint32_t a = 0;
  std::uint32_t b = 0;
  friend bool operator==(const Pair&, const Pair&) = default;
};

// All pairs (a < b) with |min_image(x_b − x_a)| − r_a − r_b < skin [m], sorted by (a, b).
// Deterministic and independent of the thread count (OpenMP over blocks of points).
// Throws granlab::Error when a periodic axis is shorter than twice the search range
// (2 r_max + skin), where the minimum image would not be unique.
std::vector<Pair> find_pairs(std::span<const Vec3> x, std::span<const double> r, const Box& box,
                             double skin);

// The same by checking all N(N−1)/2 pairs (the reference for tests).
std::vector<Pair> find_pairs_brute_force(std::span<const Vec3> x, std::span<const double> r,
                                         const Box& box, double skin);

}  // namespace granlab::neighbour
