// Energy: conservation without dissipation; the ledger's balance with every mechanism on.

#include <gtest/gtest.h>

#include <cmath>

#include "assembly.hpp"
#include "contact/model.hpp"

namespace granlab::engine {
namespace {

using testing::Lattice;
using walls::WallId;

TEST(Energy, BouncingAssemblyConservesEnergyWithoutDissipation) {
  // 64 spheres with random velocities in a closed box of fixed frictionless walls; normal
  // springs only (μ = 0, β = 0), no damping. Total energy E_k + E_e must stay within the
  // Verlet fluctuation O((ω Δt)²) ≈ 1e-4 at Δt = T_contact / 170 and not drift.
  Lattice L;
  L.nx = L.ny = L.nz = 4;
  L.spacing = 2.05e-4;
  L.spread = 0.05;
  L.speed = 1e-4;
  L.spin = 1.0;
  auto [ps, box] = testing::make_lattice(L);
  SimulationConfig cfg;
  cfg.dt = 1e-3;
  cfg.model.mu = 0.0;
  cfg.model.beta = 0.0;
  cfg.local_damping = 0.0;
  Simulation sim(std::move(ps), box, cfg);
  const double E0 = sim.ledger().E_k() + sim.ledger().elastic.total();
  double worst = 0.0;
  std::size_t contacts_seen = 0;
  for (int s = 0; s < 40; ++s) {
    sim.step(50);
    const double E = sim.ledger().E_k() + sim.ledger().elastic.total();
    worst = std::max(worst, std::abs(E - E0) / E0);
    contacts_seen += sim.contact_count() + sim.wall_contact_count();
  }
  EXPECT_GT(contacts_seen, 100u);  // it really is colliding
  EXPECT_LT(worst, 1e-3);
  RecordProperty("max_relative_energy_drift", std::to_string(worst));
  EXPECT_LT(sim.ledger().balance_error(), 1e-3);
}

TEST(Energy, TheWorkOfGravityIsWhatAFallingSphereGains) {
  // One free sphere falling from rest for 2000 steps of Δt = 1e-5 s under g = 9.81 m/s²:
  // with velocity Verlet under a constant force, each step's W_g = m g·Δx (Δx = the half-step
  // velocity times Δt) equals its ΔE_k exactly in exact arithmetic; after t = 0.02 s both are
  // ½ m (g t)² (by hand: v = 0.1962 m/s).
  SimulationConfig cfg;
  cfg.dt = 1e-5;
  cfg.gravity = {0.0, 0.0, -9.81};
  cfg.local_damping = 0.0;
  cfg.wall_enabled = {false, false, false, false, false, false};
  ParticleSet ps;
  ps.add_particle({0.0, 0.0, 0.0}, 1e-4, 2650.0);
  const double m = ps.mass[0];
  Simulation sim(std::move(ps), Box{{-1e-2, -1e-2, -1e-2}, {1e-2, 1e-2, 1e-2}, {}}, cfg);
  sim.step(2000);
  const EnergyLedger& e = sim.ledger();
  const double t = 2000 * cfg.dt, expected = 0.5 * m * (9.81 * t) * (9.81 * t);
  EXPECT_NEAR(e.W_g, expected, 1e-9 * expected);
  EXPECT_NEAR(e.E_k() - e.E_k_start, e.W_g, 1e-12 * expected);
  EXPECT_LT(std::abs(e.balance_error()), 1e-12);
}

TEST(Energy, BalanceClosesInACompressionWithAllMechanisms) {
  // 216 spheres, friction, rolling and twisting (β = 0.3), dashpots, local damping, wall
  // friction and wall rolling; all six walls move inward. |W − (ΔE_e + D_p + D_d + D_v + ΔE_k)|
  // must stay below 1 % of W.
  Lattice L;
  L.nx = L.ny = L.nz = 6;
  L.spacing = 2.02e-4;
  L.spread = 0.05;
  L.speed = 2e-5;
  L.spin = 0.2;
  auto [ps, box] = testing::make_lattice(L);
  SimulationConfig cfg = testing::lab_config();
  const double K = 2.0 * L.radius * cfg.model.E;
  cfg.model.c_n = contact::normal_damping_from_restitution(0.7, K, 0.5 * ps.mass[0]);
  cfg.model.c_s = cfg.model.c_n / cfg.model.xi;
  cfg.wall_model.mu = 0.3;
  cfg.wall_model.rolling = true;
  cfg.wall_model.twisting = true;
  Simulation sim(std::move(ps), box, cfg);
  for (int w = 0; w < walls::kWallCount; ++w)
    sim.set_wall_velocity(static_cast<WallId>(w), (w % 2 ? -1.0 : 1.0) * 1e-5);
  sim.step(400);  // 3 % strain per axis
  const EnergyLedger& e = sim.ledger();
  EXPECT_GT(e.W, 0.0);
  // Every mechanism did something.
  EXPECT_GT(e.dissipated.D_s, 0.0);
  EXPECT_GT(e.dissipated.D_r, 0.0);
  EXPECT_GT(e.dissipated.D_t, 0.0);
  EXPECT_GT(e.dissipated.D_visc, 0.0);
  EXPECT_GT(e.D_damp, 0.0);
  EXPECT_GT(e.elastic.E_r, 0.0);
  EXPECT_GT(e.elastic.E_t, 0.0);
  EXPECT_LT(e.balance_error(), 0.01);
  RecordProperty("balance_error", std::to_string(e.balance_error()));
  std::printf("W=%.4e dEe=%.4e Dp=%.4e (s %.3e r %.3e t %.3e) Dd=%.4e Dv=%.4e dEk=%.4e err=%.3e\n",
              e.W, e.elastic.total() - e.E_e_start, e.D_p(),
              e.dissipated.D_s, e.dissipated.D_r, e.dissipated.D_t, e.D_damp,
              e.dissipated.D_visc, e.E_k() - e.E_k_start, e.balance_error());
}

}  // namespace
}  // namespace granlab::engine
