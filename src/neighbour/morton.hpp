#pragma once
// Spatial ordering of points along a Morton (Z-order) curve of cells, so that particles close
// in space are close in memory (cache-friendly neighbour and contact loops).

#include <cstdint>
#include <span>
#include <vector>

#include "core/box.hpp"
#include "core/vec3.hpp"

namespace granlab::neighbour {

// Interleave the low 21 bits of three cell coordinates (x lowest) into a 63-bit Morton key.
std::uint64_t morton_key(std::uint32_t cx, std::uint32_t cy, std::uint32_t cz);

// The permutation that sorts the points by (Morton key of their cell of width cell [m], tie)
// where tie[i] breaks equal keys (pass the stable particle ids for an order that does not
// depend on the current order). order[k] = index of the point that goes to position k.
std::vector<std::uint32_t> morton_order(std::span<const Vec3> x, std::span<const std::uint64_t> tie,
                                        const Box& box, double cell);

}  // namespace granlab::neighbour
