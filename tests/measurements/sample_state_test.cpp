// Void ratio, limit fractions, unbalanced-force ratio and inertial number, hand-worked.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "core/error.hpp"
#include "measurements/contact_statistics.hpp"
#include "measurements/inertial_number.hpp"
#include "measurements/void_ratio.hpp"

using granlab::Vec3;
using namespace granlab::measurements;

TEST(VoidRatio, SimpleCubicPacking) {
  // 4 × 4 × 4 touching spheres of r = 0.1 mm in a 0.8 mm cube: φ = π/6, e = 6/π − 1.
  const std::vector<double> r(64, 1e-4);
  const WallBox box{{0.0, 0.0, 0.0}, {8e-4, 8e-4, 8e-4}};
  EXPECT_NEAR(void_ratio(box, r), 6.0 / std::numbers::pi - 1.0, 1e-12);
  EXPECT_NEAR(solids_volume_m3(r), 64.0 * 4.0 / 3.0 * std::numbers::pi * 1e-12, 1e-24);
  EXPECT_THROW(void_ratio(1.0, 0.0), granlab::Error);
}

TEST(VoidRatio, OffTargetBeyondTheTolerance) {
  EXPECT_DOUBLE_EQ(kVoidRatioTolerance, 0.01);
  EXPECT_TRUE(void_ratio_off_target(0.672, 0.65));   // +0.022
  EXPECT_TRUE(void_ratio_off_target(0.635, 0.65));   // −0.015: either sign
  EXPECT_FALSE(void_ratio_off_target(0.655, 0.65));  // +0.005
  EXPECT_FALSE(void_ratio_off_target(0.65, 0.65));
  EXPECT_FALSE(void_ratio_off_target(std::nan(""), 0.65));  // unknown: nothing to report
  EXPECT_FALSE(void_ratio_off_target(0.7, std::nan("")));
}

TEST(LimitFractions, ThresholdIsStrictlyAbove099) {
  std::vector<MeasuredContact> c(4);
  const double s[4] = {1.0, 0.995, 0.99, 0.5};
  for (int k = 0; k < 4; ++k) {
    c[static_cast<std::size_t>(k)].sliding_ratio = s[k];
    c[static_cast<std::size_t>(k)].rolling_ratio = k == 3 ? 1.0 : 0.0;
  }
  const LimitFractions f = limit_fractions(c);
  EXPECT_DOUBLE_EQ(f.sliding, 0.5);   // 1.0 and 0.995; 0.99 is not above 0.99
  EXPECT_DOUBLE_EQ(f.rolling, 0.25);
  EXPECT_DOUBLE_EQ(f.twisting, 0.0);
  EXPECT_EQ(limit_fractions({}).sliding, 0.0);
}

TEST(UnbalancedForce, RatioOfMeans) {
  // |F_u| = 5 and 0 → mean 2.5 N; contact forces 10 and 20 N → mean 15 N; ratio 1/6.
  const std::vector<Vec3> fu{{3.0, 4.0, 0.0}, {0.0, 0.0, 0.0}};
  std::vector<MeasuredContact> c(2);
  c[0].force = {0.0, 0.0, 10.0};
  c[1].force = {12.0, 16.0, 0.0};
  EXPECT_DOUBLE_EQ(unbalanced_force_ratio(fu, c), 1.0 / 6.0);
  const std::vector<Vec3> fc{{0.0, 0.0, 10.0}, {12.0, 16.0, 0.0}};
  EXPECT_DOUBLE_EQ(unbalanced_force_ratio(fu, fc), 1.0 / 6.0);
  EXPECT_TRUE(std::isinf(unbalanced_force_ratio(fu, std::vector<Vec3>{})));
  EXPECT_EQ(unbalanced_force_ratio(std::vector<Vec3>{{0, 0, 0}}, std::vector<Vec3>{}), 0.0);
}

TEST(InertialNumber, PaperLoadingRate) {
  // docs/measurements.md, "Inertial number": 0.1 %/min = 1.6667e-5 /s, d̄ = 0.21 mm,
  // ρ = 2.655e13 kg/m³, p = 100 kPa:
  // I = 1.6667e-5 · 2.1e-4 · √(2.655e8) = 3.5e-9 · 16294.2 = 5.703e-5 (the paper's ≈ 6e-5).
  const double I = inertial_number(0.001 / 60.0, 0.21e-3, 2.655e13, 100e3);
  EXPECT_NEAR(I, 5.703e-5, 0.001e-5);
  EXPECT_DOUBLE_EQ(inertial_number(-0.001 / 60.0, 0.21e-3, 2.655e13, 100e3), I);  // |ε̇|
  EXPECT_TRUE(std::isinf(inertial_number(1.0, 1e-4, 2655.0, 0.0)));
  // I ∝ 1/√p: four times the pressure halves it.
  EXPECT_NEAR(inertial_number(0.001 / 60.0, 0.21e-3, 2.655e13, 400e3), I / 2.0, 1e-18);
}
