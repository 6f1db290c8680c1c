#include "lab/placement.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>
#include <sstream>
#include <string>

#include "core/error.hpp"
#include "core/format.hpp"
#include "core/interrupt.hpp"
#include "lab/uniform_random.hpp"

namespace granlab::lab {

namespace {


// A uniform cell grid over a box; each cell holds a singly linked list of sphere ids.
class CellGrid {
 public:
  CellGrid(const Vec3& lo, const Vec3& hi, double cell_m) : lo_(lo) {
    // Keep the grid to at most ~8 million cells: enlarge the cell if the box is huge.
    for (int k = 0; k < 3; ++k) {
      extent_[k] = std::max(hi[k] - lo[k], cell_m);
    }
    double cell = cell_m;
    while (true) {
      std::size_t total = 1;
      for (int k = 0; k < 3; ++k) {
        n_[k] = static_cast<long>(std::floor(extent_[k] / cell)) + 1;
        total *= static_cast<std::size_t>(n_[k]);
      }
      if (total <= (std::size_t{1} << 23)) break;
      cell *= 1.5;
    }
    cell_ = cell;
    head_.assign(static_cast<std::size_t>(n_[0] * n_[1] * n_[2]), -1);
  }

  double cell_m() const { return cell_; }

  long coord(const Vec3& p, int k) const {
    const long c = static_cast<long>(std::floor((p[k] - lo_[k]) / cell_));
    return std::clamp(c, 0L, n_[k] - 1);
  }

  void insert(int id, const Vec3& p) {
    const std::size_t c = index(coord(p, 0), coord(p, 1), coord(p, 2));
    if (next_.size() <= static_cast<std::size_t>(id)) next_.resize(static_cast<std::size_t>(id) + 1, -1);
    next_[static_cast<std::size_t>(id)] = head_[c];
    head_[c] = id;
  }

  // Calls f(id) for every sphere in the 27 cells around p; stops early when f returns true.
  template <class F>
  bool any_near(const Vec3& p, F&& f) const {
    const long cx = coord(p, 0), cy = coord(p, 1), cz = coord(p, 2);
    for (long x = std::max(cx - 1, 0L); x <= std::min(cx + 1, n_[0] - 1); ++x)
      for (long y = std::max(cy - 1, 0L); y <= std::min(cy + 1, n_[1] - 1); ++y)
        for (long z = std::max(cz - 1, 0L); z <= std::min(cz + 1, n_[2] - 1); ++z)
          for (int id = head_[index(x, y, z)]; id >= 0; id = next_[static_cast<std::size_t>(id)])
            if (f(id)) return true;
    return false;
  }

 private:
  std::size_t index(long x, long y, long z) const {
    return static_cast<std::size_t>((x * n_[1] + y) * n_[2] + z);
  }
  Vec3 lo_;
  double extent_[3] = {0.0, 0.0, 0.0};
  long n_[3] = {1, 1, 1};
  double cell_ = 1.0;
  std::vector<int> head_;
  std::vector<int> next_;
};

}  // namespace

std::vector<Vec3> place_spheres(std::span<const double> radii_m, const Region& region,
                                std::span<const Vec3> existing_positions,
                                std::span<const double> existing_radii_m,
                                const PlacementOptions& options) {
  if (existing_positions.size() != existing_radii_m.size()) {
    throw Error("placement: " + std::to_string(existing_positions.size()) +
                " existing positions but " + std::to_string(existing_radii_m.size()) +
                " existing radii (must be equal)");
  }
  for (int k = 0; k < 3; ++k) {
    if (!(region.hi[k] > region.lo[k])) {
      throw Error("placement: region hi[" + std::to_string(k) + "] = " + format_g(region.hi[k]) +
                  " m must exceed lo = " + format_g(region.lo[k]) + " m");
    }
  }
  const double min_extent = std::min({region.hi.x - region.lo.x, region.hi.y - region.lo.y,
                                      region.hi.z - region.lo.z});
  double r_new_max = 0.0;
  for (std::size_t k = 0; k < radii_m.size(); ++k) {
    const double r = radii_m[k];
    if (!(r > 0.0) || !std::isfinite(r)) {
      throw Error("placement: radius of sphere " + std::to_string(k) + " = " + format_g(r) +
                  " m, must be finite and > 0");
    }
    if (2.0 * r > min_extent) {
      throw Error("placement: sphere " + std::to_string(k) + " (diameter " + format_g(2.0 * r) +
                  " m) does not fit in the region (smallest side " + format_g(min_extent) + " m)");
    }
    r_new_max = std::max(r_new_max, r);
  }
  if (radii_m.empty()) return {};

  // Existing spheres that can touch a new sphere: centre within r_exist of the region.
  const auto near_region = [&](const Vec3& p, double r) {
    for (int k = 0; k < 3; ++k) {
      if (p[k] < region.lo[k] - r || p[k] > region.hi[k] + r) return false;
    }
    return true;
  };
  double r_exist_max = 0.0;
  std::vector<std::size_t> relevant;
  for (std::size_t k = 0; k < existing_positions.size(); ++k) {
    if (!(existing_radii_m[k] > 0.0)) {
      throw Error("placement: radius of existing sphere " + std::to_string(k) + " = " +
                  format_g(existing_radii_m[k]) + " m, must be > 0");
    }
    if (near_region(existing_positions[k], existing_radii_m[k])) {
      relevant.push_back(k);
      r_exist_max = std::max(r_exist_max, existing_radii_m[k]);
    }
  }

  // Cell size >= the largest possible contact distance (r_a + r_b), so overlapping pairs are
  // always in neighbouring cells.
  const double cell = std::max(2.0 * r_new_max, r_new_max + r_exist_max);
  const Vec3 margin{cell, cell, cell};
  CellGrid grid(region.lo - margin, region.hi + margin, cell);

  // Sphere table in the grid: existing relevant ones first, then new ones as placed.
  std::vector<Vec3> pos;
  std::vector<double> rad;
  pos.reserve(relevant.size() + radii_m.size());
  rad.reserve(relevant.size() + radii_m.size());
  for (std::size_t k : relevant) {
    grid.insert(static_cast<int>(pos.size()), existing_positions[k]);
    pos.push_back(existing_positions[k]);
    rad.push_back(existing_radii_m[k]);
  }

  std::vector<std::size_t> order(radii_m.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return radii_m[a] > radii_m[b]; });

  Rng rng(options.seed);
  std::vector<Vec3> result(radii_m.size());
  double placed_volume_m3 = 0.0;
  for (std::size_t n = 0; n < order.size(); ++n) {
    // SIGINT/SIGTERM during a long placement: stop (the run's last checkpoint stays the newest)
    if (n % 4096 == 0 && interrupt_signal() != 0)
      throw interrupted_error("while placing sphere " + std::to_string(n) + " of " +
                              std::to_string(order.size()) + " of a layer");
    const std::size_t k = order[n];
    const double r = radii_m[k];
    bool placed = false;
    for (std::size_t attempt = 0; attempt < options.max_attempts_per_sphere; ++attempt) {
      Vec3 c;
      for (int a = 0; a < 3; ++a) {
        c[a] = std::clamp(uniform(rng, region.lo[a] + r, region.hi[a] - r), region.lo[a] + r,
                          region.hi[a] - r);
      }
      const bool blocked = grid.any_near(c, [&](int id) {
        const double s = r + rad[static_cast<std::size_t>(id)];
        return norm2(c - pos[static_cast<std::size_t>(id)]) < s * s;
      });
      if (!blocked) {
        grid.insert(static_cast<int>(pos.size()), c);
        pos.push_back(c);
        rad.push_back(r);
        result[k] = c;
        placed_volume_m3 += 4.0 / 3.0 * std::numbers::pi * r * r * r;
        placed = true;
        break;
      }
    }
    if (!placed) {
      throw Error("placement: could not place sphere " + std::to_string(k) + " (radius " + format_g(r) +
                  " m, number " + std::to_string(n + 1) + " of " + std::to_string(radii_m.size()) +
                  " in placement order, largest first) after " + std::to_string(options.max_attempts_per_sphere) +
                  " attempts; the new spheres had reached solid fraction " +
                  format_g(placed_volume_m3 / region.volume_m3()) +
                  " of the region (random placement jams near 0.38): enlarge the region");
    }
  }
  return result;
}

}  // namespace granlab::lab
