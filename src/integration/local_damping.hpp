#pragma once
// PFC-style local (non-viscous) damping (docs/engine.md, "Local damping"): per particle and per
// Cartesian component, F_d = −α |F| sign(v) and M_d = −α |M| sign(ω), with F, M the unbalanced
// force and moment and sign(0) = 0.

#include <cmath>

#include "core/vec3.hpp"

namespace granlab::integration {

// Damping force of one particle for unbalanced force f and velocity v [N].
inline Vec3 local_damping(const Vec3& f, const Vec3& v, double alpha) {
  Vec3 d;
  for (int k = 0; k < 3; ++k) {
    const double s = v[k] > 0.0 ? 1.0 : (v[k] < 0.0 ? -1.0 : 0.0);
    d[k] = -alpha * std::abs(f[k]) * s;
  }
  return d;
}

}  // namespace granlab::integration
