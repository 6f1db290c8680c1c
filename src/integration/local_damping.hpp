#pragma once
// PFC-style local (non-viscous) damping (docs/engine.md, "Local damping"): per particle and per
// Cartesian component, F_d = −α |F| sign(v) and M_d = −α |M| sign(ω), with F, M the unbalanced
// force and moment and sign(0) = 0.

#include <cmath>

#include "core/vec3.hpp"

namespace granlab::integration {

// Damping force of one particle for unbalanced force f and velocity v [N]: per component
// (−α|f|)·sign(v). For v ≠ 0 that is α|f| with the sign of −v (the same bits: α ≥ 0, and
// (−x)·(±1) is ∓x exactly), a bit operation; sign(v) by comparisons would be a branch on the
// sign of a velocity, a coin toss the branch predictor loses half the time (it was a fifth of
// the lab's force pass). v = 0 (or NaN) keeps the product of the definition, (−α|f|)·0.
inline double local_damping_one(double f, double v, double alpha) {
  const double a = alpha * std::abs(f);
  return v > 0.0 || v < 0.0 ? std::copysign(a, -v) : -a * 0.0;
}
inline Vec3 local_damping(const Vec3& f, const Vec3& v, double alpha) {
  return {local_damping_one(f.x, v.x, alpha), local_damping_one(f.y, v.y, alpha),
          local_damping_one(f.z, v.z, alpha)};
}

}  // namespace granlab::integration
