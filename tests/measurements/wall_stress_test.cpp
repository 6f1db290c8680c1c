// Boundary stresses and strains of a triaxial box, hand-worked.
#include "measurements/wall_stress.hpp"

#include <gtest/gtest.h>

#include "core/error.hpp"

using namespace granlab::measurements;

namespace {
// The paper's box (docs/lab.md, "Assembly"): 3.5 mm × 3.5 mm × 7.1 mm.
const WallBox kBox{{0.0, 0.0, 0.0}, {3.5e-3, 3.5e-3, 7.1e-3}};
}  // namespace

TEST(WallStress, TriaxialStateHandWorked) {
  // σ3 = 100 kPa on x walls (area 3.5 × 7.1 mm² → 2.485 N), σ2 = 100 kPa on y walls,
  // σ1 = 300 kPa on z walls (area 3.5 × 3.5 mm² → 3.675 N, here split unequally 3.5/3.85 N).
  WallForces f;
  f.x_lo = f.x_hi = 2.485;
  f.y_lo = f.y_hi = 2.485;
  f.z_lo = 3.5;
  f.z_hi = 3.85;
  const WallStress s = wall_stress(f, kBox);
  EXPECT_NEAR(s.sigma_1, 300e3, 1e-6);
  EXPECT_NEAR(s.sigma_2, 100e3, 1e-6);
  EXPECT_NEAR(s.sigma_3, 100e3, 1e-6);
  EXPECT_NEAR(s.q, 200e3, 1e-6);
  EXPECT_NEAR(s.p, 500e3 / 3.0, 1e-6);
  EXPECT_NEAR(s.sin_phi_m, 0.5, 1e-12);  // 200/400
  EXPECT_NEAR(s.phi_m_deg, 30.0, 1e-9);
}

TEST(WallStress, IsotropicStateHasNoFrictionMobilised) {
  WallForces f;
  f.x_lo = f.x_hi = f.y_lo = f.y_hi = 0.5 * 7.1e-3 * 3.5e-3 * 1e5 * 2.0;  // 100 kPa
  f.z_lo = f.z_hi = 3.5e-3 * 3.5e-3 * 1e5;
  const WallStress s = wall_stress(f, kBox);
  EXPECT_NEAR(s.q, 0.0, 1e-6);
  EXPECT_NEAR(s.p, 1e5, 1e-6);
  EXPECT_NEAR(s.phi_m_deg, 0.0, 1e-9);
  EXPECT_EQ(wall_stress(WallForces{}, kBox).phi_m_deg, 0.0);  // unloaded: defined as 0
}

TEST(WallStrain, CompressionPositiveAndExactVolume) {
  // z: 7.1 → 6.39 mm (10 % shortening); x: 3.5 → 3.6 mm (bulging); y unchanged.
  const WallBox now{{-0.05e-3, 0.0, 0.71e-3}, {3.55e-3, 3.5e-3, 7.1e-3}};
  const WallStrain e = wall_strain(kBox, now);
  EXPECT_NEAR(e.eps_1, 0.1, 1e-12);
  EXPECT_NEAR(e.eps_2, 0.0, 1e-12);
  EXPECT_NEAR(e.eps_3, -0.1 / 3.5, 1e-12);
  // 1 − V/V0 = 1 − (3.6 · 6.39)/(3.5 · 7.1) = 1 − 23.004/24.85 = 0.0742857
  EXPECT_NEAR(e.eps_v, 1.0 - 23.004 / 24.85, 1e-12);
  EXPECT_NEAR(e.eps_v_sum, 0.1 - 0.1 / 3.5, 1e-12);
  // The two differ at second order: ε_v = Σε − (ε1ε3 + ...) + ε1ε2ε3.
  EXPECT_NEAR(e.eps_v - e.eps_v_sum, -(e.eps_1 * e.eps_3), 1e-12);
  EXPECT_THROW(wall_strain(kBox, WallBox{{0, 0, 0}, {1e-3, 0.0, 1e-3}}), granlab::Error);
}
