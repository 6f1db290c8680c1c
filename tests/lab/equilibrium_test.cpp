// The equilibrium criterion of the lab's stages (stages.hpp): an assembly with few or no
// contacts is at rest only when nothing moves; a loaded one when its forces balance.
#include <gtest/gtest.h>

#include "engine/simulation.hpp"
#include "measurements/contact_statistics.hpp"
#include "lab/lab_config.hpp"
#include "lab/sample_state.hpp"
#include "lab/stages.hpp"

using namespace granlab;
using namespace granlab::lab;

namespace {

constexpr double kDt = 1.32e-2, kR = 1e-4, kRho = 2.655e13;

engine::SimulationConfig config() {
  engine::SimulationConfig c;
  c.dt = kDt;
  c.model.E = 1e8;
  c.model.mu = 0.0;
  c.model.beta = 0.0;
  return c;
}

// Two spheres in a 1 mm box, apart (gap 1e-4 m) or overlapping by `overlap` [m], each with
// speed v along ±x.
engine::Simulation pair(double overlap, double v) {
  engine::ParticleSet ps;
  const double half = overlap > 0.0 ? kR - 0.5 * overlap : kR + 0.5e-4;
  ps.add_particle({5e-4 - half, 5e-4, 5e-4}, kR, kRho, 0, {-v, 0, 0});
  ps.add_particle({5e-4 + half, 5e-4, 5e-4}, kR, kRho, 0, {v, 0, 0});
  return engine::Simulation(std::move(ps), Box{{0, 0, 0}, {1e-3, 1e-3, 1e-3}, {}}, config());
}

EquilibriumCriteria criteria(std::int64_t max_steps) {
  EquilibriumCriteria c;
  c.ratio = 1e-2;
  c.stress_scale = 50e3;
  c.motion = 1e-6;
  c.max_steps = max_steps;
  c.check_every = 10;
  return c;
}

}  // namespace

TEST(UnbalancedRatio, AReferenceForceKeepsVanishingContactsFromReadingAsUnbalanced) {
  // by hand: unbalanced |F| 1 and 3 N (mean 2), contact forces 4 N (mean 4)
  const std::vector<Vec3> unbalanced{{1, 0, 0}, {0, 3, 0}};
  const std::vector<Vec3> contacts{{0, 0, 4}};
  EXPECT_DOUBLE_EQ(measurements::unbalanced_force_ratio(unbalanced, contacts, 1.0), 0.5);
  EXPECT_DOUBLE_EQ(measurements::unbalanced_force_ratio(unbalanced, contacts, 10.0), 0.2);
  // no contacts at all: judged against the reference alone
  EXPECT_DOUBLE_EQ(measurements::unbalanced_force_ratio(unbalanced, {}, 8.0), 0.25);
  // the ratio of means alone reads 1e-12 / 1e-12 as 1
  const std::vector<Vec3> tiny_u{{1e-12, 0, 0}};
  const std::vector<Vec3> tiny_c{{1e-12, 0, 0}};
  EXPECT_DOUBLE_EQ(measurements::unbalanced_force_ratio(tiny_u, tiny_c), 1.0);
  EXPECT_DOUBLE_EQ(measurements::unbalanced_force_ratio(tiny_u, tiny_c, 1e-3), 1e-9);
}

TEST(Equilibrium, MotionPerStepIsTheMeanSpeedTimesTheStepOverTheDiameter) {
  const engine::Simulation s = pair(0.0, 2e-6);
  // |v| = 2e-6 m/s for both, no spin: 2e-6 × 1.32e-2 / 2e-4
  EXPECT_NEAR(motion_per_step(s), 2e-6 * kDt / (2 * kR), 1e-20);
  EXPECT_EQ(motion_per_step(pair(0.0, 0.0)), 0.0);
}

TEST(Equilibrium, AContactFreeAssemblyThatMovesIsNotAtRest) {
  // No contacts, no forces: the ratio is 0, but the spheres fly apart — not equilibrium.
  LabSession s(default_lab_config());
  s.set_simulation(pair(0.0, 1e-6));
  ASSERT_EQ(s.sim().contact_count(), 0u);
  EXPECT_EQ(equilibrium_ratio(s.sim(), 50e3), 0.0);
  const StageReport r = equilibrate(s, "test", criteria(200));
  EXPECT_FALSE(r.converged);
  EXPECT_EQ(r.ended, "step limit");
  EXPECT_EQ(r.steps, 200);
}

TEST(Equilibrium, AContactFreeAssemblyAtRestIsInEquilibriumAtOnce) {
  LabSession s(default_lab_config());
  s.set_simulation(pair(0.0, 0.0));
  const StageReport r = equilibrate(s, "test", criteria(200));
  EXPECT_TRUE(r.converged);
  EXPECT_EQ(r.ended, "criteria");
  EXPECT_EQ(r.steps, 0);
  EXPECT_NE(r.criteria.find("motion per step < 1e-06"), std::string::npos) << r.criteria;
}

TEST(Equilibrium, TwoPressedSpheresThatAreFreeToMoveAreUnbalanced) {
  // Overlap 2e-6 m: each carries the whole contact force unbalanced, ratio = 1 (by hand:
  // mean unbalanced F over mean contact force F; F = K_n u_n ≈ 2e4 × 2e-6 = 0.04 N, far above
  // the reference 50 kPa × d² = 2e-3 N).
  LabSession s(default_lab_config());
  s.set_simulation(pair(2e-6, 0.0));
  EXPECT_NEAR(equilibrium_ratio(s.sim(), 50e3), 1.0, 1e-12);
  EXPECT_FALSE(equilibrate(s, "test", criteria(50)).converged);
}

TEST(Equilibrium, AJammedSphereBetweenTwoWallsBalancesAndRests) {
  // One sphere pressed between the x walls (overlap 1e-6 m each side, symmetric): large
  // contact forces, zero resultant, at rest — equilibrium, although it is fully loaded.
  engine::ParticleSet ps;
  ps.add_particle({kR - 1e-6 + 0.0, 5e-4, 5e-4}, kR, kRho);
  engine::Simulation sim(std::move(ps), Box{{0, 0, 0}, {2 * kR - 2e-6, 1e-3, 1e-3}, {}},
                         config());
  LabSession s(default_lab_config());
  s.set_simulation(std::move(sim));
  ASSERT_EQ(s.sim().wall_contact_count(), 2u);
  EXPECT_LT(equilibrium_ratio(s.sim(), 50e3), 1e-9);
  EXPECT_TRUE(equilibrate(s, "test", criteria(50)).converged);
}
