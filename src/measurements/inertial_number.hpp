#pragma once
// Inertial number (docs/measurements.md, "Inertial number"): I = ε̇ d̄ √(ρ/p) — the ratio of the
// time scale of particle rearrangement under confinement p to that of the imposed deformation.
// Quasi-static when I is well below 10⁻³ (the paper's loading: I ≈ 6 × 10⁻⁵).

namespace granlab::measurements {

// |strain_rate| [1/s] × mean diameter [m] × √(density [kg/m³] / mean stress [Pa]). Returns +∞
// when p <= 0 (no confinement: not quasi-static at any rate).
double inertial_number(double strain_rate_per_s, double mean_diameter_m, double density_kg_m3,
                       double mean_stress_Pa);

}  // namespace granlab::measurements
