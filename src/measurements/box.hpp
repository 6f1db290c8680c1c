#pragma once
// The sample box: the inner faces of the six walls (docs/lab.md, "Assembly": six rigid planar
// walls, axis-aligned). Axis convention of the lab (docs/measurements.md, "Conventions"): z is
// axial (top/bottom walls, σ1, ε1), y is the intermediate direction (σ2, ε2; fixed in PSC), x the
// minor one (σ3, ε3).

#include "core/vec3.hpp"

namespace granlab::measurements {

struct WallBox {
  Vec3 lo;  // inner faces of the x−, y−, z− walls [m]
  Vec3 hi;  // inner faces of the x+, y+, z+ walls [m]
  double length_m(int axis) const { return hi[axis] - lo[axis]; }
  double volume_m3() const { return length_m(0) * length_m(1) * length_m(2); }
  // Distance [m] from p to the nearest of the six wall planes (negative if p is outside).
  double distance_to_walls_m(const Vec3& p) const;
};

inline double WallBox::distance_to_walls_m(const Vec3& p) const {
  double d = p.x - lo.x;
  for (int k = 0; k < 3; ++k) {
    const double a = p[k] - lo[k];
    const double b = hi[k] - p[k];
    d = a < d ? a : d;
    d = b < d ? b : d;
  }
  return d;
}

}  // namespace granlab::measurements
