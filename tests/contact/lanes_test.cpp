// The law on packs of four contacts (core/pack4.hpp, contact/pack4.hpp) gives every lane the
// same bits as the one-contact law: over many steps of random contacts that reach every branch
// (new contacts, sliding, rolling and twisting limits, dashpots, a normal turning by more than
// 90°, spins above the Taylor range, lanes whose springs are off), with the ledger on and off.
#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <random>

#include "contact/law.hpp"
#include "contact/pack4.hpp"
#include "contact/params.hpp"
#include "core/pack4.hpp"

using namespace granlab;
using namespace granlab::contact;

namespace {

bool same_bits(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }
bool same_bits(const Vec3& a, const Vec3& b) {
  return same_bits(a.x, b.x) && same_bits(a.y, b.y) && same_bits(a.z, b.z);
}

TEST(Pack4, PrimitivesMatchTheScalarOperations) {
  const double v[] = {2.0, -0.0, 1e-300, -3.5, 0.0, 7.25, -1e10, 0.5};
  for (int o = 0; o < 4; ++o) {
    const Pack4 a(v[o], v[o + 1], v[o + 2], v[o + 3]);
    const Pack4 b(v[7 - o], v[6 - o], v[5 - o], v[4 - o]);
    const Pack4 s = lane_sqrt(lane_abs(a)), c = lane_copysign(a, b), mx = lane_max(a, b);
    const Pack4 q = a / b, sel = select(a < b, a, b);
    for (int l = 0; l < 4; ++l) {
      EXPECT_TRUE(same_bits(s[l], std::sqrt(std::abs(a[l]))));
      EXPECT_TRUE(same_bits(c[l], std::copysign(a[l], b[l])));
      EXPECT_TRUE(same_bits(mx[l], std::max(a[l], b[l])));
      EXPECT_TRUE(same_bits(q[l], a[l] / b[l]));
      EXPECT_TRUE(same_bits(sel[l], a[l] < b[l] ? a[l] : b[l]));
    }
  }
  EXPECT_TRUE(any_lane(Pack4(0, 0, 1, 0) > 0.5));
  EXPECT_FALSE(any_lane(Pack4(0, 0, 0, 0) > 0.5));
  EXPECT_TRUE(all_lanes(Pack4(1, 1, 1, 1) > 0.5));
  EXPECT_FALSE(all_lanes(Pack4(1, 0, 1, 1) > 0.5));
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

void expect_lane_equal(const ContactResult& a, const BasicContactResult<Pack4>& b, int l) {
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

template <bool Energy, bool Dashpots>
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
  ContactParams params[4];
  ContactState scalar[4], packed[4];
  for (int l = 0; l < 4; ++l)
    params[l] = sphere_sphere_params(l == 3 ? no_springs : model, 1e-4 * (1.0 + 0.2 * l), 1.3e-4);
  const std::uint32_t k[4] = {0, 1, 2, 3};
  Vec3 previous_n[4];
  int limits = 0, flips = 0;
  for (int step = 0; step < 3000; ++step) {
    ContactMotion m[4];
    for (int l = 0; l < 4; ++l) {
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
    BasicContactMotion<Pack4> mp;
    auto pack_vec = [&](Vec3 ContactMotion::*f) { return gather4(m, k, f); };
    auto pack_val = [&](double ContactMotion::*f) { return gather4(m, k, f); };
    mp.n = pack_vec(&ContactMotion::n);
    mp.u_n = pack_val(&ContactMotion::u_n);
    mp.du_n = pack_val(&ContactMotion::du_n);
    mp.du_s = pack_vec(&ContactMotion::du_s);
    mp.dtheta = pack_vec(&ContactMotion::dtheta);
    mp.dspin = pack_val(&ContactMotion::dspin);
    mp.arm_i = pack_val(&ContactMotion::arm_i);
    mp.arm_j = pack_val(&ContactMotion::arm_j);
    mp.dt = pack_val(&ContactMotion::dt);
    BasicContactState<Pack4> sp = load_state4(packed, k);
    const BasicContactResult<Pack4> rp = evaluate_as<Energy, Dashpots>(load_params4(params, k), sp, mp);
    for (int l = 0; l < 4; ++l) {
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

TEST(Pack4Law, SameBitsAsOneContact) { run_random_contacts<false, false>(1); }
TEST(Pack4Law, SameBitsAsOneContactWithLedger) { run_random_contacts<true, false>(2); }
TEST(Pack4Law, SameBitsAsOneContactWithDashpots) { run_random_contacts<false, true>(3); }
TEST(Pack4Law, SameBitsAsOneContactWithLedgerAndDashpots) { run_random_contacts<true, true>(4); }

}  // namespace
