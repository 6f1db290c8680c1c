// Hand-worked values of the per-contact parameters (Table 1, Eqs. 34–35).
#include <gtest/gtest.h>

#include <cmath>

#include "contact/model.hpp"
#include "contact/params.hpp"
#include "core/pack.hpp"

using namespace granlab::contact;

namespace {
ModelParams paper(double beta) {
  ModelParams m;  // E = 100 MPa, ξ = 1.5, μ = 0.5, ζ_c = 2.1
  m.beta = beta;
  return m;
}
}  // namespace

TEST(Params, EqualSpheresByHand) {
  // r_i = r_j = 0.1 mm: r̄ = 0.1 mm, K_n = 2 r̄ E = 2e4 N/m, K_s = 2e4/1.5 N/m,
  // R = 0.3 r̄ = 3e-5 m, K_r = ¼ K_n R² = 4.5e-6, K_t = ½ K_s R² = 6e-6 N m/rad.
  const ContactParams p = sphere_sphere_params(paper(0.3), 1e-4, 1e-4);
  EXPECT_DOUBLE_EQ(p.r_bar, 1e-4);
  EXPECT_DOUBLE_EQ(p.R, 3e-5);
  EXPECT_DOUBLE_EQ(p.K_n, 2e4);
  EXPECT_DOUBLE_EQ(p.K_s, 2e4 / 1.5);
  EXPECT_NEAR(p.K_r, 4.5e-6, 1e-18);
  EXPECT_NEAR(p.K_t, 6.0e-6, 1e-18);
  // caps per unit F_n: ζ_c R/4 = 2.1 × 3e-5 / 4, 0.65 μ R = 0.65 × 0.5 × 3e-5
  EXPECT_NEAR(p.roll_cap_per_Fn, 1.575e-5, 1e-18);
  EXPECT_NEAR(p.twist_cap_per_Fn, 9.75e-6, 1e-18);
  EXPECT_DOUBLE_EQ(p.mu, 0.5);
}

TEST(Params, CommonRadiusIsHarmonicNotHalved) {
  // r_i = 0.1 mm, r_j = 0.15 mm: r̄ = 2 × 0.1 × 0.15 / 0.25 = 0.12 mm (Eq. 35).
  const ContactParams p = sphere_sphere_params(paper(0.5), 1e-4, 1.5e-4);
  EXPECT_NEAR(p.r_bar, 1.2e-4, 1e-18);
  EXPECT_NEAR(p.R, 6e-5, 1e-18);
  EXPECT_NEAR(p.K_n, 2.4e4, 1e-9);
  // the stiffness ratio is K_n / K_s = ξ, not inverted
  EXPECT_NEAR(p.K_n / p.K_s, 1.5, 1e-15);
  EXPECT_DOUBLE_EQ(sphere_sphere_params(paper(0.5), 1.5e-4, 1e-4).K_n, p.K_n);
}

TEST(Params, BetaZeroIsTheLinearModel) {
  const ContactParams p = sphere_sphere_params(paper(0.0), 1e-4, 1e-4);
  EXPECT_EQ(p.K_r, 0.0);
  EXPECT_EQ(p.K_t, 0.0);
  EXPECT_GT(p.K_s, 0.0);
}

TEST(Params, VariantsAreIndependent) {
  ModelParams m = paper(0.3);
  m.rolling = false;  // twisting only: twisting must NOT be disabled with rolling
  ContactParams p = sphere_sphere_params(m, 1e-4, 1e-4);
  EXPECT_EQ(p.K_r, 0.0);
  EXPECT_NEAR(p.K_t, 6.0e-6, 1e-18);
  m.rolling = true;
  m.twisting = false;  // rolling only
  p = sphere_sphere_params(m, 1e-4, 1e-4);
  EXPECT_NEAR(p.K_r, 4.5e-6, 1e-18);
  EXPECT_EQ(p.K_t, 0.0);
  m.twisting = true;
  m.equal_stiffness = true;  // K_r = K_t = ¼ K_n R² (Fig. 19)
  p = sphere_sphere_params(m, 1e-4, 1e-4);
  EXPECT_NEAR(p.K_r, 4.5e-6, 1e-18);
  EXPECT_NEAR(p.K_t, 4.5e-6, 1e-18);
}

TEST(Params, DampingRows) {
  ModelParams m = paper(0.3);
  m.c_n = 2.0;
  m.c_s = 1.0;
  const ContactParams p = sphere_sphere_params(m, 1e-4, 1e-4);
  EXPECT_NEAR(p.c_r, 0.25 * 9e-10 * 2.0, 1e-24);  // c_r = ¼ R² c_n
  EXPECT_NEAR(p.c_t, 0.5 * 9e-10 * 1.0, 1e-24);   // c_t = ½ R² c_s
}

TEST(Params, WallIsASphereOfInfiniteRadius) {
  // r̄ → 2 r_i: K_n = 2 (2 r_i) E = 4e4 N/m for r_i = 0.1 mm; frictionless by default.
  const ContactParams p = sphere_wall_params(paper(0.3), WallModel{}, 1e-4);
  EXPECT_DOUBLE_EQ(p.r_bar, 2e-4);
  EXPECT_DOUBLE_EQ(p.K_n, 4e4);
  EXPECT_EQ(p.K_s, 0.0);
  EXPECT_EQ(p.K_r, 0.0);
  EXPECT_EQ(p.K_t, 0.0);
  WallModel w;
  w.K_n = 1e3;
  w.mu = 0.3;
  w.rolling = true;
  w.twisting = true;
  const ContactParams q = sphere_wall_params(paper(0.3), w, 1e-4);
  EXPECT_DOUBLE_EQ(q.K_n, 1e3);
  EXPECT_DOUBLE_EQ(q.K_s, 1e3 / 1.5);
  EXPECT_DOUBLE_EQ(q.mu, 0.3);
  EXPECT_NEAR(q.R, 6e-5, 1e-18);
  EXPECT_NEAR(q.K_r, 0.25 * 1e3 * 36e-10, 1e-18);
}

TEST(Params, RestitutionDamping) {
  // η = 1: no damping. η = e^−π: |ln η| = π, so c_n = 2 √(K m) π / √(2π²) = √2 √(K m).
  EXPECT_DOUBLE_EQ(normal_damping_from_restitution(1.0, 2e4, 1e-3), 0.0);
  EXPECT_NEAR(normal_damping_from_restitution(std::exp(-M_PI), 2e4, 1e-3),
              std::sqrt(2.0) * std::sqrt(20.0), 1e-12);
}

// The springs of a pack of contacts, derived from the radii lane by lane (the engine's pair
// pass), are the bits of sphere_sphere_params for each lane's radii, in every model variant.
namespace {
template <int W>
void expect_pack_springs_are_the_one_contact_bits(const ModelParams& m) {
  const auto ri = granlab::Pack<W>::from_lanes([](int l) { return 1e-4 * (1.0 + 0.137 * l); });
  const auto rj = granlab::Pack<W>::from_lanes([](int l) { return 1.3e-4 / (1.0 + 0.071 * l); });
  const BasicContactParams<granlab::Pack<W>> q = sphere_sphere_springs(m, ri, rj);
  for (int l = 0; l < W; ++l) {
    const ContactParams p = sphere_sphere_params(m, ri[l], rj[l]);
    EXPECT_EQ(q.r_bar[l], p.r_bar) << "lane " << l;
    EXPECT_EQ(q.R[l], p.R) << "lane " << l;
    for_each_spring_param([&](auto field) { EXPECT_EQ(field(q)[l], field(p)) << "lane " << l; });
    EXPECT_EQ(q.c_n[l], 0.0);  // the dashpots are not derived here
  }
}
void expect_pack_springs_in_every_variant(int beta_percent) {
  ModelParams m = paper(beta_percent / 100.0);
  m.c_n = 2e-3;
  m.c_s = 1e-3;
  for (int variant = 0; variant < 4; ++variant) {
    m.rolling = variant != 1;
    m.twisting = variant != 2;
    m.equal_stiffness = variant == 3;
    expect_pack_springs_are_the_one_contact_bits<4>(m);
    expect_pack_springs_are_the_one_contact_bits<8>(m);
  }
}
}  // namespace

TEST(Params, PackSpringsAreTheOneContactBitsLaneByLane) {
  expect_pack_springs_in_every_variant(30);
  expect_pack_springs_in_every_variant(50);
  expect_pack_springs_in_every_variant(0);  // no disc: no rolling or twisting springs
}
