#pragma once
// A uniform grid of cubic-ish cells over the particles (cell lists), built by counting sort.
// Cells are at least `min_cell` wide, so every pair closer than min_cell lies in the same or
// in adjacent cells (periodic axes wrap around).

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "core/box.hpp"
#include "core/vec3.hpp"

namespace granlab::neighbour {

class CellGrid {
 public:
  // Bin the points x into cells of width ≥ min_cell [m]. On periodic axes the grid spans the
  // box [lo, hi); on the others the points' bounding box. The total number of cells is capped
  // (cells are widened) at about 8 per point so that a sparse assembly does not allocate a
  // huge grid.
  CellGrid(std::span<const Vec3> x, const Box& box, double min_cell);

  std::array<int, 3> dims() const { return dims_; }
  int cell_of(const Vec3& p) const;                       // linear cell index of a point
  std::array<int, 3> coords_of(const Vec3& p) const;     // cell coordinates of a point
  int linear(int cx, int cy, int cz) const { return (cz * dims_[1] + cy) * dims_[0] + cx; }
  // The points of cell c (indices into x), in increasing index order.
  std::span<const std::uint32_t> members(int c) const {
    return {sorted_.data() + start_[c], sorted_.data() + start_[c + 1]};
  }
  // The distinct cells adjacent to (or equal to) cell (cx, cy, cz), at most 27, wrapping on
  // periodic axes, in increasing linear order. Returns how many were written to out.
  int neighbour_cells(int cx, int cy, int cz, std::array<int, 27>& out) const;

 private:
  std::array<int, 3> dims_{1, 1, 1};
  std::array<double, 3> origin_{0, 0, 0};   // [m]
  std::array<double, 3> inv_width_{0, 0, 0};  // [1/m]
  std::array<bool, 3> periodic_{false, false, false};
  std::vector<std::uint32_t> start_;   // CSR offsets, size cells + 1
  std::vector<std::uint32_t> sorted_;  // point indices grouped by cell
};

}  // namespace granlab::neighbour
