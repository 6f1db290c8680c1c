#pragma once
// One measurement of the sample in the engine (docs/measurements.md, "Sample state"): strains,
// stresses, void ratio, coordination, limit fractions, energies per unit volume, equilibrium
// indicators.
// Everything a history row of the lab holds.

#include <string>
#include <vector>

#include "engine/simulation.hpp"
#include "measurements/box.hpp"
#include "measurements/measured_contact.hpp"
#include "measurements/contact_statistics.hpp"
#include "measurements/coordination.hpp"
#include "measurements/wall_stress.hpp"

namespace granlab::lab {

// What shearing is measured against (docs/measurements.md, "The start of shearing": strains
// relative to the start of shearing; energies per unit volume of the sample then).
struct ShearReference {
  measurements::WallBox box;   // wall faces at the start of shearing
  double volume_m3 = 0.0;      // sample volume then
  double strain_rate = 0.0;    // imposed axial rate [1/s] (0 before shearing)
  double density = 0.0;        // particle density [kg/m³] (for the inertial number)
};

struct SampleState {
  std::int64_t step = 0;
  double time_s = 0.0;
  measurements::WallBox box;
  measurements::WallStrain strain;    // relative to the reference box
  measurements::WallStress stress;
  double void_ratio = 0.0;
  measurements::Coordination coordination;
  measurements::LimitFractions limits;
  // Energies per unit reference volume [J/m³] (from the ledger: cumulative since its start).
  double E_n = 0, E_s = 0, E_r = 0, E_t = 0, E_k = 0;
  double D_s = 0, D_r = 0, D_t = 0, D_damp = 0, D_visc = 0, W = 0;
  double balance_error = 0.0;
  double unbalanced_ratio = 0.0;      // mean unbalanced force / mean contact force
  double inertial_number = 0.0;       // NaN when no strain rate is imposed
  double servo_error = 0.0;           // max |σ − target|/target over servo walls (0: none)
};

measurements::WallBox wall_box(const engine::Simulation& sim);
// The six wall forces as the particles push on the walls (outward positive).
measurements::WallForces wall_forces(const engine::Simulation& sim);
// Max relative stress error over the servo-controlled walls (0 when none is servo-controlled).
double servo_error(const engine::Simulation& sim);
// Unbalanced-force ratio over all particles and contacts (sphere–sphere and sphere–wall).
double unbalanced_ratio(const engine::Simulation& sim);
// The ratio by which equilibrium is judged: mean unbalanced force / max(mean contact force,
// σ d̄²), σ [Pa] the stress scale of the stage (measurements::unbalanced_force_ratio).
double equilibrium_ratio(const engine::Simulation& sim, double stress_scale_Pa);
// How far the particles move per step, relative to their size: the mean over particles of
// (|v| + r |ω|) Δt / d̄ [-]. Zero only when nothing moves, whatever the forces.
double motion_per_step(const engine::Simulation& sim);
// The current sphere–sphere contacts as the measurements see them.
std::vector<measurements::MeasuredContact> contact_views(const engine::Simulation& sim);
// Mean particle diameter [m].
double mean_diameter(const engine::Simulation& sim);

SampleState measure(const engine::Simulation& sim, const ShearReference& ref);

}  // namespace granlab::lab
