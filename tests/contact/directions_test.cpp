// Each of the four interactions alone: hand-worked load–unload–reverse cycles, caps on vector
// norms, limits following a falling F_n, dashpots switched off at the limits.
#include <gtest/gtest.h>

#include <cmath>

#include "frame_helpers.hpp"

using namespace granlab;
using namespace granlab::contact;
using granlab::contact::testing::frame_motion;
using granlab::contact::testing::paper_model;

namespace {
// r_i = r_j = 0.1 mm, β = 0.3: K_n = 2e4, K_s = 13333.33 N/m, K_r = 4.5e-6, K_t = 6e-6 N m/rad.
// At u_n = 1 µm: F_n = 0.02 N, caps μF_n = 0.01 N, ζ_c F_n R/4 = 3.15e-7 N m,
// 0.65 μ F_n R = 1.95e-7 N m.
constexpr double kUn = 1e-6;
const ContactParams kP = sphere_sphere_params(paper_model(0.3), 1e-4, 1e-4);
}  // namespace

TEST(Normal, ElasticAndNeverTensile) {
  double visc = 0.0;
  NormalForce f = normal_force(kP, kUn, 0.0, 1e-2, &visc);
  EXPECT_DOUBLE_EQ(f.elastic, 0.02);
  EXPECT_DOUBLE_EQ(f.total, 0.02);
  ContactParams damped = kP;
  damped.c_n = 10.0;  // N s/m
  // approaching at 1e-5 m/s: dashpot 10 × 1e-5 = 1e-4 N adds to the spring
  f = normal_force(damped, kUn, 1e-7, 1e-2, &visc);
  EXPECT_NEAR(f.total, 0.02 + 1e-4, 1e-15);
  EXPECT_NEAR(visc, 1e-4 * 1e-7, 1e-24);
  // separating fast: the dashpot would pull (−0.1 N); the total is clipped at zero
  visc = 0.0;
  f = normal_force(damped, kUn, -1e-4, 1e-2, &visc);
  EXPECT_EQ(f.total, 0.0);
  EXPECT_DOUBLE_EQ(f.elastic, 0.02);
  EXPECT_NEAR(visc, 0.02 * 1e-4, 1e-18);  // only the applied part (−0.02 N) does work
}

TEST(Tangential, LoadUnloadReverseByHand) {
  ContactState s;
  double slip_energy = 0.0;
  const double du = 1e-8;  // m per step along +x
  ContactResult r;
  for (int k = 0; k < 50; ++k) r = evaluate(kP, s, frame_motion(kUn, 0, {du, 0, 0}, {}));
  EXPECT_NEAR(r.F_s.x, -kP.K_s * 50 * du, 1e-15);  // elastic: −K_s u_s, opposing i's motion
  EXPECT_FALSE(r.sliding);
  for (int k = 0; k < 50; ++k) {
    r = evaluate(kP, s, frame_motion(kUn, 0, {du, 0, 0}, {}));
    slip_energy += r.dissipated.D_s;
  }
  // u_s = 1e-6 m > slip displacement μF_n/K_s = 7.5e-7 m: at the cap, 2.5e-7 m of sliding
  EXPECT_TRUE(r.sliding);
  EXPECT_NEAR(r.F_s.x, -0.01, 1e-15);
  EXPECT_NEAR(slip_energy, 0.01 * 2.5e-7, 1e-9 * 0.01 * 2.5e-7 + 1e-20);
  // reverse: immediately elastic again, F rises by K_s du per step
  r = evaluate(kP, s, frame_motion(kUn, 0, {-du, 0, 0}, {}));
  EXPECT_FALSE(r.sliding);
  EXPECT_NEAR(r.F_s.x, -0.01 + kP.K_s * du, 1e-15);
  // 199 more reverse steps (2e-6 m in all): crosses zero and reaches the opposite cap
  for (int k = 0; k < 199; ++k) r = evaluate(kP, s, frame_motion(kUn, 0, {-du, 0, 0}, {}));
  EXPECT_TRUE(r.sliding);
  EXPECT_NEAR(r.F_s.x, 0.01, 1e-15);
  EXPECT_EQ(r.F_s.y, 0.0);
  EXPECT_EQ(r.F_s.z, 0.0);
}

TEST(Rolling, LoadUnloadReverseByHand) {
  ContactState s;
  const double dth = 1e-3;  // rad per step about +y
  ContactResult r;
  for (int k = 0; k < 50; ++k) r = evaluate(kP, s, frame_motion(kUn, 0, {}, {0, dth, 0}));
  EXPECT_NEAR(r.M_r.y, -kP.K_r * 0.05, 1e-20);
  EXPECT_FALSE(r.rolling);
  // θ_r* = cap/K_r = 3.15e-7/4.5e-6 = 0.07 rad; go to 0.1 rad
  double d = 0.0;
  for (int k = 0; k < 50; ++k) {
    r = evaluate(kP, s, frame_motion(kUn, 0, {}, {0, dth, 0}));
    d += r.dissipated.D_r;
  }
  EXPECT_TRUE(r.rolling);
  EXPECT_NEAR(r.M_r.y, -3.15e-7, 1e-20);
  EXPECT_NEAR(d, 3.15e-7 * 0.03, 1e-16);  // cap × plastic rotation 0.03 rad
  EXPECT_EQ(r.M_t, 0.0);                  // rolling does not twist
  for (int k = 0; k < 200; ++k) r = evaluate(kP, s, frame_motion(kUn, 0, {}, {0, -dth, 0}));
  EXPECT_TRUE(r.rolling);
  EXPECT_NEAR(r.M_r.y, 3.15e-7, 1e-20);
  // torque on i is exactly the rolling moment (no tangential force here)
  EXPECT_NEAR(r.torque_i.y, 3.15e-7, 1e-20);
  EXPECT_NEAR(r.torque_j.y, -3.15e-7, 1e-20);
}

TEST(Twisting, BothSignsByHand) {
  for (double sign : {1.0, -1.0}) {
    ContactState s;
    const double dth = sign * 1e-3;  // rad per step about n
    ContactResult r;
    for (int k = 0; k < 20; ++k) r = evaluate(kP, s, frame_motion(kUn, 0, {}, {0, 0, dth}));
    EXPECT_NEAR(r.M_t, -kP.K_t * 20 * dth, 1e-20);  // signed, opposing the twist
    EXPECT_FALSE(r.twisting);
    // θ_t* = 1.95e-7 / 6e-6 = 0.0325 rad
    for (int k = 0; k < 30; ++k) r = evaluate(kP, s, frame_motion(kUn, 0, {}, {0, 0, dth}));
    EXPECT_TRUE(r.twisting);
    EXPECT_NEAR(r.M_t, -sign * 1.95e-7, 1e-20);
    EXPECT_NEAR(r.torque_i.z, -sign * 1.95e-7, 1e-20);
    EXPECT_EQ(norm(r.M_r), 0.0);
    for (int k = 0; k < 100; ++k) r = evaluate(kP, s, frame_motion(kUn, 0, {}, {0, 0, -dth}));
    EXPECT_NEAR(r.M_t, sign * 1.95e-7, 1e-20);
  }
}

TEST(Tangential, CircularPathStaysOnTheVectorCap) {
  // A circular tangential path of radius 1e-5 m (≫ slip displacement): after the first
  // quarter the force sits on the cap |F_s| = μ F_n, never above it, pointing against the
  // motion; a per-component cap would give |F_s| up to √2 μ F_n.
  ContactState s;
  const int n = 2000;
  const double a = 1e-5, dphi = 2.0 * 3.141592653589793 / n;
  double max_norm = 0.0;
  for (int k = 0; k < 2 * n; ++k) {
    const double phi = k * dphi;
    const Vec3 du{-a * std::sin(phi) * dphi, a * std::cos(phi) * dphi, 0.0};
    const ContactResult r = evaluate(kP, s, frame_motion(kUn, 0, du, {}));
    max_norm = std::max(max_norm, norm(r.F_s));
    if (k > n / 4) {
      EXPECT_TRUE(r.sliding);
      EXPECT_NEAR(norm(r.F_s), 0.01, 1e-14);
      EXPECT_LT(dot(r.F_s, du), 0.0);
    }
  }
  EXPECT_LE(max_norm, 0.01 * (1 + 1e-15));
}

TEST(Limits, FollowAFallingNormalForce) {
  ContactState s;
  // bring all three to their limits at u_n = 1 µm
  for (int k = 0; k < 200; ++k)
    evaluate(kP, s, frame_motion(kUn, 0, {1e-8, 0, 0}, {0, 1e-3, 1e-3}));
  ASSERT_NEAR(norm(s.F_s), 0.01, 1e-15);
  // unload the normal spring to half: every cap halves, the stored values are clipped and
  // the clipping is dissipated as cap_new (|F_old| − cap_new)/K
  const ContactResult r = evaluate(kP, s, frame_motion(0.5 * kUn, -0.5 * kUn, {}, {}));
  EXPECT_NEAR(r.F_n_elastic, 0.01, 1e-15);
  EXPECT_TRUE(r.sliding && r.rolling && r.twisting);
  EXPECT_NEAR(norm(r.F_s), 0.005, 1e-15);
  EXPECT_NEAR(norm(r.M_r), 3.15e-7 / 2, 1e-20);
  EXPECT_NEAR(std::abs(r.M_t), 1.95e-7 / 2, 1e-20);
  EXPECT_NEAR(r.dissipated.D_s, 0.005 * 0.005 / kP.K_s, 1e-18);
  EXPECT_NEAR(r.dissipated.D_r, (3.15e-7 / 2) * (3.15e-7 / 2) / kP.K_r, 1e-16);
  EXPECT_NEAR(r.dissipated.D_t, (1.95e-7 / 2) * (1.95e-7 / 2) / kP.K_t, 1e-16);
}

TEST(Dashpots, ActiveWhileElasticOffAtTheLimit) {
  ModelParams m = paper_model(0.3);
  m.c_n = 4.0;
  m.c_s = 2.0;
  const ContactParams p = sphere_sphere_params(m, 1e-4, 1e-4);
  const double dt = 1e-2, du = 1e-8, dth = 1e-3;
  ContactState s;
  ContactResult r = evaluate(p, s, frame_motion(kUn, 0, {du, 0, 0}, {0, dth, dth}, dt));
  EXPECT_FALSE(r.sliding || r.rolling || r.twisting);
  EXPECT_NEAR(r.F_s.x, -p.K_s * du - p.c_s * du / dt, 1e-15);
  EXPECT_NEAR(r.M_r.y, -p.K_r * dth - p.c_r * dth / dt, 1e-20);
  EXPECT_NEAR(r.M_t, -p.K_t * dth - p.c_t * dth / dt, 1e-20);
  EXPECT_GT(r.dissipated.D_visc, 0.0);
  for (int k = 0; k < 300; ++k)
    r = evaluate(p, s, frame_motion(kUn, 0, {du, 0, 0}, {0, dth, dth}, dt));
  EXPECT_TRUE(r.sliding && r.rolling && r.twisting);
  EXPECT_DOUBLE_EQ(r.F_s.x, -0.01);  // exactly the cap: no dashpot at the limit
  EXPECT_DOUBLE_EQ(r.M_r.y, -p.roll_cap_per_Fn * 0.02);
  EXPECT_DOUBLE_EQ(r.M_t, -p.twist_cap_per_Fn * 0.02);
  EXPECT_EQ(r.dissipated.D_visc, 0.0);  // no normal motion and all dashpots off
}
