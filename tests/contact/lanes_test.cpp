// The law on packs of W contacts (core/pack.hpp, contact/pack.hpp), for every width a build can
// use (4 and 8: both compile on any target), gives every lane the
// same bits as the one-contact law: over many steps of random contacts that reach every branch
// (new contacts, sliding, rolling and twisting limits, dashpots, a normal turning by more than
// 90°, spins above the Taylor range, lanes whose springs are off), with the ledger on and off.
#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <random>
#include <vector>

#include "contact/law.hpp"
#include "contact/pack.hpp"
#include "contact/params.hpp"
#include "core/pack.hpp"

using namespace granlab;
using namespace granlab::contact;

namespace {

bool same_bits(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }
bool same_bits(const Vec3& a, const Vec3& b) {
  return same_bits(a.x, b.x) && same_bits(a.y, b.y) && same_bits(a.z, b.z);
}

template <int W>
Pack<W> pack_of(const double* v, int offset, int stride) {
  return Pack<W>::from_lanes([&](int l) { return v[(offset + stride * l + 64) % 16]; });
}

template <int W>
void expect_primitives_match_the_scalar_operations() {
  const double v[16] = {2.0, -0.0, 1e-300, -3.5, 0.0, 7.25, -1e10, 0.5,
                        3.0, -2.0, 1e300, -1e-300, 4.0, 0.25, -7.0, 1.0};
  for (int o = 0; o < 16; ++o) {
    const Pack<W> a = pack_of<W>(v, o, 1), b = pack_of<W>(v, 15 - o, -1);
    const Pack<W> s = lane_sqrt(lane_abs(a)), c = lane_copysign(a, b), mx = lane_max(a, b);
    const Pack<W> q = a / b, sel = select(a < b, a, b);
    const int bits = (a < b).bits();
    for (int l = 0; l < W; ++l) {
      EXPECT_TRUE(same_bits(s[l], std::sqrt(std::abs(a[l]))));
      EXPECT_TRUE(same_bits(c[l], std::copysign(a[l], b[l])));
      EXPECT_TRUE(same_bits(mx[l], std::max(a[l], b[l])));
      EXPECT_TRUE(same_bits(q[l], a[l] / b[l]));
      EXPECT_TRUE(same_bits(sel[l], a[l] < b[l] ? a[l] : b[l]));
      EXPECT_EQ((bits >> l) & 1, a[l] < b[l] ? 1 : 0);
      EXPECT_EQ((a < b)[l], a[l] < b[l]);
    }
  }
  const auto one_hot = Pack<W>::from_lanes([](int l) { return l == W - 2 ? 1.0 : 0.0; });
  const auto all_but_one = Pack<W>::from_lanes([](int l) { return l == 1 ? 0.0 : 1.0; });
  EXPECT_TRUE(any_lane(one_hot > 0.5));
  EXPECT_FALSE(any_lane(Pack<W>(0.0) > 0.5));
  EXPECT_TRUE(all_lanes(Pack<W>(1.0) > 0.5));
  EXPECT_FALSE(all_lanes(all_but_one > 0.5));
  int visited = 0;
  for_each_lane(one_hot > 0.5, [&](int l) { visited |= 1 << l; });
  EXPECT_EQ(visited, 1 << (W - 2));
}

TEST(Pack, PrimitivesMatchTheScalarOperations4) { expect_primitives_match_the_scalar_operations<4>(); }
TEST(Pack, PrimitivesMatchTheScalarOperations8) { expect_primitives_match_the_scalar_operations<8>(); }
// load_vecs / store_vecs: W consecutive Vec3 as lanes x, y, z and back, every value in place,
// and gather at any indices (the AVX paths transpose with shuffles; the fallbacks lane by lane).
template <int W>
void expect_vecs_round_trip() {
  Vec3 a[W + 2], b[W + 2];
  for (int k = 0; k < W + 2; ++k) {
    a[k] = {1.0 + 3 * k, 2.0 + 3 * k, 3.0 + 3 * k};
    b[k] = {-1.0, -1.0, -1.0};
  }
  for (int o = 0; o < 2; ++o) {  // at two alignments
    const VecPack<W> p = load_vecs<W>(a + o);
    for (int l = 0; l < W; ++l) {
      EXPECT_EQ(p.x[l], a[o + l].x);
      EXPECT_EQ(p.y[l], a[o + l].y);
      EXPECT_EQ(p.z[l], a[o + l].z);
    }
    store_vecs<W>(b + o, p);
    for (int k = 0; k < W + 2; ++k) {
      const bool inside = k >= o && k < o + W;
      EXPECT_TRUE(same_bits(b[k], inside ? a[k] : Vec3{-1.0, -1.0, -1.0})) << "entry " << k;
    }
    for (auto& e : b) e = {-1.0, -1.0, -1.0};
  }
  // gather: W entries at any indices (the AVX path loads x and y together)
  std::uint32_t idx[W];
  for (int l = 0; l < W; ++l) idx[l] = static_cast<std::uint32_t>((5 * l + 3) % (W + 2));
  const VecPack<W> g = gather<W>(a, idx);
  for (int l = 0; l < W; ++l) {
    EXPECT_EQ(g.x[l], a[idx[l]].x);
    EXPECT_EQ(g.y[l], a[idx[l]].y);
    EXPECT_EQ(g.z[l], a[idx[l]].z);
  }
}
TEST(Pack, ConsecutiveVectorsLoadAndStoreAsLanes4) { expect_vecs_round_trip<4>(); }
TEST(Pack, ConsecutiveVectorsLoadAndStoreAsLanes8) { expect_vecs_round_trip<8>(); }

// store_records: N packs of W lanes as W consecutive records of N doubles, every value in its
// place and nothing written outside the records (the AVX path transposes 4 × 4 blocks and
// stores the values past the last whole block lane by lane).
template <int W, int N>
void expect_records_in_place() {
  constexpr int size = W * N + 2;
  Pack<W> rows[N];
  for (int f = 0; f < N; ++f)
    rows[f] = Pack<W>::from_lanes([&](int l) { return 100.0 * l + f + 0.5; });
  for (int o = 0; o < 2; ++o) {  // at two alignments
    double a[size];
    for (double& x : a) x = -1.0;
    store_records<W>(a + o, rows);
    for (int e = 0; e < size; ++e) {
      const int k = e - o;
      const double want = k >= 0 && k < W * N ? 100.0 * (k / N) + k % N + 0.5 : -1.0;
      EXPECT_TRUE(same_bits(a[e], want)) << "W " << W << " N " << N << " at " << e;
    }
  }
}
TEST(Pack, LanesStoreAsConsecutiveRecords) {
  expect_records_in_place<4, 9>();
  expect_records_in_place<8, 9>();
  expect_records_in_place<4, 3>();
  expect_records_in_place<8, 4>();
  expect_records_in_place<4, 8>();
}

// gather_records: the first N values of W records of any stride at any indices, lane by lane.
template <int W, int N>
void expect_records_gathered(std::size_t stride) {
  constexpr std::size_t records = 11;
  std::vector<double> a(records * stride);
  for (std::size_t e = 0; e < a.size(); ++e) a[e] = 0.5 + static_cast<double>(e);
  std::uint32_t idx[W];
  for (int l = 0; l < W; ++l) idx[l] = static_cast<std::uint32_t>((7 * l + 3) % records);
  Pack<W> rows[N];
  gather_records<W>(a.data(), stride, idx, rows);
  for (int f = 0; f < N; ++f)
    for (int l = 0; l < W; ++l)
      EXPECT_TRUE(same_bits(rows[f][l], a[idx[l] * stride + static_cast<std::size_t>(f)]))
          << "W " << W << " N " << N << " stride " << stride << " value " << f << " lane " << l;
}
TEST(Pack, RecordsGatherAsLanes) {
  expect_records_gathered<4, 4>(4);
  expect_records_gathered<8, 4>(4);
  expect_records_gathered<4, 6>(6);
  expect_records_gathered<8, 6>(6);
  expect_records_gathered<4, 4>(6);
  expect_records_gathered<4, 3>(5);
  expect_records_gathered<8, 2>(3);
}

TEST(Pack, TheBuildsWidthIsOneOfTheTestedOnes) {
  EXPECT_TRUE(kPackWidth == 1 || kPackWidth == 4 || kPackWidth == 8) << kPackWidth;
}

// Random motion of one contact for one step; some steps are deliberately extreme.
ContactMotion random_motion(std::mt19937_64& g, double dt) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  auto unit = [&] {
    Vec3 n{u(g), u(g), u(g)};
    while (norm2(n) < 1e-4) n = {u(g), u(g), u(g)};
    return n / norm(n);
  };
  ContactMotion m;
  m.n = unit();
  m.u_n = 1e-6 * (1.0 + u(g));
  m.du_n = 2e-7 * u(g);
  m.du_s = tangential_part(Vec3{u(g), u(g), u(g)}, m.n) * (3e-7 * std::abs(u(g)));
  m.dtheta = Vec3{u(g), u(g), u(g)} * 4e-3;
  m.dspin = 5e-3 * u(g);
  if (u(g) > 0.9) m.dspin = 0.3 * u(g);  // beyond the Taylor range of sin_cos
  m.arm_i = 1e-4 - 0.5 * m.u_n;
  m.arm_j = 1.3e-4 - 0.5 * m.u_n;
  m.dt = dt;
  return m;
}

template <int W>
void expect_lane_equal(const ContactResult& a, const BasicContactResult<Pack<W>>& b, int l) {
  EXPECT_TRUE(same_bits(a.F_n_elastic, b.F_n_elastic[l]));
  EXPECT_TRUE(same_bits(a.F_n, b.F_n[l]));
  EXPECT_TRUE(same_bits(a.F_s, lane(b.F_s, l)));
  EXPECT_TRUE(same_bits(a.M_r, lane(b.M_r, l)));
  EXPECT_TRUE(same_bits(a.M_t, b.M_t[l]));
  EXPECT_TRUE(same_bits(a.force_i, lane(b.force_i, l)));
  EXPECT_TRUE(same_bits(a.torque_i, lane(b.torque_i, l)));
  EXPECT_TRUE(same_bits(a.torque_j, lane(b.torque_j, l)));
  EXPECT_EQ(a.sliding, b.sliding[l]);
  EXPECT_EQ(a.rolling, b.rolling[l]);
  EXPECT_EQ(a.twisting, b.twisting[l]);
  const Dissipation d = dissipation_lane(b.dissipated, l);
  EXPECT_TRUE(same_bits(a.dissipated.D_s, d.D_s));
  EXPECT_TRUE(same_bits(a.dissipated.D_r, d.D_r));
  EXPECT_TRUE(same_bits(a.dissipated.D_t, d.D_t));
  EXPECT_TRUE(same_bits(a.dissipated.D_visc, d.D_visc));
}

template <int W, bool Energy, bool Dashpots>
void run_random_contacts(std::uint64_t seed) {
  std::mt19937_64 g(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  ModelParams model;
  model.beta = 0.3;
  model.mu = 0.3;
  model.zeta_c = 0.5;
  if (Dashpots) {
    model.c_n = 1e-3;
    model.c_s = 5e-4;
  }
  ModelParams no_springs = model;  // a lane with the rolling and twisting springs off
  no_springs.beta = 0.0;
  const double dt = 1e-2;
  ContactParams params[W];
  ContactState scalar[W], packed[W];
  std::uint32_t k[W];
  for (int l = 0; l < W; ++l) {
    params[l] = sphere_sphere_params(l % 4 == 3 ? no_springs : model, 1e-4 * (1.0 + 0.2 * l), 1.3e-4);
    k[l] = static_cast<std::uint32_t>(l);
  }
  Vec3 previous_n[W];
  int limits = 0, flips = 0;
  for (int step = 0; step < 3000; ++step) {
    ContactMotion m[W];
    for (int l = 0; l < W; ++l) {
      m[l] = random_motion(g, dt);
      if (step > 0 && u(g) < 0.6) {  // mostly a small turn of the last normal
        const Vec3 n = previous_n[l] + 0.05 * (m[l].n - previous_n[l]);
        m[l].n = n / norm(n);
        m[l].du_s = tangential_part(m[l].du_s, m[l].n);
      } else if (step > 0 && u(g) < 0.1) {  // the normal reversed (c < 0: the Rodrigues path)
        m[l].n = -previous_n[l];
        ++flips;
      }
      if (u(g) < 0.02) scalar[l] = packed[l] = ContactState{};  // a new contact
      previous_n[l] = m[l].n;
    }
    BasicContactMotion<Pack<W>> mp;
    auto pack_vec = [&](Vec3 ContactMotion::*f) { return gather<W>(m, k, f); };
    auto pack_val = [&](double ContactMotion::*f) { return gather<W>(m, k, f); };
    mp.n = pack_vec(&ContactMotion::n);
    mp.u_n = pack_val(&ContactMotion::u_n);
    mp.du_n = pack_val(&ContactMotion::du_n);
    mp.du_s = pack_vec(&ContactMotion::du_s);
    mp.dtheta = pack_vec(&ContactMotion::dtheta);
    mp.dspin = pack_val(&ContactMotion::dspin);
    mp.arm_i = pack_val(&ContactMotion::arm_i);
    mp.arm_j = pack_val(&ContactMotion::arm_j);
    mp.dt = pack_val(&ContactMotion::dt);
    BasicContactState<Pack<W>> sp = load_state<W>(packed, k);
    const BasicContactResult<Pack<W>> rp =
        evaluate_as<Energy, Dashpots>(load_params<W, Dashpots>(params, k), sp, mp);
    for (int l = 0; l < W; ++l) {
      const ContactResult rs = evaluate_as<Energy, Dashpots>(params[l], scalar[l], m[l]);
      packed[l] = state_lane(sp, l);
      expect_lane_equal(rs, rp, l);
      EXPECT_TRUE(same_bits(scalar[l].F_s, packed[l].F_s));
      EXPECT_TRUE(same_bits(scalar[l].M_r, packed[l].M_r));
      EXPECT_TRUE(same_bits(scalar[l].M_t, packed[l].M_t));
      EXPECT_TRUE(same_bits(scalar[l].n, packed[l].n));
      limits += (rs.sliding ? 1 : 0) + (rs.rolling ? 1 : 0) + (rs.twisting ? 1 : 0);
    }
    if (::testing::Test::HasFailure()) {
      ADD_FAILURE() << "first difference at step " << step;
      return;
    }
  }
  EXPECT_GT(limits, 1000);  // the limits were reached often
  EXPECT_GT(flips, 100);    // and the reversed-normal path was taken
}

TEST(Pack4Law, SameBitsAsOneContact) { run_random_contacts<4, false, false>(1); }
TEST(Pack4Law, SameBitsAsOneContactWithLedger) { run_random_contacts<4, true, false>(2); }
TEST(Pack4Law, SameBitsAsOneContactWithDashpots) { run_random_contacts<4, false, true>(3); }
TEST(Pack4Law, SameBitsAsOneContactWithLedgerAndDashpots) { run_random_contacts<4, true, true>(4); }
TEST(Pack8Law, SameBitsAsOneContact) { run_random_contacts<8, false, false>(5); }
TEST(Pack8Law, SameBitsAsOneContactWithLedger) { run_random_contacts<8, true, false>(6); }
TEST(Pack8Law, SameBitsAsOneContactWithDashpots) { run_random_contacts<8, false, true>(7); }
TEST(Pack8Law, SameBitsAsOneContactWithLedgerAndDashpots) { run_random_contacts<8, true, true>(8); }

}  // namespace
