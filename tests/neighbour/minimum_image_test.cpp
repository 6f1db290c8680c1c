// MinimumImage (the force loop's branch-free form) equals Box::minimum_image bit for bit, on
// periodic and bounded axes, including separations at and around ±L/2.
#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <random>

#include "core/box.hpp"

using namespace granlab;

TEST(MinimumImage, SameBitsAsTheBoxMethod) {
  const Box box{{-1.0e-3, 0.0, 2.0e-3}, {3.7e-3, 4.1e-3, 7.3e-3}, {true, false, true}};
  const MinimumImage image(box);
  std::mt19937_64 g(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  auto point = [&] {
    Vec3 p;
    for (int a = 0; a < 3; ++a) p[a] = box.lo[a] + u(g) * box.length(a);
    return p;
  };
  int moved = 0;
  for (int n = 0; n < 200000; ++n) {
    Vec3 d = point() - point();
    if (n % 1000 == 0) d.x = 0.5 * box.length(0) * (n % 2000 == 0 ? 1.0 : -1.0);  // exactly ±L/2
    const Vec3 a = box.minimum_image(d), b = image(d);
    for (int k = 0; k < 3; ++k)
      ASSERT_EQ(std::bit_cast<std::uint64_t>(a[k]), std::bit_cast<std::uint64_t>(b[k])) << n << " " << k;
    moved += (a.x != d.x || a.z != d.z) ? 1 : 0;
    ASSERT_EQ(a.y, d.y);  // the bounded axis never moves
  }
  EXPECT_GT(moved, 50000);  // about half the random pairs are imaged on x or z
}
