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
// engine's fused per-particle passes (engine/step.cpp) go through these two.
inline void kick_one(Vec3& v, Vec3& w, const Vec3& force, const Vec3& torque, double inv_mass,
                     double inv_inertia, double h) {
  v += force * (inv_mass * h);
  w += torque * (inv_inertia * h);
}

// One particle: x += v Δt, wrapped into the box on periodic axes (wrap: PeriodicWrap of the box).
inline void drift_one(Vec3& x, const Vec3& v, double dt, const PeriodicWrap& wrap) {
  x = wrap(x + v * dt);
}

}  // namespace granlab::integration
