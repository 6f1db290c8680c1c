// The engine's wall loop (wall_range of engine/wall_pass.hpp), which evaluates the touching
// sphere–wall contacts W at a time on packs, gives every table entry the bits of the
// one-contact path (W = 1): the gap test, the bookkeeping of contacts that open and close, the
// law with its history, forces, flags and dissipation, and the blow-up flag. Over many steps of
// random spheres in a box whose six walls move, for the pack widths a build can use (4 and 8
// compile on any target) and the width this build runs (kPackWidth).

#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <vector>

#include "contact/model.hpp"
#include "core/pack.hpp"
#include "engine/wall_pass.hpp"
#include "pass_checks.hpp"

namespace granlab::engine {
namespace {

using testing::same_bits;
using testing::same_bytes;

// Spheres in a box [0, L]³ with a wall on each face, and every (sphere, wall) pair within
// reach + skin as the table's candidates, with one table per path.
struct Box6 {
  static constexpr double L = 1.0e-3;
  std::vector<Vec3> x, v, w;
  std::vector<double> r;
  std::vector<std::uint32_t> p;
  std::vector<std::uint8_t> wall;
  std::array<double, walls::kWallCount> position{0.0, L, 0.0, L, 0.0, L};
  std::array<double, walls::kWallCount> speed{};
  contact::ModelParams model;
  contact::WallModel wall_model;

  struct Table {
    std::vector<std::uint8_t> active, flags;
    std::vector<contact::ContactParams> params;
    std::vector<contact::ContactState> state;
    std::vector<ContactForces> out;
    std::vector<WallSumRow> rows;  // the walls' sums' rows (force, K_n, dissipation)
    explicit Table(std::size_t n) : active(n), flags(n), params(n), state(n), out(n), rows(n) {}
  };

  Box6(std::uint64_t seed, bool dashpots, bool mixed_dashpots) {
    std::mt19937_64 g(seed);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    model.beta = 0.3;
    model.mu = 0.5;
    model.zeta_c = 0.5;
    wall_model.mu = 0.4;
    wall_model.rolling = true;
    wall_model.twisting = true;
    if (dashpots) {
      model.c_n = 2e-3;
      model.c_s = 1e-3;
    }
    mixed_ = mixed_dashpots;
    for (int q = 0; q < 800; ++q) {
      const double rq = 1e-4 * (1.0 + 0.3 * u(g));
      r.push_back(rq);
      // near the faces: most spheres touch or nearly touch a wall, some two or three
      x.push_back({near_face(u(g), u(g), rq), near_face(u(g), u(g), rq), near_face(u(g), u(g), rq)});
      v.push_back({1e-3 * (u(g) - 0.5), 1e-3 * (u(g) - 0.5), 1e-3 * (u(g) - 0.5)});
      w.push_back({20.0 * (u(g) - 0.5), 20.0 * (u(g) - 0.5), 20.0 * (u(g) - 0.5)});
      for (std::uint8_t k = 0; k < walls::kWallCount; ++k) {
        p.push_back(static_cast<std::uint32_t>(q));
        wall.push_back(k);
      }
    }
    for (int k = 0; k < walls::kWallCount; ++k) speed[k] = 2e-4 * (u(g) - 0.5);
  }
  static double near_face(double a, double b, double rq) {
    return a < 0.5 ? rq * (0.8 + 0.5 * b) : L - rq * (0.8 + 0.5 * b);
  }
  void move(std::mt19937_64& g, double dt) {
    testing::jiggle(x, v, w, g, dt);
    for (int k = 0; k < walls::kWallCount; ++k) position[k] += speed[k] * dt;
  }
  template <int W, bool Ledger>
  WallPass<W, Ledger> pass(Table& t, double dt) const {
    WallPass<W, Ledger> s{x.data(),  v.data(),      w.data(),       r.data(),      p.data(),
                          wall.data(), t.active.data(), t.flags.data(), t.params.data(),
                          t.state.data(), t.out.data(), model,          wall_model,    {},
                          {},        {},            dt,             0.05,          t.rows.data()};
    for (int q = 0; q < walls::kWallCount; ++q) {
      const auto id = static_cast<walls::WallId>(q);
      const int a = walls::axis_of(id);
      s.normal[q] = walls::inward_normal(id);
      s.point[q][a] = position[q];
      s.velocity[q][a] = speed[q];
    }
    return s;
  }
  // With mixed dashpots, every third new contact loses its dashpots (as if formed under
  // another model): packs then hold both variants of the law.
  void mix(Table& t) const {
    if (!mixed_) return;
    for (std::size_t k = 0; k < t.params.size(); k += 3)
      if (t.active[k]) t.params[k].c_n = t.params[k].c_s = t.params[k].c_r = t.params[k].c_t = 0.0;
  }
  bool mixed_ = false;
};

template <int W, bool Ledger, bool Dashpots>
void expect_packs_match_one_by_one(std::uint64_t seed, bool mixed = false) {
  Box6 b(seed, Dashpots, mixed);
  const std::size_t n = b.p.size();
  Box6::Table scalar(n), packed(n);
  std::mt19937_64 g(seed + 100);
  const double dt = 2e-2;
  testing::Coverage covered;
  for (int step = 0; step < 120; ++step) {
    b.move(g, dt);
    const bool bad_scalar = wall_range(b.pass<1, Ledger>(scalar, dt), 0, n);
    // The packed pass streams its rows (as on two threads), the scalar one stores them.
    WallPass<W, Ledger> streaming = b.pass<W, Ledger>(packed, dt);
    streaming.stream = true;
    const bool bad_packed = wall_range(streaming, 0, n);
    streaming_fence();
    b.mix(scalar);
    b.mix(packed);
    EXPECT_EQ(bad_scalar, bad_packed);
    ASSERT_TRUE(same_bytes(scalar.active, packed.active)) << "step " << step;
    ASSERT_TRUE(same_bytes(scalar.flags, packed.flags)) << "step " << step;
    ASSERT_TRUE(same_bytes(scalar.params, packed.params)) << "step " << step;
    for (std::size_t k = 0; k < n; ++k) {
      ASSERT_TRUE(same_bits(scalar.state[k], packed.state[k]))
          << "history of entry " << k << " at step " << step;
      if (!scalar.active[k]) continue;
      const ContactForces &f = scalar.out[k], &e = packed.out[k];
      ASSERT_TRUE(same_bits(f.force_i, e.force_i) && same_bits(f.torque_i, e.torque_i))
          << "forces of entry " << k << " at step " << step;
      const WallSumRow &a = scalar.rows[k], &c = packed.rows[k];
      ASSERT_TRUE(same_bits(a.force, c.force) && same_bits(a.force, f.force_i) && a.K_n == c.K_n &&
                  a.K_n == scalar.params[k].K_n)
          << "row of entry " << k << " at step " << step;
      if constexpr (Ledger) {
        ASSERT_TRUE(same_bits(a.dissipated, c.dissipated))
            << "dissipation of entry " << k << " at step " << step;
      }
    }
    covered.after_step(scalar.active, scalar.flags);
  }
  EXPECT_GT(covered.touching_max, 20 * W);  // many whole packs, and a remainder one by one
  EXPECT_GT(covered.opened, 100);           // contacts formed during the run (and others opened)
  EXPECT_GT(covered.sliding, 50);           // the sliding limit was reached
}

TEST(WallPass, Packs4MatchOneByOne) { expect_packs_match_one_by_one<4, false, false>(1); }
TEST(WallPass, Packs4MatchOneByOneWithLedgerAndDashpots) { expect_packs_match_one_by_one<4, true, true>(2); }
TEST(WallPass, Packs4WithAndWithoutDashpotsMatchOneByOne) {
  expect_packs_match_one_by_one<4, true, true>(3, true);
}
TEST(WallPass, Packs8MatchOneByOne) { expect_packs_match_one_by_one<8, false, false>(4); }
TEST(WallPass, Packs8MatchOneByOneWithLedgerAndDashpots) { expect_packs_match_one_by_one<8, true, true>(5); }
TEST(WallPass, ThisBuildsWidthMatchesOneByOne) {
  if constexpr (kPackWidth > 1) {
    expect_packs_match_one_by_one<kPackWidth, true, false>(6);
    expect_packs_match_one_by_one<kPackWidth, false, true>(7);
  } else {
    GTEST_SKIP() << "this build evaluates every contact one by one (kPackWidth = 1)";
  }
}

}  // namespace
}  // namespace granlab::engine
