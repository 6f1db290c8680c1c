// A sphere rolling on a wall under gravity: rolling resistance (β > 0, wall rolling on) brings
// it to rest; with β = 0 it keeps rolling (no slip, no resistance).

#include <gtest/gtest.h>

#include <cmath>

#include "contact/model.hpp"
#include "engine/simulation.hpp"

namespace granlab::engine {
namespace {

struct Rolled {
  double v_end = 0.0;   // |v| at the end [m/s]
  double w_end = 0.0;   // |ω| at the end [rad/s]
};

// Sphere r = 1e-4 m, ρ = 2650 kg/m³ (no density scaling here: real gravity), on the floor
// at its equilibrium overlap, rolling without slip at v0 = 1e-2 m/s along x.
Rolled roll(double beta, std::int64_t steps) {
  const double r = 1e-4, rho = 2650.0, v0 = 1e-2, g = 9.81;
  SimulationConfig cfg;
  cfg.model.E = 1e6;
  cfg.model.beta = beta;
  cfg.model.mu = 0.5;
  cfg.wall_model.mu = 0.5;
  cfg.wall_model.rolling = true;
  cfg.local_damping = 0.0;
  cfg.gravity = {0, 0, -g};
  cfg.dt = 1e-6;
  cfg.wall_enabled = {false, false, false, false, true, false};  // the floor only
  ParticleSet probe;
  probe.add_particle({}, r, rho);
  const double m = probe.mass[0];
  const double K = 2.0 * (2.0 * r) * cfg.model.E;  // wall: r̄ = 2 r
  cfg.model.c_n = contact::normal_damping_from_restitution(0.3, K, m);
  ParticleSet ps;
  // ω_y = v/r rolls without slip on a floor below (contact point at rest).
  ps.add_particle({0, 0, r - m * g / K}, r, rho, 0, {v0, 0, 0}, {0, v0 / r, 0});
  Simulation sim(std::move(ps), Box{{-1e-3, -1e-3, 0}, {1e-3, 1e-3, 1e-3}, {}}, cfg);
  sim.step(steps);
  EXPECT_EQ(sim.wall_contact_count(), 1u);
  return {norm(sim.particles().v[0]), norm(sim.particles().w[0])};
}

TEST(Rolling, RollingResistanceStopsASphereOnAWall) {
  // Plastic rolling moment ζ_c F_n R / 4 with R = β 2r decelerates the rolling sphere at
  // a = 5 M/(7 m r) = 0.375 g for β = 0.5: v0 = 1e-2 m/s stops after 2.7e-3 s (2700 steps);
  // the remaining elastic rocking is damped by the rolling dashpot c_r = ¼ R² c_n.
  const Rolled res = roll(0.5, 20000);
  EXPECT_LT(res.v_end, 1e-4 * 1e-2);
  EXPECT_LT(res.w_end * 1e-4, 1e-4 * 1e-2);
}

TEST(Rolling, WithoutRollingResistanceItKeepsRolling) {
  const Rolled res = roll(0.0, 20000);
  EXPECT_NEAR(res.v_end, 1e-2, 1e-4);          // within 1 % of v0 after 0.02 s
  EXPECT_NEAR(res.w_end * 1e-4, 1e-2, 1e-4);   // still rolling without slip
}

}  // namespace
}  // namespace granlab::engine
