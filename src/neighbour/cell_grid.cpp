#include "neighbour/cell_grid.hpp"

#include <algorithm>
#include <cmath>

namespace granlab::neighbour {

CellGrid::CellGrid(std::span<const Vec3> x, const Box& box, double min_cell) {
  const std::size_t n = x.size();
  std::array<double, 3> extent{};
  for (int a = 0; a < 3; ++a) {
    periodic_[a] = box.periodic[a];
    if (periodic_[a]) {
      origin_[a] = box.lo[a];
      extent[a] = box.length(a);
    } else {
      double lo = 0.0, hi = 0.0;
      if (n > 0) {
        lo = hi = x[0][a];
        for (const Vec3& p : x) {
          lo = std::min(lo, p[a]);
          hi = std::max(hi, p[a]);
        }
      }
      origin_[a] = lo;
      extent[a] = hi - lo;
    }
  }
  // Widen the cells until the grid has at most ~8 cells per point (and at most 2^21 per axis).
  const double max_cells = 8.0 * static_cast<double>(n) + 27.0;
  double width = min_cell;
  for (;;) {
    double total = 1.0;
    for (int a = 0; a < 3; ++a) {
      dims_[a] = std::max(1, static_cast<int>(std::min(extent[a] / width, 2.0e6)));
      total *= dims_[a];
    }
    if (total <= max_cells) break;
    width *= 1.25;
  }
  for (int a = 0; a < 3; ++a) {
    // Non-periodic axes: cells exactly `width` wide, the last one open-ended (clamped).
    // Periodic axes: the period divided into dims cells, each ≥ width.
    const double w = periodic_[a] ? extent[a] / dims_[a] : width;
    inv_width_[a] = 1.0 / w;
  }
  const std::size_t cells = static_cast<std::size_t>(dims_[0]) * dims_[1] * dims_[2];
  start_.assign(cells + 1, 0);
  std::vector<std::uint32_t> cell_of_point(n);
  for (std::size_t i = 0; i < n; ++i) {
    cell_of_point[i] = static_cast<std::uint32_t>(cell_of(x[i]));
    ++start_[cell_of_point[i] + 1];
  }
  for (std::size_t c = 0; c < cells; ++c) start_[c + 1] += start_[c];
  sorted_.resize(n);
  std::vector<std::uint32_t> fill(start_.begin(), start_.end() - 1);
  for (std::size_t i = 0; i < n; ++i) sorted_[fill[cell_of_point[i]]++] = static_cast<std::uint32_t>(i);
}

std::array<int, 3> CellGrid::coords_of(const Vec3& p) const {
  std::array<int, 3> c{};
  for (int a = 0; a < 3; ++a) {
    const double s = (p[a] - origin_[a]) * inv_width_[a];
    c[a] = std::clamp(static_cast<int>(std::floor(s)), 0, dims_[a] - 1);
  }
  return c;
}

int CellGrid::cell_of(const Vec3& p) const {
  const auto c = coords_of(p);
  return linear(c[0], c[1], c[2]);
}

int CellGrid::neighbour_cells(int cx, int cy, int cz, std::array<int, 27>& out) const {
  std::array<std::array<int, 3>, 3> along{};  // the distinct neighbour coordinates per axis
  std::array<int, 3> count{};
  const std::array<int, 3> c{cx, cy, cz};
  for (int a = 0; a < 3; ++a) {
    for (int o = -1; o <= 1; ++o) {
      int k = c[a] + o;
      if (periodic_[a]) {
        k = (k + dims_[a]) % dims_[a];
      } else if (k < 0 || k >= dims_[a]) {
        continue;
      }
      bool seen = false;
      for (int m = 0; m < count[a]; ++m) seen = seen || along[a][m] == k;
      if (!seen) along[a][count[a]++] = k;
    }
  }
  int nout = 0;
  for (int iz = 0; iz < count[2]; ++iz)
    for (int iy = 0; iy < count[1]; ++iy)
      for (int ix = 0; ix < count[0]; ++ix) out[nout++] = linear(along[0][ix], along[1][iy], along[2][iz]);
  std::sort(out.begin(), out.begin() + nout);
  return nout;
}

}  // namespace granlab::neighbour
