// Measurement spheres: exact lens volumes against hand-worked cases and an independent
// quadrature, and void ratios of assemblies whose answer is known.
#include "measurements/measurement_sphere.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "core/error.hpp"

using granlab::Vec3;
using namespace granlab::measurements;

namespace {

constexpr double pi = std::numbers::pi;

// Intersection volume by Simpson's rule on the cross-section area along the line of centres:
// at abscissa z (sphere R at 0, sphere r at d) the common section is a disc of radius²
// min(R² − z², r² − (z − d)²). Each branch is quadratic in z, so Simpson's rule on each side of
// the crossing z* = (d² + R² − r²)/(2d) is exact — an independent check of the closed form.
double quadrature_volume(double R, double r, double d) {
  const double z0 = std::max(-R, d - r), z1 = std::min(R, d + r);
  if (z1 <= z0) return 0.0;
  const double zs = std::clamp((d * d + R * R - r * r) / (2.0 * d), z0, z1);
  const auto area = [&](double z) {
    const double a = std::min(R * R - z * z, r * r - (z - d) * (z - d));
    return a > 0.0 ? pi * a : 0.0;
  };
  const auto simpson = [&](double a, double b) {
    return (b - a) / 6.0 * (area(a) + 4.0 * area(0.5 * (a + b)) + area(b));
  };
  return simpson(z0, zs) + simpson(zs, z1);
}

// Simple cubic lattice of touching spheres (radius a, spacing 2a) filling [0, 2a·n].
void cubic_lattice(double a, int nx, int ny, int nz, double z_offset, double spacing,
                   std::vector<Vec3>& pos, std::vector<double>& rad) {
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < ny; ++j)
      for (int k = 0; k < nz; ++k) {
        pos.push_back({spacing * (i + 0.5), spacing * (j + 0.5), z_offset + spacing * (k + 0.5)});
        rad.push_back(a);
      }
}

}  // namespace

TEST(LensVolume, EqualSpheresAtHalfRadius) {
  // R = r = 1, d = 0.5: two caps of height h = 1 − d/2 = 0.75, each π h² (3 − h)/3
  // = π · 0.5625 · 2.25 / 3 = 0.421875 π; total 0.84375 π.
  EXPECT_NEAR(sphere_intersection_volume_m3(1.0, 1.0, 0.5), 0.84375 * pi, 1e-14);
}

TEST(LensVolume, UnequalSpheresHandWorked) {
  // R = 2, r = 1, d = 2: cap heights h_R = 0.25, h_r = 0.75;
  // π 0.0625 (6 − 0.25)/3 + π 0.5625 (3 − 0.75)/3 = 13π/24.
  EXPECT_NEAR(sphere_intersection_volume_m3(2.0, 1.0, 2.0), 13.0 * pi / 24.0, 1e-14);
  EXPECT_NEAR(sphere_intersection_volume_m3(1.0, 2.0, 2.0), 13.0 * pi / 24.0, 1e-14);  // symmetric
}

TEST(LensVolume, TangentApartAndContained) {
  EXPECT_EQ(sphere_intersection_volume_m3(1.0, 1.0, 2.0), 0.0);  // externally tangent
  EXPECT_EQ(sphere_intersection_volume_m3(1.0, 1.0, 3.0), 0.0);  // apart
  // Just inside tangency the lens is tiny: a = R + r − d = 1e-4; for R = r = 1 the formula is
  // π a² (d² + 4d)/(12 d) = π a² (d + 4)/12 → π a²/2: two caps of height a/2, each ≈ π (a/2)² R.
  EXPECT_NEAR(sphere_intersection_volume_m3(1.0, 1.0, 2.0 - 1e-4), pi * 1e-8 / 2.0, 1e-12);
  // Contained: the small sphere's whole volume, also when internally tangent and concentric.
  EXPECT_NEAR(sphere_intersection_volume_m3(2.0, 0.5, 1.0), pi / 6.0, 1e-15);
  EXPECT_NEAR(sphere_intersection_volume_m3(2.0, 0.5, 1.5), pi / 6.0, 1e-15);
  EXPECT_NEAR(sphere_intersection_volume_m3(0.5, 2.0, 0.0), pi / 6.0, 1e-15);
  EXPECT_NEAR(sphere_intersection_volume_m3(1.0, 1.0, 0.0), 4.0 * pi / 3.0, 1e-14);
  // Continuity at internal tangency: just outside d = R − r the lens equals the small volume.
  EXPECT_NEAR(sphere_intersection_volume_m3(2.0, 0.5, 1.5 + 1e-9), pi / 6.0, 1e-8);
}

TEST(LensVolume, ParticleCentredOnTheMeasurementSurface) {
  // d = R: V = (2/3)π r³ − π r⁴/(4R), i.e. half the particle minus the bulge of the curved cut;
  // it tends to exactly half as R/r grows.
  for (double R : {2.0, 10.0, 1000.0}) {
    const double r = 1.0;
    EXPECT_NEAR(sphere_intersection_volume_m3(R, r, R), 2.0 / 3.0 * pi - pi / (4.0 * R), 1e-12);
  }
  const double half = 2.0 / 3.0 * pi;
  EXPECT_NEAR(sphere_intersection_volume_m3(1e6, 1.0, 1e6) / half, 1.0, 1e-6);
}

TEST(LensVolume, AgreesWithQuadrature) {
  for (double R : {0.3e-3, 1.0e-3}) {
    for (double r : {0.08e-3, 0.13e-3, 0.5e-3}) {
      for (double f : {0.05, 0.3, 0.6, 0.95}) {
        const double d = std::abs(R - r) + f * (R + r - std::abs(R - r));
        const double exact = sphere_intersection_volume_m3(R, r, d);
        EXPECT_NEAR(exact, quadrature_volume(R, r, d), 1e-11 * exact) << R << " " << r << " " << d;
      }
    }
  }
}

TEST(SphereVoidRatio, WholeParticlesOnly) {
  // Three particles well inside, two far outside: V_solid = their volumes exactly.
  const std::vector<Vec3> pos{{0.1, 0.0, 0.0}, {-0.3, 0.2, 0.0}, {0.0, 0.0, 0.4},
                              {5.0, 0.0, 0.0}, {0.0, -3.0, 0.0}};
  const std::vector<double> rad{0.2, 0.1, 0.3, 1.0, 1.0};
  const SphereVoidRatio m = sphere_void_ratio({0.0, 0.0, 0.0}, 1.0, pos, rad);
  const double vs = 4.0 / 3.0 * pi * (0.008 + 0.001 + 0.027);
  EXPECT_NEAR(m.solid_volume_m3, vs, 1e-15);
  EXPECT_NEAR(m.sphere_volume_m3, 4.0 / 3.0 * pi, 1e-15);
  EXPECT_NEAR(m.void_ratio, (4.0 / 3.0 * pi - vs) / vs, 1e-12);  // = 1/0.036 − 1
}

TEST(SphereVoidRatio, CutParticleCountsItsLensOnly) {
  // One particle of r = 1 centred on the surface of a measurement sphere of R = 2.
  const std::vector<Vec3> pos{{0.0, 2.0, 0.0}};
  const std::vector<double> rad{1.0};
  const SphereVoidRatio m = sphere_void_ratio({0.0, 0.0, 0.0}, 2.0, pos, rad);
  EXPECT_NEAR(m.solid_volume_m3, 13.0 * pi / 24.0, 1e-14);
  // Empty sphere: void ratio infinite.
  EXPECT_TRUE(std::isinf(sphere_void_ratio({10.0, 0.0, 0.0}, 1.0, pos, rad).void_ratio));
  EXPECT_THROW(sphere_void_ratio({0.0, 0.0, 0.0}, 0.0, pos, rad), granlab::Error);
}

TEST(SphereVoidRatio, CubicLatticeGivesSixOverPiMinusOne) {
  // Simple cubic packing of touching spheres: solid fraction π/6, e = 6/π − 1 = 0.9099. A
  // sphere inside the lattice reproduces it up to shell effects of the crystal, which die out
  // as the sphere grows (the cut particles are counted exactly, by their lenses).
  std::vector<Vec3> pos;
  std::vector<double> rad;
  const double a = 1e-4;
  cubic_lattice(a, 16, 16, 16, 0.0, 2.0 * a, pos, rad);
  const double e_exact = 6.0 / pi - 1.0;
  const auto deviation = [&](const Vec3& c, double R_over_a) {
    return sphere_void_ratio(c, R_over_a * a, pos, rad).void_ratio / e_exact - 1.0;
  };
  for (const Vec3& c : {Vec3{16 * a, 16 * a, 16 * a}, Vec3{15 * a, 15.3 * a, 16.7 * a}}) {
    for (double R_over_a : {8.0, 10.0, 12.0, 14.0}) {
      EXPECT_LT(std::abs(deviation(c, R_over_a)), 0.025) << R_over_a;
    }
    EXPECT_LT(std::abs(deviation(c, 14.0)), 0.2 * std::abs(deviation(c, 4.0)));
  }
}

TEST(UniformityCheck, UniformLatticePassesAndLayeredFails) {
  const double a = 1e-4;
  std::vector<Vec3> pos;
  std::vector<double> rad;
  cubic_lattice(a, 10, 10, 20, 0.0, 2.0 * a, pos, rad);
  const WallBox box{{0.0, 0.0, 0.0}, {20 * a, 20 * a, 40 * a}};
  UniformityOptions opt;
  opt.sphere_count = 20;
  opt.particles_per_sphere = 100.0;
  const UniformityCheck u = uniformity_check(box, pos, rad, opt);
  ASSERT_EQ(u.centres.size(), 20u);
  ASSERT_EQ(u.void_ratios.size(), 20u);
  // R from 100 particles: (3/(4π) · 100 · (4/3)π a³ / (π/6))^(1/3) = a (600/π)^(1/3) = 5.76 a.
  EXPECT_NEAR(u.radius_m, a * std::cbrt(600.0 / pi), 1e-12 * a);
  EXPECT_FALSE(u.radius_capped);
  for (const Vec3& c : u.centres) {  // every sphere fully inside the box
    for (int k = 0; k < 3; ++k) {
      EXPECT_GE(c[k] - u.radius_m, box.lo[k] - 1e-15);
      EXPECT_LE(c[k] + u.radius_m, box.hi[k] + 1e-15);
    }
  }
  EXPECT_NEAR(u.mean_void_ratio, 6.0 / pi - 1.0, 0.05);
  EXPECT_TRUE(u.pass) << u.max_relative_deviation;

  // Dense bottom half (e = 0.91), loose top half (spacing 2.5a: e = 2.5³·6/(8π) − 1 = 2.73).
  std::vector<Vec3> pos2;
  std::vector<double> rad2;
  cubic_lattice(a, 10, 10, 10, 0.0, 2.0 * a, pos2, rad2);
  cubic_lattice(a, 8, 8, 8, 20 * a, 2.5 * a, pos2, rad2);
  const UniformityCheck v = uniformity_check(box, pos2, rad2, opt);
  EXPECT_FALSE(v.pass);
  EXPECT_GT(v.max_relative_deviation, 0.3);
}

TEST(UniformityCheck, SmallSampleShrinksTheSpheresSoTheyMeasureTwentyRegions) {
  // 800 particles per sphere in a sample of 2000: the paper's sphere would be half the box
  // (R = 10a in 20a × 20a), so the spheres of one lattice column would all sit on one centre and
  // measure the same region. The radius follows the sample instead: at most L_k/(n_k + 1) along
  // each axis of the n_x × n_y × n_z lattice (2 × 2 × 5 here), so neighbouring centres are at
  // least one radius apart.
  const double a = 1e-4;
  std::vector<Vec3> pos;
  std::vector<double> rad;
  cubic_lattice(a, 10, 10, 20, 0.0, 2.0 * a, pos, rad);
  const WallBox box{{0.0, 0.0, 0.0}, {20 * a, 20 * a, 40 * a}};
  const UniformityCheck u = uniformity_check(box, pos, rad, {});
  EXPECT_TRUE(u.radius_capped);
  EXPECT_NEAR(u.radius_m, 20 * a / 3.0, 1e-15);
  ASSERT_EQ(u.centres.size(), 20u);
  for (std::size_t i = 0; i < u.centres.size(); ++i)
    for (std::size_t j = i + 1; j < u.centres.size(); ++j)
      EXPECT_GE(norm(u.centres[i] - u.centres[j]), u.radius_m * (1 - 1e-12)) << i << " " << j;
  // The particles a sphere holds, from its volume and the box's solid fraction.
  const double phi = static_cast<double>(pos.size()) * (4.0 / 3.0) * pi * a * a * a / box.volume_m3();
  EXPECT_NEAR(u.particles_per_sphere,
              (4.0 / 3.0) * pi * std::pow(u.radius_m, 3) * phi / ((4.0 / 3.0) * pi * a * a * a),
              1e-9);
  EXPECT_LT(u.particles_per_sphere, 800.0);
  for (const Vec3& c : u.centres)  // every sphere fully inside the box
    for (int k = 0; k < 3; ++k) {
      EXPECT_GE(c[k] - u.radius_m, box.lo[k] - 1e-15);
      EXPECT_LE(c[k] + u.radius_m, box.hi[k] + 1e-15);
    }
}
