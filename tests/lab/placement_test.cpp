// Random non-overlapping placement: checked by brute force.
#include "lab/placement.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "lab/psd.hpp"

using granlab::Vec3;
using namespace granlab::lab;

namespace {

void expect_valid(const std::vector<Vec3>& p, const std::vector<double>& r, const Region& reg,
                  const std::vector<Vec3>& ep = {}, const std::vector<double>& er = {}) {
  ASSERT_EQ(p.size(), r.size());
  for (std::size_t k = 0; k < p.size(); ++k) {
    for (int a = 0; a < 3; ++a) {
      ASSERT_GE(p[k][a] - r[k], reg.lo[a]) << k;
      ASSERT_LE(p[k][a] + r[k], reg.hi[a]) << k;
    }
    for (std::size_t m = k + 1; m < p.size(); ++m) {
      ASSERT_GE(granlab::norm(p[k] - p[m]), r[k] + r[m]) << k << " " << m;
    }
    for (std::size_t m = 0; m < ep.size(); ++m) {
      ASSERT_GE(granlab::norm(p[k] - ep[m]), r[k] + er[m]) << k << " existing " << m;
    }
  }
}

std::vector<double> radii_of(const std::vector<double>& diameters) {
  std::vector<double> r;
  for (double d : diameters) r.push_back(0.5 * d);
  return r;
}

double volume(const std::vector<double>& r) {
  double v = 0.0;
  for (double x : r) v += 4.0 / 3.0 * std::numbers::pi * x * x * x;
  return v;
}

}  // namespace

TEST(Placement, TwoThousandSpheresAtSolidFraction035) {
  // One UCM layer: 2000 spheres of the default PSD in the paper's 3.5 × 3.5 mm cross-section,
  // the region's height chosen for solid fraction 0.35.
  const std::vector<double> r = radii_of(generate_diameters(Psd{}, 2000, 1));
  const double h = volume(r) / 0.35 / (3.5e-3 * 3.5e-3);
  const Region reg{{0.0, 0.0, 0.0}, {3.5e-3, 3.5e-3, h}};
  const auto t0 = std::chrono::steady_clock::now();
  const std::vector<Vec3> p = place_spheres(r, reg, {}, {}, {.seed = 3});
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_LT(seconds, 2.0);
  expect_valid(p, r, reg);
}

TEST(Placement, AvoidsExistingSpheresReachingIntoTheRegion) {
  // A dense existing layer just below the region, its top spheres poking 0.1 mm into it.
  std::vector<Vec3> ep;
  std::vector<double> er;
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 10; ++j) {
      ep.push_back({(i + 0.5) * 0.35e-3, (j + 0.5) * 0.35e-3, 1.0e-3 - 0.1e-3 + 0.05e-3 * ((i + j) % 3)});
      er.push_back(0.17e-3);
    }
  ep.push_back({10.0, 10.0, 10.0});  // far away: ignored
  er.push_back(1.0);
  const Region reg{{0.0, 0.0, 1.0e-3}, {3.5e-3, 3.5e-3, 2.0e-3}};
  const std::vector<double> r = radii_of(generate_diameters(Psd{}, 700, 4));
  const std::vector<Vec3> p = place_spheres(r, reg, ep, er, {.seed = 9});
  expect_valid(p, r, reg, ep, er);
}

TEST(Placement, ReproducibleFromSeed) {
  const std::vector<double> r(200, 0.1);
  const Region reg{{0.0, 0.0, 0.0}, {3.0, 3.0, 3.0}};
  const auto a = place_spheres(r, reg, {}, {}, {.seed = 5});
  const auto b = place_spheres(r, reg, {}, {}, {.seed = 5});
  const auto c = place_spheres(r, reg, {}, {}, {.seed = 6});
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
}

TEST(Placement, ErrorWhenImpossible) {
  // 100 spheres of r = 1 (volume 419) cannot fit in a 4 × 4 × 4 box (volume 64).
  const std::vector<double> r(100, 1.0);
  const Region reg{{0.0, 0.0, 0.0}, {4.0, 4.0, 4.0}};
  std::string msg;
  try {
    place_spheres(r, reg, {}, {}, {.seed = 1, .max_attempts_per_sphere = 2000});
  } catch (const granlab::Error& e) {
    msg = e.what();
  }
  EXPECT_NE(msg.find("could not place sphere"), std::string::npos) << msg;
  EXPECT_NE(msg.find("solid fraction"), std::string::npos) << msg;
  // A sphere wider than the region, a non-positive radius, mismatched existing spans.
  EXPECT_THROW(place_spheres(std::vector<double>{2.5}, reg, {}, {}), granlab::Error);
  EXPECT_THROW(place_spheres(std::vector<double>{0.0}, reg, {}, {}), granlab::Error);
  EXPECT_THROW(place_spheres(std::vector<double>{0.5}, reg, std::vector<Vec3>{{1, 1, 1}}, {}),
               granlab::Error);
}

TEST(Placement, ExactFitOfOneSphere) {
  // A sphere of diameter equal to the cube side has exactly one admissible centre.
  const Region reg{{0.0, 0.0, 0.0}, {2.0, 2.0, 2.0}};
  const auto p = place_spheres(std::vector<double>{1.0}, reg, {}, {});
  EXPECT_EQ(p[0], (Vec3{1.0, 1.0, 1.0}));
}
