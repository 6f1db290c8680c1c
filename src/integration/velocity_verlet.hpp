#pragma once
// Velocity-Verlet time integration of spheres (translation and rotation; a sphere's inertia is
// isotropic, so ω̇ = M / I with no gyroscopic term). One step of size Δt is
//   kick(Δt/2) → drift(Δt) → [new forces] → kick(Δt/2),
// which, with the forces evaluated after the drift from the half-step velocities, is the
// leap-frog scheme of PFC / LAMMPS `fix nve/sphere` written with velocities at whole steps.

#include "core/box.hpp"
#include "core/vec3.hpp"

namespace granlab::integration {

// One particle: v += F / m · h and ω += M / I · h (F, M including any damping) [SI]. The
// engine's fused per-particle passes (engine/step.cpp) go through these two. Written on a lane
// type (core/lanes.hpp): V = Vec3 and S = double for one particle, or VecPack<W> and Pack<W>
// for W particles at once, each lane with the bits of one.
template <class V, class S>
inline void kick_one(V& v, V& w, const V& force, const V& torque, const S& inv_mass,
                     const S& inv_inertia, const S& h) {
  v += force * (inv_mass * h);
  w += torque * (inv_inertia * h);
}

// One particle: x += v Δt, wrapped into the box on periodic axes (wrap: PeriodicWrap of the box).
template <class V, class S>
inline void drift_one(V& x, const V& v, const S& dt, const PeriodicWrap& wrap) {
  x = wrap(x + v * dt);
}

}  // namespace granlab::integration
