// The engine's pair loop (pair_range of engine/pair_pass.hpp) on blocks of W consecutive
// candidates, touching or not, gives every table entry the bits of its one-contact path: the gap test, the
// bookkeeping of contacts that open and close, the law with its history, forces, flags and
// dissipation (summed in entry order), and the blow-up flag. Over many steps of random particles, for every pack width a build can use
// (4 and 8 compile on any target) and for the width this build runs (kPackWidth).

#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <cstring>
#include <random>
#include <vector>

#include "contact/model.hpp"
#include "core/pack.hpp"
#include "pass_checks.hpp"
#include "engine/lane_columns.hpp"
#include "engine/pair_pass.hpp"

namespace granlab::engine {
namespace {

using testing::same_bits;
using testing::same_bytes;

// A cloud of spheres in a periodic box and the pairs of a neighbour list over them (every pair
// within reach + skin), with one pair table per path.
struct Cloud {
  std::vector<Vec3> x, v, w;
  std::vector<double> r;
  PairInputs inputs;  // the pair pass's records of x, r, v, w (taken again after each move)
  std::vector<std::uint32_t> ti, tj;
  Box box{{0, 0, 0}, {1.2e-3, 1.2e-3, 1.2e-3}, {true, true, true}};
  contact::ModelParams model;

  template <int W>
  struct Table {
    std::vector<std::uint8_t> active, flags;
    std::vector<contact::ContactParams> params;
    PairColumns<W> columns;
    explicit Table(std::size_t n) : active(n), flags(n), params(n) { columns.assign(n); }
  };

  explicit Cloud(std::uint64_t seed, bool dashpots) {
    std::mt19937_64 g(seed);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    model.beta = 0.3;
    model.mu = 0.5;
    model.zeta_c = 0.5;
    if (dashpots) {
      model.c_n = 2e-3;
      model.c_s = 1e-3;
    }
    const int n = 300;
    for (int p = 0; p < n; ++p) {
      x.push_back({u(g) * 1.2e-3, u(g) * 1.2e-3, u(g) * 1.2e-3});
      v.push_back({1e-3 * (u(g) - 0.5), 1e-3 * (u(g) - 0.5), 1e-3 * (u(g) - 0.5)});
      w.push_back({20.0 * (u(g) - 0.5), 20.0 * (u(g) - 0.5), 20.0 * (u(g) - 0.5)});
      r.push_back(1e-4 * (1.0 + 0.3 * u(g)));
    }
    const MinimumImage image(box);
    for (std::uint32_t i = 0; i < static_cast<std::uint32_t>(n); ++i)
      for (std::uint32_t j = i + 1; j < static_cast<std::uint32_t>(n); ++j) {
        const double reach = r[i] + r[j] + 3e-5;
        if (norm2(image(x[i] - x[j])) < reach * reach) {
          ti.push_back(i);
          tj.push_back(j);
        }
      }
    inputs.assign(x, r, v, w);
  }
  // Random motion: the particles drift, so contacts open, close and slide.
  void move(std::mt19937_64& g, double dt) {
    testing::jiggle(x, v, w, g, dt);
    for (Vec3& p : x)
      for (int a = 0; a < 3; ++a) p[a] = box.wrap(a, p[a]);
    inputs.assign(x, r, v, w);
  }
  // Packs of W lanes over the table's blocks of B.
  template <bool Ledger, bool Dashpots, int W, int B = W>
  PairPass<W, Ledger, Dashpots, B> pass(Table<B>& t, double dt) const {
    return {inputs.xr.data(), inputs.vw.data(), ti.data(),       tj.data(),
            t.active.data(),  t.flags.data(),   t.params.data(), &t.columns,
            model,            MinimumImage(box), dt,             0.05};
  }
};

// Every candidate through the one-contact path; the dissipation summed in entry order.
template <int W, bool Ledger, bool Dashpots, int B>
bool one_by_one(const PairPass<W, Ledger, Dashpots, B>& pass, std::size_t n,
                contact::Dissipation& dissipated) {
  bool bad = false;
  for (std::size_t k = 0; k < n; ++k) {
    const Gap<double> g = pass.gap(k);
    pass.track(k, g.touching);
    if (g.touching) bad = pass.one(k, g.d, g.dist2, dissipated) || bad;
  }
  return bad;
}

// The gap test W candidates at a time gives the one-candidate bits.
template <int W, bool Ledger, bool Dashpots, int B>
void expect_gaps_match(const PairPass<W, Ledger, Dashpots, B>& pass, std::size_t n) {
  for (std::size_t k = 0; k + W <= n; k += W) {
    const Gap<Pack<W>> g = pass.gaps(k);
    for (int l = 0; l < W; ++l) {
      const Gap<double> one = pass.gap(k + l);
      ASSERT_TRUE(same_bits(one.d, lane(g.d, l)) && same_bits(one.dist2, g.dist2[l]) &&
                  one.touching == g.touching[l])
          << "candidate " << k + l;
    }
  }
}

// stream_rows: the packed path also prefetches the table's rows itself (as for a table too
// large for the cache), which must change nothing. B: the width of the table's blocks, W or
// W/2 (packs of 8 lanes over blocks of 4, as the engine runs small tables with AVX-512).
template <int W, bool Ledger, bool Dashpots, int B = W>
void expect_packs_match_one_by_one(std::uint64_t seed, bool stream_rows = false) {
  Cloud c(seed, Dashpots);
  const std::size_t n = c.ti.size();
  ASSERT_GT(n, 200u);
  Cloud::Table<B> scalar(n), packed(n);
  std::mt19937_64 g(seed + 100);
  const double dt = 2e-2;
  testing::Coverage covered;
  for (int step = 0; step < 150; ++step) {
    c.move(g, dt);
    contact::Dissipation d_scalar{}, d_packed{};
    const bool bad_scalar = one_by_one(c.pass<Ledger, Dashpots, W, B>(scalar, dt), n, d_scalar);
    expect_gaps_match(c.pass<Ledger, Dashpots, W, B>(packed, dt), n);
    auto packed_pass = c.pass<Ledger, Dashpots, W, B>(packed, dt);
    packed_pass.stream_rows = stream_rows;
    const bool bad_packed = pair_range(packed_pass, 0, n, d_packed);
    EXPECT_EQ(bad_scalar, bad_packed);
    ASSERT_TRUE(same_bytes(scalar.active, packed.active)) << "step " << step;
    ASSERT_TRUE(same_bytes(scalar.flags, packed.flags)) << "step " << step;
    for (std::size_t k = 0; k < n; ++k) {
      // every entry, touching or not: the ones apart hold zero history and forces in both
      const contact::ContactState a = scalar.columns.state.get(k), b = packed.columns.state.get(k);
      ASSERT_TRUE(same_bits(a, b)) << "history of entry " << k << " at step " << step;
      const ContactForces p = scalar.columns.out[k].forces(), q = packed.columns.out[k].forces();
      ASSERT_TRUE(same_bits(p.force_i, q.force_i) && same_bits(p.torque_i, q.torque_i) &&
                  same_bits(p.torque_j, q.torque_j))
          << "forces of entry " << k << " at step " << step;
      if (!scalar.active[k]) {
        ASSERT_TRUE(same_bits(a.n, Vec3{}) && same_bits(p.force_i, Vec3{})) << "entry " << k;
        continue;
      }
    }
    // the step's dissipation, summed in entry order by both paths (the ledger's sum)
    ASSERT_TRUE(same_bits(d_scalar, d_packed)) << "dissipation at step " << step;
    if constexpr (Ledger) {
      if (step > 20) {
        ASSERT_GT(d_scalar.D_s, 0.0) << "sliding dissipates at step " << step;
      }
    } else {
      ASSERT_TRUE(same_bits(d_scalar, contact::Dissipation{})) << "no ledger, no sum";
    }
    covered.after_step(scalar.active, scalar.flags);
  }
  EXPECT_GT(covered.touching_max, 3 * W);  // whole packs were formed, and the rest went one by one
  EXPECT_GT(covered.opened, 100);          // contacts formed during the run (and others opened)
  EXPECT_GT(covered.sliding, 50);          // the sliding limit was reached
}

TEST(PairPass, Packs4MatchOneByOne) { expect_packs_match_one_by_one<4, false, false>(1); }
TEST(PairPass, Packs4MatchOneByOneWithLedgerAndDashpots) { expect_packs_match_one_by_one<4, true, true>(2); }
TEST(PairPass, Packs8MatchOneByOne) { expect_packs_match_one_by_one<8, false, false>(3); }
TEST(PairPass, Packs8MatchOneByOneWithLedgerAndDashpots) { expect_packs_match_one_by_one<8, true, true>(4); }
TEST(PairPass, Packs4MatchOneByOneWithTheRowsPrefetched) {
  expect_packs_match_one_by_one<4, true, false>(5, true);
}
TEST(PairPass, Packs8MatchOneByOneWithTheRowsPrefetched) {
  expect_packs_match_one_by_one<8, true, false>(6, true);
}
TEST(PairPass, Packs8OverBlocksOf4MatchOneByOne) {
  expect_packs_match_one_by_one<8, false, false, 4>(7);
  expect_packs_match_one_by_one<8, true, true, 4>(8);
  expect_packs_match_one_by_one<8, true, false, 4>(9, true);
}
TEST(PairPass, ThisBuildsWidthsMatchOneByOne) {
  constexpr int W = kPackWidth > 1 ? kPackWidth : 4;  // (the branch below is formed at W = 1 too)
  constexpr int Wide = kWidePackWidth > 1 ? kWidePackWidth : 4;
  if constexpr (kPackWidth > 1) {
    expect_packs_match_one_by_one<W, true, false>(5);
    expect_packs_match_one_by_one<W, false, true>(6);
    expect_packs_match_one_by_one<Wide, true, false, W>(10);  // the packs of small tables
  } else {
    GTEST_SKIP() << "this build evaluates every contact one by one (kPackWidth = 1)";
  }
}

// Blocks of W entries: an entry set one by one reads back the same, a block loads as the
// pack of its entries, and a masked store changes only the lanes of its mask.
template <int W>
void expect_columns_lane_by_lane() {
  LaneColumns<StateValues, W> t;
  t.assign(3 * W - 1);  // the last block is partial
  auto state = [](std::size_t k) {
    const double b = static_cast<double>(k);
    return contact::ContactState{{b + 0.1, b + 0.2, b + 0.3}, {b + 0.4, b + 0.5, b + 0.6}, b + 0.7,
                                 {b + 0.8, b + 0.9, b + 1.0}};
  };
  for (std::size_t k = 0; k < t.size(); ++k) t.set(k, state(k));
  for (std::size_t k = 0; k < t.size(); ++k) {
    const contact::ContactState s = t.get(k), e = state(k);
    ASSERT_TRUE(same_bits(s.F_s, e.F_s) && same_bits(s.M_r, e.M_r) && same_bits(s.M_t, e.M_t) &&
                same_bits(s.n, e.n))
        << "entry " << k;
  }
  contact::BasicContactState<Pack<W>> q = t.load(W);
  for (int l = 0; l < W; ++l) {
    ASSERT_TRUE(same_bits(lane(q.M_r, l), state(W + l).M_r) && same_bits(q.M_t[l], state(W + l).M_t))
        << "lane " << l;
  }
  q.M_t = q.M_t + 1000.0;
  Mask<W> even{};
  for (int l = 0; l < W; ++l) even = even || (Pack<W>::from_lanes([&](int m) { return m == l && l % 2 == 0 ? 1.0 : 0.0; }) == 1.0);
  t.store_where(W, q, even);
  for (int l = 0; l < W; ++l)
    EXPECT_EQ(t.get(W + l).M_t, state(W + l).M_t + (l % 2 == 0 ? 1000.0 : 0.0)) << "lane " << l;
  EXPECT_EQ(t.get(0).M_t, state(0).M_t);  // the other blocks are untouched
  EXPECT_EQ(t.get(2 * W).M_t, state(2 * W).M_t);
  if constexpr (W == 4) {  // a pack of 8 lanes over blocks 0 and 1, and its masked store
    contact::BasicContactState<Pack<8>> w = t.template load<8>(0);
    double before[8];
    for (int l = 0; l < 8; ++l) {
      ASSERT_TRUE(same_bits(lane(w.F_s, l), t.get(l).F_s) && same_bits(w.M_t[l], t.get(l).M_t)) << "lane " << l;
      before[l] = t.get(l).M_t;
    }
    w.M_t = w.M_t + 7.0;
    const Mask<8> upper = Pack<8>::from_lanes([](int l) { return l >= 3 ? 1.0 : 0.0; }) == 1.0;
    t.template store_where<8>(0, w, upper);  // lanes 3 .. 7: both blocks
    for (int l = 0; l < 8; ++l) EXPECT_EQ(t.get(l).M_t, before[l] + (l >= 3 ? 7.0 : 0.0)) << "lane " << l;
    EXPECT_EQ(t.get(2 * W).M_t, state(2 * W).M_t);  // the third block is untouched
  }
}
TEST(PairPass, ColumnsReadLaneByLane) {
  expect_columns_lane_by_lane<4>();
  expect_columns_lane_by_lane<8>();
}

}  // namespace
}  // namespace granlab::engine
