#pragma once
// Boundary stresses and strains of the sample (docs/measurements.md, "Boundary stresses and
// strains"), from the six walls. Compression positive for stresses and strains (soil-mechanics
// convention). Axes (docs/measurements.md, "Conventions"):
// σ1 = σ_zz (axial, top/bottom walls), σ2 = σ_yy, σ3 = σ_xx — labelled by axis, not sorted.

#include "measurements/box.hpp"

namespace granlab::measurements {

// Normal force [N] the particles exert on each wall, along the wall's outward normal (a wall
// pushed outwards by the sample carries a positive force).
struct WallForces {
  double x_lo = 0.0, x_hi = 0.0;
  double y_lo = 0.0, y_hi = 0.0;
  double z_lo = 0.0, z_hi = 0.0;
};

struct WallStress {
  double sigma_1 = 0.0;    // σ_zz = ½ (F_z− + F_z+) / (L_x L_y) [Pa]
  double sigma_2 = 0.0;    // σ_yy = ½ (F_y− + F_y+) / (L_x L_z) [Pa]
  double sigma_3 = 0.0;    // σ_xx = ½ (F_x− + F_x+) / (L_y L_z) [Pa]
  double q = 0.0;          // deviator q = σ1 − σ3 [Pa]
  double p = 0.0;          // mean stress p = (σ1 + σ2 + σ3)/3 [Pa]
  double sin_phi_m = 0.0;  // (σ1 − σ3)/(σ1 + σ3); 0 if σ1 + σ3 <= 0
  double phi_m_deg = 0.0;  // mobilised friction angle asin(sin φ_m) [degrees]
};

// Stresses from the wall forces over the current wall areas (those of `box`, the current inner
// faces). Throws granlab::Error if a box side is not positive.
WallStress wall_stress(const WallForces& forces, const WallBox& box);

// Engineering strains relative to a reference box (docs/measurements.md, "The start of shearing"):
// ε_i = −ΔL_i / L_i0 = (L_i0 − L_i)/L_i0, compression positive.
struct WallStrain {
  double eps_1 = 0.0;      // axial, z
  double eps_2 = 0.0;      // y
  double eps_3 = 0.0;      // x
  double eps_v = 0.0;      // volumetric, exact: 1 − V/V0 (compression positive)
  double eps_v_sum = 0.0;  // ε1 + ε2 + ε3 (small-strain approximation; differs at 2nd order)
};
WallStrain wall_strain(const WallBox& reference, const WallBox& current);

}  // namespace granlab::measurements
