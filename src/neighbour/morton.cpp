#include "neighbour/morton.hpp"

#include <algorithm>
#include <numeric>

#include "neighbour/cell_grid.hpp"

namespace granlab::neighbour {

namespace {

// Spread the low 21 bits of v so that there are two zero bits between consecutive bits.
std::uint64_t spread3(std::uint64_t v) {
  v &= 0x1fffffULL;
  v = (v | v << 32) & 0x1f00000000ffffULL;
  v = (v | v << 16) & 0x1f0000ff0000ffULL;
  v = (v | v << 8) & 0x100f00f00f00f00fULL;
  v = (v | v << 4) & 0x10c30c30c30c30c3ULL;
  v = (v | v << 2) & 0x1249249249249249ULL;
  return v;
}

}  // namespace

std::uint64_t morton_key(std::uint32_t cx, std::uint32_t cy, std::uint32_t cz) {
  return spread3(cx) | spread3(cy) << 1 | spread3(cz) << 2;
}

std::vector<std::uint32_t> morton_order(std::span<const Vec3> x, std::span<const std::uint64_t> tie,
                                        const Box& box, double cell) {
  const CellGrid grid(x, box, cell);
  const std::size_t n = x.size();
  std::vector<std::uint64_t> key(n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto c = grid.coords_of(x[i]);
    key[i] = morton_key(static_cast<std::uint32_t>(c[0]), static_cast<std::uint32_t>(c[1]),
                        static_cast<std::uint32_t>(c[2]));
  }
  std::vector<std::uint32_t> order(n);
  std::iota(order.begin(), order.end(), 0u);
  std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
    return key[a] != key[b] ? key[a] < key[b] : tie[a] < tie[b];
  });
  return order;
}

}  // namespace granlab::neighbour
