// Shear-band detection (src/analysis/shear_band.hpp) on constructed packings with known bands.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "analysis/shear_band.hpp"

using namespace granlab;
using namespace granlab::analysis;

namespace {

constexpr double kD = 1e-4;  // particle diameter [m]

// A jittered cubic lattice of nx × ny × nz equal spheres (diameter 0.9 kD, spacing kD).
std::vector<Particle> lattice(int nx, int ny, int nz, unsigned seed) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> jitter(-0.04 * kD, 0.04 * kD);
  std::vector<Particle> p;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        Particle q;
        q.id = static_cast<long>(p.size());
        q.x = {(i + 0.5) * kD + jitter(gen), (j + 0.5) * kD + jitter(gen), (k + 0.5) * kD + jitter(gen)};
        q.radius_m = 0.45 * kD;
        p.push_back(q);
      }
  return p;
}

}  // namespace

TEST(DisplacementGradient, RecoversAnAffineField) {
  const auto p = lattice(5, 5, 5, 1);
  const double A[3][3] = {{0.01, 0.02, 0.0}, {-0.005, 0.0, 0.003}, {0.0, 0.04, -0.02}};
  std::vector<Vec3> x, u;
  for (const auto& q : p) {
    x.push_back(q.x);
    Vec3 d{1e-6, -2e-6, 3e-6};  // plus a rigid translation
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) d[i] += A[i][j] * q.x[j];
    u.push_back(d);
  }
  double G[3][3];
  ASSERT_TRUE(fit_displacement_gradient(x, u, G));
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) EXPECT_NEAR(G[i][j], A[i][j], 1e-12);
  // simple shear γ along x on z: ε_xz = γ/2, deviatoric ε_q = sqrt(2/3 · 2 (γ/2)²) = γ/√3
  const double S[3][3] = {{0, 0, 0.03}, {0, 0, 0}, {0, 0, 0}};
  EXPECT_NEAR(deviatoric_strain(S), 0.03 / std::sqrt(3.0), 1e-15);
  EXPECT_FALSE(fit_displacement_gradient({x[0], x[1], x[2]}, {u[0], u[1], u[2]}, G));
}

TEST(ShearBand, FindsTheSlipPlaneOfARigidlyDisplacedBlock) {
  // 16 × 8 × 28 lattice; the upper-left block — points above the plane through the centre at
  // 60° from +x in x–z — slides rigidly along the plane by 0.5 d.
  auto p = lattice(16, 8, 28, 7);
  const double angle = 60.0 * std::numbers::pi / 180.0;
  const Vec3 c{8 * kD, 4 * kD, 14 * kD};
  const Vec3 t{std::cos(angle), 0.0, std::sin(angle)};   // along the plane
  const Vec3 n{-std::sin(angle), 0.0, std::cos(angle)};  // normal, towards the upper left
  for (auto& q : p)
    if (dot(q.x - c, n) > 0.0) q.u = 0.5 * kD * t;
  const BandResult b = detect_shear_band(p);
  ASSERT_TRUE(b.valid);
  EXPECT_NEAR(b.inclination_deg, 60.0, 6.0);
  const Vec3 on{b.centre_x_m, c.y, b.centre_z_m};
  EXPECT_LT(std::abs(dot(on - c, n)), 0.5 * b.radius_m);  // the band line passes near the plane
  EXPECT_GT(b.localisation, 5.0);
  for (const auto& s : b.spheres)  // every band sphere is cut by the slip plane
    if (s.in_band) {
      EXPECT_LT(std::abs(dot(s.centre - c, n)), b.radius_m);
    }
  EXPECT_TRUE(std::isfinite(b.e_band));
  EXPECT_TRUE(std::isfinite(b.e_outside));
}

TEST(ShearBand, UniformDeformationIsNotLocalised) {
  auto p = lattice(12, 12, 24, 3);
  for (auto& q : p) q.u = {0.01 * q.x.x, 0.01 * q.x.y, -0.02 * q.x.z};  // homogeneous CTC-like
  const BandResult b = detect_shear_band(p);
  ASSERT_TRUE(b.valid);
  EXPECT_LT(b.localisation, 1.2);
  // void ratio of the lattice: cell kD³, solid (π/6)(0.9 kD)³ → e = 1/((π/6)·0.729) − 1
  const double e_exact = 1.0 / (std::numbers::pi / 6.0 * 0.729) - 1.0;
  EXPECT_NEAR(b.e_all, e_exact, 0.05 * e_exact);
}

TEST(ShearBand, TooSmallSampleIsInvalid) {
  EXPECT_FALSE(detect_shear_band(lattice(4, 4, 4, 1)).valid);
  EXPECT_FALSE(detect_shear_band({}).valid);
}
