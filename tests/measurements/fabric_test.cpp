// Contact-normal rose diagrams of known orientation sets.
#include "measurements/fabric.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <numeric>
#include <random>
#include <vector>

using granlab::Vec3;
using namespace granlab::measurements;

namespace {

const WallBox kBox{{0.0, 0.0, 0.0}, {1.0, 1.0, 1.0}};

MeasuredContact with_normal(const Vec3& n, double sliding = 0.0) {
  MeasuredContact c;
  c.point = {0.5, 0.5, 0.5};
  c.normal = n;
  c.sliding_ratio = sliding;
  return c;
}

double sum(const std::array<double, kFabricBins>& h) {
  return std::accumulate(h.begin(), h.end(), 0.0);
}

}  // namespace

TEST(Fabric, Bins) {
  EXPECT_EQ(fabric_bin(0.0), 0u);
  EXPECT_EQ(fabric_bin(4.999), 0u);
  EXPECT_EQ(fabric_bin(5.0), 1u);
  EXPECT_EQ(fabric_bin(180.0), 36u);
  EXPECT_EQ(fabric_bin(359.9), 71u);
  EXPECT_EQ(fabric_bin(360.0), 0u);
  EXPECT_EQ(fabric_bin(-1.0), 71u);
  EXPECT_EQ(fabric_bin(-1e-300), 0u);  // wraps to 360 − tiny = 360 in doubles → bin 0
}

TEST(Fabric, AllNormalsAlongXGiveTwoBinsOfHalf) {
  const std::vector<MeasuredContact> c(10, with_normal({1.0, 0.0, 0.0}));
  const Fabric f = contact_fabric(c, kBox, {});
  for (const Rose* r : {&f.xz, &f.xy}) {
    EXPECT_EQ(r->contacts, 10u);
    EXPECT_DOUBLE_EQ(r->all[0], 0.5);    // 0°: n
    EXPECT_DOUBLE_EQ(r->all[36], 0.5);   // 180°: −n
    EXPECT_DOUBLE_EQ(sum(r->all), 1.0);
    EXPECT_DOUBLE_EQ(sum(r->sliding), 0.0);
  }
}

TEST(Fabric, VerticalNormalsAreOutOfTheXYPlane) {
  const std::vector<MeasuredContact> c(4, with_normal({0.0, 0.0, -1.0}));
  const Fabric f = contact_fabric(c, kBox, {});
  EXPECT_DOUBLE_EQ(f.xz.all[18], 0.5);  // 90°
  EXPECT_DOUBLE_EQ(f.xz.all[54], 0.5);  // 270°
  EXPECT_EQ(f.xy.contacts, 0u);         // projection on x–y is zero: not counted there
  EXPECT_DOUBLE_EQ(sum(f.xy.all), 0.0);
}

TEST(Fabric, MixedSetWithSlidingSubsetAndWallExclusion) {
  const double t = 47.0 * std::numbers::pi / 180.0;
  std::vector<MeasuredContact> c(3, with_normal({1.0, 0.0, 0.0}));
  c.push_back(with_normal({std::cos(t), 0.0, std::sin(t)}, 1.0));  // at the sliding limit
  MeasuredContact near_wall = with_normal({0.0, 0.0, 1.0});
  near_wall.point = {0.5, 0.5, 0.99};  // 0.01 from the top wall
  c.push_back(near_wall);
  FabricOptions opt;
  opt.wall_exclusion_m = 0.05;
  const Fabric f = contact_fabric(c, kBox, opt);
  EXPECT_EQ(f.excluded_near_wall, 1u);
  EXPECT_EQ(f.xz.contacts, 4u);
  // 4 counted contacts, 8 counts of 1/8: x-normals → bins 0 and 36 (3/8 each); the 47° normal
  // → bins 9 (45–50°) and 45 (225–230°), 1/8 each, also in the sliding rose.
  EXPECT_DOUBLE_EQ(f.xz.all[0], 3.0 / 8.0);
  EXPECT_DOUBLE_EQ(f.xz.all[36], 3.0 / 8.0);
  EXPECT_DOUBLE_EQ(f.xz.all[9], 1.0 / 8.0);
  EXPECT_DOUBLE_EQ(f.xz.all[45], 1.0 / 8.0);
  EXPECT_DOUBLE_EQ(f.xz.sliding[9], 1.0 / 8.0);
  EXPECT_DOUBLE_EQ(f.xz.sliding[45], 1.0 / 8.0);
  EXPECT_DOUBLE_EQ(sum(f.xz.sliding), 0.25);  // share of sliding contacts
  EXPECT_DOUBLE_EQ(f.xz.sliding[18], 0.0);    // the excluded vertical contact is nowhere
  EXPECT_DOUBLE_EQ(f.xz.all[18], 0.0);
  // In x–y the 47° normal projects on +x: bins 0 and 36 hold all four contacts.
  EXPECT_DOUBLE_EQ(f.xy.all[0], 0.5);
}

TEST(Fabric, IsotropicNormalsGiveAFlatRose) {
  // Uniform directions on the sphere: by symmetry about every axis the projected angle is
  // uniform on any coordinate plane, so each 5° bin holds 1/72 (± sampling noise).
  std::mt19937_64 rng(11);
  std::normal_distribution<double> gauss;  // distribution only shapes the test input
  std::vector<MeasuredContact> c;
  for (int k = 0; k < 200000; ++k) {
    Vec3 n{gauss(rng), gauss(rng), gauss(rng)};
    c.push_back(with_normal(n / granlab::norm(n)));
  }
  const Fabric f = contact_fabric(c, kBox, {});
  for (std::size_t b = 0; b < kFabricBins; ++b) {
    EXPECT_NEAR(f.xz.all[b] * 72.0, 1.0, 0.05) << b;
    EXPECT_NEAR(f.xy.all[b] * 72.0, 1.0, 0.05) << b;
  }
}
