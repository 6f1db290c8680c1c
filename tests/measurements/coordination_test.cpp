// Mechanical coordination number: the formula of docs/measurements.md, "Coordination number",
// against hand counts and a brute definition.
#include "measurements/coordination.hpp"

#include <gtest/gtest.h>

#include <random>
#include <set>
#include <utility>
#include <vector>

#include "core/error.hpp"

using namespace granlab::measurements;

namespace {

MeasuredContact edge(std::uint32_t i, std::uint32_t j) {
  MeasuredContact c;
  c.i = i;
  c.j = j;
  return c;
}

}  // namespace

TEST(Coordination, HandMadeGraph) {
  // 7 particles: triangle 0-1-2, tail 2-3, tail 0-4, particles 5 and 6 free.
  // Degrees 3, 2, 3, 1, 1, 0, 0: C = 5, N0 = 2, N1 = 2, CN = (10 − 2)/(7 − 2 − 2) = 8/3,
  // the mean degree of particles 0, 1, 2: (3 + 2 + 3)/3.
  const std::vector<MeasuredContact> c{edge(0, 1), edge(1, 2), edge(2, 0), edge(2, 3), edge(0, 4)};
  const Coordination cn = coordination(c, 7);
  EXPECT_EQ(cn.contacts, 5u);
  EXPECT_EQ(cn.no_contact, 2u);
  EXPECT_EQ(cn.one_contact, 2u);
  EXPECT_DOUBLE_EQ(cn.mechanical, 8.0 / 3.0);
  EXPECT_DOUBLE_EQ(cn.geometric, 10.0 / 7.0);
}

TEST(Coordination, IsolatedPairHasNoMechanicalContacts) {
  // Two particles touching each other only: both are rattlers (1 contact), CN = 0.
  const std::vector<MeasuredContact> c{edge(0, 1)};
  const Coordination cn = coordination(c, 3);
  EXPECT_EQ(cn.one_contact, 2u);
  EXPECT_EQ(cn.mechanical, 0.0);
}

TEST(Coordination, FormulaEqualsMeanDegreeOfNonRattlers) {
  std::mt19937_64 rng(3);
  for (int trial = 0; trial < 20; ++trial) {
    const std::uint32_t n = 50;
    std::set<std::pair<std::uint32_t, std::uint32_t>> pairs;
    const std::size_t m = 20 + static_cast<std::size_t>(trial) * 4;
    while (pairs.size() < m) {
      auto i = static_cast<std::uint32_t>(rng() % n), j = static_cast<std::uint32_t>(rng() % n);
      if (i == j) continue;
      pairs.insert({std::min(i, j), std::max(i, j)});
    }
    std::vector<MeasuredContact> c;
    std::vector<int> deg(n, 0);
    for (auto [i, j] : pairs) {
      c.push_back(edge(i, j));
      ++deg[i];
      ++deg[j];
    }
    double sum = 0.0;
    int count = 0;
    for (int d : deg) {
      if (d >= 2) {
        sum += d;
        ++count;
      }
    }
    EXPECT_NEAR(coordination(c, n).mechanical, count ? sum / count : 0.0, 1e-12) << trial;
  }
}

TEST(Coordination, RejectsBadIndices) {
  EXPECT_THROW(coordination(std::vector<MeasuredContact>{edge(0, 5)}, 3), granlab::Error);
  EXPECT_THROW(coordination(std::vector<MeasuredContact>{edge(1, 1)}, 3), granlab::Error);
}
