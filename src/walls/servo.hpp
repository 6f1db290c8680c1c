#pragma once
// PFC-style servo control of a wall to a target normal stress (docs/engine.md, "Walls and servo").
//
// Over one step a wall moving at speed v changes its force by k v Δt, with k the summed
// normal stiffness of its contacts. Removing the fraction α_relax of the stress error
// (σ_measured − σ_target) per step, ΔF = α_relax A (σ_measured − σ_target), gives
//   v_out = G (σ_measured − σ_target),  G = α_relax A / (k Δt),
// where v_out is the speed away from the particles (outward: the wall retreats when the
// stress is too high). |v_out| is capped at max_speed; a wall without contacts (k = 0)
// approaches at the cap.

namespace granlab::walls {

// Outward speed [m/s] for measured and target stress [Pa], wall area [m²], contact stiffness
// k [N/m], time step [s], relaxation factor α_relax [-] and cap [m/s].
double servo_outward_speed(double stress_measured, double stress_target, double area,
                           double stiffness, double dt, double relaxation, double max_speed);

}  // namespace granlab::walls
