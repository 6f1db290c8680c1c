#include "core/parallel.hpp"
#include "neighbour/pair_search.hpp"

#include <algorithm>
#include <string>

#include "core/error.hpp"
#include "neighbour/cell_grid.hpp"

namespace granlab::neighbour {

namespace {

bool within(const Vec3& xa, double ra, const Vec3& xb, double rb, const Box& box, double skin) {
  const Vec3 d = box.minimum_image(xb - xa);
  const double reach = ra + rb + skin;  // centre distance below which the gap < skin
  return norm2(d) < reach * reach;
}

double max_radius(std::span<const double> r) {
  double m = 0.0;
  for (double v : r) m = std::max(m, v);
  return m;
}

void check_periods(const Box& box, double range) {
  for (int a = 0; a < 3; ++a) {
    if (box.periodic[a] && box.length(a) < 2.0 * range) {
      throw Error("periodic box axis " + std::to_string(a) + " has length " +
                  std::to_string(box.length(a)) + " m, below twice the search range " +
                  std::to_string(range) + " m (2 r_max + skin): enlarge the box");
    }
  }
}

}  // namespace

std::vector<Pair> find_pairs(std::span<const Vec3> x, std::span<const double> r, const Box& box,
                             double skin) {
  const std::size_t n = x.size();
  const double range = 2.0 * max_radius(r) + skin;  // largest centre distance of a pair
  check_periods(box, range);
  const CellGrid grid(x, box, range);

  // Fixed blocks of points (independent of the thread count), each with its own output.
  constexpr std::size_t block = 512;
  const std::size_t nblocks = (n + block - 1) / block;
  std::vector<std::vector<Pair>> out(nblocks);
#pragma omp parallel for schedule(dynamic, 1) if (n >= parallel_min_items())
  for (std::size_t blk = 0; blk < nblocks; ++blk) {
    std::vector<Pair>& local = out[blk];
    std::array<int, 27> cells{};
    std::vector<std::uint32_t> mine;
    const std::size_t end = std::min(n, (blk + 1) * block);
    for (std::size_t a = blk * block; a < end; ++a) {
      const auto c = grid.coords_of(x[a]);
      const int nc = grid.neighbour_cells(c[0], c[1], c[2], cells);
      mine.clear();
      for (int k = 0; k < nc; ++k) {
        for (std::uint32_t b : grid.members(cells[k])) {
          if (b > a && within(x[a], r[a], x[b], r[b], box, skin)) mine.push_back(b);
        }
      }
      std::sort(mine.begin(), mine.end());
      for (std::uint32_t b : mine) local.push_back({static_cast<std::uint32_t>(a), b});
    }
  }
  std::size_t total = 0;
  for (const auto& v : out) total += v.size();
  std::vector<Pair> pairs;
  pairs.reserve(total);
  for (const auto& v : out) pairs.insert(pairs.end(), v.begin(), v.end());
  return pairs;
}

std::vector<Pair> find_pairs_brute_force(std::span<const Vec3> x, std::span<const double> r,
                                         const Box& box, double skin) {
  check_periods(box, 2.0 * max_radius(r) + skin);
  std::vector<Pair> pairs;
  for (std::size_t a = 0; a < x.size(); ++a)
    for (std::size_t b = a + 1; b < x.size(); ++b)
      if (within(x[a], r[a], x[b], r[b], box, skin))
        pairs.push_back({static_cast<std::uint32_t>(a), static_cast<std::uint32_t>(b)});
  return pairs;
}

}  // namespace granlab::neighbour
