// Two spheres, head-on, with a normal dashpot from a restitution coefficient (Eq. 2b).

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "contact/model.hpp"
#include "engine/simulation.hpp"

namespace granlab::engine {
namespace {

// The restitution the linear spring–dashpot gives when the total normal force may not be
// tensile (docs/contact-model.md, "The law, in order"): the oscillator u'' = −ω² u − 2ζω u'
// (u = overlap, starting at u = 0 with u' = v0) separates as soon as K u + c u' = 0, not at
// u = 0. Solved here independently of the engine by bisection on the closed-form solution.
double clipped_restitution(double K, double c, double m_red) {
  const double w0 = std::sqrt(K / m_red), zeta = c / (2.0 * std::sqrt(K * m_red));
  const double wd = w0 * std::sqrt(1.0 - zeta * zeta);
  auto u = [&](double t) { return std::exp(-zeta * w0 * t) * std::sin(wd * t) / wd; };
  auto du = [&](double t) {
    return std::exp(-zeta * w0 * t) * (wd * std::cos(wd * t) - zeta * w0 * std::sin(wd * t)) / wd;
  };
  auto force = [&](double t) { return K * u(t) + c * du(t); };
  double lo = 0.5 * std::numbers::pi / wd, hi = std::numbers::pi / wd;  // force > 0, < 0
  for (int k = 0; k < 200; ++k) {
    const double mid = 0.5 * (lo + hi);
    (force(mid) > 0.0 ? lo : hi) = mid;
  }
  return -du(lo);
}

double measured_restitution(double eta, double* expected_out) {
  ParticleSet ps;
  const double r = 1e-4, rho = 2.655e13, v0 = 1e-4;  // peak overlap ≈ 0.1 r
  ps.add_particle({-1.5e-4, 0, 0}, r, rho, 0, {v0, 0, 0});
  ps.add_particle({1.5e-4, 0, 0}, r, rho, 0, {-v0, 0, 0});
  const double m = ps.mass[0];
  SimulationConfig cfg;
  cfg.model.E = 1e8;
  cfg.model.beta = 0.0;
  cfg.local_damping = 0.0;
  const double K = 2.0 * r * cfg.model.E;  // K_n = 2 r̄ E with r̄ = r
  cfg.model.c_n = contact::normal_damping_from_restitution(eta, K, 0.5 * m);
  const double T = std::numbers::pi * std::sqrt(0.5 * m / K);  // contact duration
  cfg.dt = T / 400.0;
  const Box box{{-1e-3, -1e-3, -1e-3}, {1e-3, 1e-3, 1e-3}, {false, false, false}};
  Simulation sim(std::move(ps), box, cfg);
  const auto steps = static_cast<std::int64_t>((5e-5 / v0 + 2.0 * T) / cfg.dt);
  sim.step(steps);
  EXPECT_EQ(sim.contact_count(), 0u);
  const ParticleSet& p = sim.particles();
  const double v_rel = p.v[p.id[0] == 0 ? 1 : 0].x - p.v[p.id[0] == 0 ? 0 : 1].x;
  *expected_out = clipped_restitution(K, cfg.model.c_n, 0.5 * m);
  return v_rel / (2.0 * v0);
}

TEST(Collision, HeadOnRestitutionMatchesTheDashpotSetting) {
  for (double eta : {0.9, 0.5}) {
    double clipped = 0.0;
    const double e = measured_restitution(eta, &clipped);
    // The engine reproduces the clipped linear dashpot to 0.5 % (time discretisation at
    // Δt = T/400); that model's restitution is within 3 % (η = 0.9) and 12 % (η = 0.5) of the
    // η that Eq. 2b was given, higher because the contact ends before the overlap closes.
    EXPECT_NEAR(e, clipped, 0.005 * clipped) << "eta " << eta;
    EXPECT_GE(clipped, eta);
    EXPECT_LT(clipped, eta * (eta > 0.8 ? 1.03 : 1.12)) << "eta " << eta;
    RecordProperty("restitution_eta_" + std::to_string(eta), std::to_string(e));
  }
}

TEST(Collision, NoDashpotIsPerfectlyElasticAndSymmetric) {
  ParticleSet ps;
  ps.add_particle({-1.05e-4, 2e-5, 0}, 1e-4, 2.655e13, 0, {1e-4, 0, 0});
  ps.add_particle({1.05e-4, -2e-5, 0}, 1e-4, 2.655e13, 0, {-1e-4, 0, 0});
  SimulationConfig cfg;
  cfg.model.beta = 0.0;
  cfg.model.mu = 0.0;
  cfg.local_damping = 0.0;
  cfg.dt = 1e-3;
  Simulation sim(std::move(ps), Box{{-1e-3, -1e-3, -1e-3}, {1e-3, 1e-3, 1e-3}, {}}, cfg);
  const double E0 = sim.ledger().E_k();
  sim.step(600);
  const ParticleSet& p = sim.particles();
  EXPECT_EQ(sim.contact_count(), 0u);
  // The contact starts and ends between steps: an O((Δt/T)²) ≈ 4e-5 energy error.
  EXPECT_NEAR(sim.ledger().E_k() / E0, 1.0, 1e-4);
  // Momentum stays zero: the pair forces are exactly opposite.
  EXPECT_EQ(p.v[0].x + p.v[1].x, 0.0);
  EXPECT_EQ(p.v[0].y + p.v[1].y, 0.0);
}

}  // namespace
}  // namespace granlab::engine
