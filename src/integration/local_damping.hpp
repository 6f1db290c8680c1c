#pragma once
// PFC-style local (non-viscous) damping (docs/engine.md, "Local damping"): per particle and per
// Cartesian component, F_d = −α |F| sign(v) and M_d = −α |M| sign(ω), with F, M the unbalanced
// force and moment and sign(0) = 0.

#include <cmath>

#include "core/lanes.hpp"
#include "core/vec3.hpp"

namespace granlab::integration {

// Damping force of one particle for unbalanced force f and velocity v [N]: per component
// (−α|f|)·sign(v). For v ≠ 0 that is α|f| with the sign of −v (the same bits: α ≥ 0, and
// (−x)·(±1) is ∓x exactly), a bit operation; sign(v) by comparisons would be a branch on the
// sign of a velocity, a coin toss the branch predictor loses half the time (it was a fifth of
// the lab's force pass). v = 0 (or NaN) keeps the product of the definition, (−α|f|)·0.
// Written on a lane type (core/lanes.hpp): S = double for one particle, Pack<W> for W at once.
template <class S>
inline S local_damping_one(const S& f, const S& v, double alpha) {
  const S a = S(alpha) * lane_abs(f);
  return select(v > S(0.0) || v < S(0.0), lane_copysign(a, -v), -a * S(0.0));
}
template <class V>
inline V local_damping(const V& f, const V& v, double alpha) {
  return {local_damping_one(f.x, v.x, alpha), local_damping_one(f.y, v.y, alpha),
          local_damping_one(f.z, v.z, alpha)};
}

}  // namespace granlab::integration
