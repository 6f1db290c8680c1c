// Morton keys and the spatial ordering; the displacement tracker across periodic faces.

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>

#include "neighbour/displacement.hpp"
#include "neighbour/morton.hpp"

namespace granlab::neighbour {
namespace {

TEST(Morton, InterleavesBitsXLowest) {
  EXPECT_EQ(morton_key(1, 0, 0), 1u);
  EXPECT_EQ(morton_key(0, 1, 0), 2u);
  EXPECT_EQ(morton_key(0, 0, 1), 4u);
  EXPECT_EQ(morton_key(3, 0, 0), 0b1001u);       // bits 0 and 3
  EXPECT_EQ(morton_key(2, 3, 1), 0b11110u);      // x: bit 3; y: bits 1, 4; z: bit 2
}

TEST(Morton, OrderIsAPermutationAlongTheCurve) {
  // 4 × 4 × 4 points at cell centres, listed in reverse: the order puts cell (0,0,0) first and
  // neighbours along the Z curve next; ties broken by id.
  std::vector<Vec3> x;
  std::vector<std::uint64_t> id;
  for (int k = 63; k >= 0; --k) {
    x.push_back({(k % 4 + 0.5), (k / 4 % 4 + 0.5), (k / 16 + 0.5)});
    id.push_back(static_cast<std::uint64_t>(100 - k));
  }
  const Box box{{0, 0, 0}, {4, 4, 4}, {true, true, true}};
  const auto order = morton_order(x, id, box, 1.0);
  std::vector<std::uint32_t> sorted = order;
  std::sort(sorted.begin(), sorted.end());
  std::vector<std::uint32_t> iota(64);
  std::iota(iota.begin(), iota.end(), 0u);
  EXPECT_EQ(sorted, iota);
  EXPECT_EQ(x[order[0]], (Vec3{0.5, 0.5, 0.5}));
  EXPECT_EQ(x[order[1]], (Vec3{1.5, 0.5, 0.5}));
  EXPECT_EQ(x[order[2]], (Vec3{0.5, 1.5, 0.5}));
  EXPECT_EQ(x[order[4]], (Vec3{0.5, 0.5, 1.5}));  // key(0,0,1) = 4
  EXPECT_EQ(x[order[8]], (Vec3{2.5, 0.5, 0.5}));  // key(2,0,0) = 8
}

TEST(Displacement, MeasuresTheShortWayAcrossAPeriodicFace) {
  const Box box{{0, 0, 0}, {1, 1, 1}, {true, false, false}};
  DisplacementTracker t;
  std::vector<Vec3> x{{0.99, 0.5, 0.5}, {0.5, 0.5, 0.5}};
  t.reset(x);
  x[0].x = 0.01;  // moved +0.02 through the face
  x[1].y = 0.53;
  EXPECT_NEAR(t.max_displacement(x, box), 0.03, 1e-12);
}

}  // namespace
}  // namespace granlab::neighbour
