#pragma once
// Velocity-Verlet time integration of spheres (translation and rotation; a sphere's inertia is
// isotropic, so ω̇ = M / I with no gyroscopic term). One step of size Δt is
//   kick(Δt/2) → drift(Δt) → [new forces] → kick(Δt/2),
// which, with the forces evaluated after the drift from the half-step velocities, is the
// leap-frog scheme of PFC / LAMMPS `fix nve/sphere` written with velocities at whole steps.

#include <cstddef>
#include <span>

#include "core/box.hpp"
#include "core/vec3.hpp"

namespace granlab::integration {

// v += (F + F_d) / m · h and ω += (M + M_d) / I · h for every particle (h = Δt/2) [SI].
void kick(std::span<Vec3> v, std::span<Vec3> w, std::span<const Vec3> force,
          std::span<const Vec3> damping_force, std::span<const Vec3> torque,
          std::span<const Vec3> damping_torque, std::span<const double> inv_mass,
          std::span<const double> inv_inertia, double h);

// x += v Δt, wrapped into the box on periodic axes.
void drift(std::span<Vec3> x, std::span<const Vec3> v, double dt, const Box& box);

}  // namespace granlab::integration
