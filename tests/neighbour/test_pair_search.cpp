// Verlet pair search (cell lists) against brute force, including periodic images.

#include <gtest/gtest.h>

#include <random>

#include "core/error.hpp"
#include "neighbour/pair_search.hpp"

namespace granlab::neighbour {
namespace {

struct Cloud {
  std::vector<Vec3> x;
  std::vector<double> r;
};

// n spheres with radii in [r0, 1.3 r0], uniformly in the box (overlaps allowed).
Cloud random_cloud(std::size_t n, const Box& box, double r0, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Cloud c;
  for (std::size_t i = 0; i < n; ++i) {
    Vec3 p;
    for (int a = 0; a < 3; ++a) p[a] = box.lo[a] + u(rng) * box.length(a);
    c.x.push_back(p);
    c.r.push_back(r0 * (1.0 + 0.3 * u(rng)));
  }
  return c;
}

TEST(PairSearch, EqualsBruteForceInAClosedBox) {
  const Box box{{0, 0, 0}, {1e-3, 2e-3, 1.5e-3}, {false, false, false}};
  const Cloud c = random_cloud(1500, box, 4e-5, 1);
  for (double skin : {0.0, 5e-6, 4e-5}) {
    const auto fast = find_pairs(c.x, c.r, box, skin);
    const auto ref = find_pairs_brute_force(c.x, c.r, box, skin);
    EXPECT_GT(ref.size(), 100u);
    EXPECT_EQ(fast, ref) << "skin " << skin;
  }
}

TEST(PairSearch, EqualsBruteForceWithPeriodicImages) {
  // All periodic, mixed periodicity, and a box only 2 cells wide on one axis (wrapped
  // neighbour cells coincide and must not be visited twice).
  const std::array<std::array<bool, 3>, 3> modes{{{true, true, true}, {true, false, true},
                                                   {false, true, false}}};
  for (const auto& per : modes) {
    const Box box{{-1e-3, 0, 0}, {1e-3, 1e-3, 4e-4}, per};
    const Cloud c = random_cloud(1200, box, 4e-5, 7);
    const auto fast = find_pairs(c.x, c.r, box, 1e-5);
    const auto ref = find_pairs_brute_force(c.x, c.r, box, 1e-5);
    EXPECT_GT(ref.size(), 100u);
    EXPECT_EQ(fast, ref);
  }
}

TEST(PairSearch, FindsThePairAcrossTheBoundaryOnlyWhenPeriodic) {
  // Two spheres of radius 1e-4 near opposite faces of a 1 mm box: 0.15 mm apart through the
  // boundary, 0.85 mm apart inside.
  const std::vector<Vec3> x{{0.5e-4, 5e-4, 5e-4}, {9.5e-4 - 0.5e-4, 5e-4, 5e-4}};
  const std::vector<double> r{1e-4, 1e-4};
  Box box{{0, 0, 0}, {1e-3, 1e-3, 1e-3}, {true, false, false}};
  ASSERT_EQ(find_pairs(x, r, box, 0.0).size(), 1u);
  box.periodic[0] = false;
  EXPECT_TRUE(find_pairs(x, r, box, 0.0).empty());
}

TEST(PairSearch, RefusesAPeriodBelowTwiceTheRange) {
  const std::vector<Vec3> x{{1e-4, 1e-4, 1e-4}};
  const std::vector<double> r{1e-4};
  const Box box{{0, 0, 0}, {3e-4, 1e-3, 1e-3}, {true, false, false}};  // needs ≥ 4e-4
  EXPECT_THROW(find_pairs(x, r, box, 0.0), Error);
}

}  // namespace
}  // namespace granlab::neighbour
