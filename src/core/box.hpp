#pragma once
// The simulation box: an axis-aligned cuboid [lo, hi) [m], each axis either periodic (minimum
// image, positions wrapped into [lo, hi)) or bounded by walls (lo/hi then follow the walls).

#include <array>
#include <cstdint>
#include <limits>

#include "core/lanes.hpp"
#include "core/vec3.hpp"

namespace granlab {

struct Box {
  Vec3 lo;                                      // lower corner [m]
  Vec3 hi;                                      // upper corner [m]
  std::array<bool, 3> periodic{false, false, false};  // per axis x, y, z
  std::uint8_t unused[5]{};  // padding made explicit (saved raw in checkpoints: no stray bytes)

  double length(int axis) const { return hi[axis] - lo[axis]; }  // [m]
  double volume() const { return length(0) * length(1) * length(2); }  // [m^3]

  // Minimum image of a separation d whose periodic components lie in (−L, L) (both points
  // wrapped into the box): the result has |d_a| ≤ L_a / 2 on every periodic axis a.
  Vec3 minimum_image(Vec3 d) const {
    for (int a = 0; a < 3; ++a) {
      if (!periodic[a]) continue;
      const double L = length(a);
      if (d[a] > 0.5 * L) {
        d[a] -= L;
      } else if (d[a] < -0.5 * L) {
        d[a] += L;
      }
    }
    return d;
  }

  // Wrap a coordinate that moved by less than one period back into [lo, hi) on a periodic axis.
  double wrap(int axis, double x) const {
    if (!periodic[axis]) return x;
    const double L = length(axis);
    if (x >= hi[axis]) {
      x -= L;
    } else if (x < lo[axis]) {
      x += L;
    }
    return x;
  }
};

// Box::minimum_image for many separations (force loops): the lengths and half-lengths hoisted
// and the choice made without branches — the same result, bit for bit (a non-periodic axis
// has half-length +∞, so nothing moves).
struct MinimumImage {
  Vec3 L, half;
  explicit MinimumImage(const Box& b) {
    for (int a = 0; a < 3; ++a) {
      L[a] = b.length(a);
      half[a] = b.periodic[a] ? 0.5 * b.length(a) : std::numeric_limits<double>::infinity();
    }
  }
  // One component; S is double or a pack of lanes (core/lanes.hpp: the same choice per lane).
  template <class S>
  static S one(const S& d, const S& L, const S& half) {
    return select(d > half, d - L, select(d < -half, d + L, d));
  }
  // V: Vec3, or W 3-vectors (VecPack<W>).
  template <class V>
  V operator()(const V& d) const {
    using S = ScalarOf<V>;
    return {one(d.x, S(L.x), S(half.x)), one(d.y, S(L.y), S(half.y)), one(d.z, S(L.z), S(half.z))};
  }
};

// Box::wrap for many positions (the drift): the bounds hoisted and the choice made without
// branches — the same result, bit for bit (a non-periodic axis has bounds ∓∞ and length 0, so
// nothing moves).
struct PeriodicWrap {
  Vec3 lo, hi, L;
  explicit PeriodicWrap(const Box& b) {
    constexpr double inf = std::numeric_limits<double>::infinity();
    for (int a = 0; a < 3; ++a) {
      lo[a] = b.periodic[a] ? b.lo[a] : -inf;
      hi[a] = b.periodic[a] ? b.hi[a] : inf;
      L[a] = b.periodic[a] ? b.length(a) : 0.0;
    }
  }
  template <class S>
  static S one(const S& x, const S& lo, const S& hi, const S& L) {
    return select(x >= hi, x - L, select(x < lo, x + L, x));
  }
  // V: Vec3, or W 3-vectors (VecPack<W>).
  template <class V>
  V operator()(const V& p) const {
    using S = ScalarOf<V>;
    return {one(p.x, S(lo.x), S(hi.x), S(L.x)), one(p.y, S(lo.y), S(hi.y), S(L.y)),
            one(p.z, S(lo.z), S(hi.z), S(L.z))};
  }
};

static_assert(sizeof(Box) == 2 * sizeof(Vec3) + 3 + 5, "Box has hidden padding");

}  // namespace granlab
