// FIRE relaxation (config.hpp: FireSettings) and affine following of the walls
// (Simulation::set_affine_axis): what each does, worked out by hand, and their determinism.
#include <gtest/gtest.h>
#include <omp.h>

#include <cstdio>
#include <filesystem>

#include "assembly.hpp"
#include "core/error.hpp"
#include "core/parallel.hpp"

namespace granlab::engine {
namespace {

using walls::WallId;

// A lattice compressed so that every neighbour overlaps (spacing < 2 r), frictionless, in a
// box of fixed walls: an over-compressed packing that relaxes to a state of balanced forces.
Simulation squeezed(bool fire, int threads) {
  omp_set_num_threads(threads);
  parallel_min_items() = 0;
  testing::Lattice L;
  L.nx = L.ny = L.nz = 6;
  L.spacing = 1.97e-4;
  L.spread = 0.05;
  auto [ps, box] = testing::make_lattice(L);
  SimulationConfig cfg = testing::lab_config();
  cfg.model.mu = 0.0;
  cfg.model.beta = 0.0;
  cfg.local_damping = fire ? 0.0 : 0.7;
  cfg.fire.enabled = fire;
  return Simulation(std::move(ps), box, cfg);
}

double mean_unbalanced(const Simulation& s) {
  double sum = 0.0;
  for (const Vec3& f : s.particles().force) sum += norm(f);
  return sum / static_cast<double>(s.particles().size());
}

TEST(Fire, ZeroesTheVelocitiesWhenThePowerTurnsNegative) {
  // One free sphere moving against the force of a wall it overlaps: P = F·v < 0 after the
  // step, so FIRE sets v = 0 and restarts its mixing at alpha_start.
  ParticleSet ps;
  ps.add_particle({0.9e-4, 5e-4, 5e-4}, 1e-4, 2.655e13, 0, {-1e-4, 0, 0});
  SimulationConfig cfg = testing::lab_config();
  cfg.local_damping = 0.0;
  cfg.fire.enabled = true;
  Simulation sim(std::move(ps), Box{{0, 0, 0}, {1e-3, 1e-3, 1e-3}, {}}, cfg);
  sim.step(1);
  EXPECT_EQ(sim.particles().v[0], Vec3{});
  EXPECT_EQ(sim.fire_state().freezes, 1);
  EXPECT_EQ(sim.fire_state().alpha, cfg.fire.alpha_start);
  EXPECT_EQ(sim.fire_state().downhill, 0);
}

TEST(Fire, MixesTheVelocityTowardsTheForce) {
  // A sphere pushed by a wall (F along +x) while moving along +x and +y: P > 0, so after the
  // step v ← (1 − a) v + a |v| F/|F| with a = alpha_start; by hand from the step's own v, F.
  ParticleSet ps;
  ps.add_particle({0.9e-4, 5e-4, 5e-4}, 1e-4, 2.655e13, 0, {1e-7, 1e-7, 0});
  SimulationConfig cfg = testing::lab_config();
  cfg.local_damping = 0.0;
  cfg.ledger = true;
  Simulation plain(ParticleSet(ps), Box{{0, 0, 0}, {1e-3, 1e-3, 1e-3}, {}}, cfg);
  cfg.fire.enabled = true;
  Simulation fired(std::move(ps), Box{{0, 0, 0}, {1e-3, 1e-3, 1e-3}, {}}, cfg);
  plain.step(1);
  fired.step(1);
  const Vec3 v = plain.particles().v[0], F = plain.particles().force[0];
  ASSERT_GT(dot(F, v), 0.0);
  const double a = cfg.fire.alpha_start;
  const Vec3 expect = v * (1.0 - a) + F * (a * std::sqrt(norm2(v) / norm2(F)));
  for (int k = 0; k < 3; ++k) EXPECT_DOUBLE_EQ(fired.particles().v[0][k], expect[k]) << k;
  EXPECT_EQ(fired.fire_state().downhill, 1);
  // the kinetic energy it removed is booked as damping: the balance closes as well as that of
  // the plain step (velocity Verlet's own error)
  const EnergyLedger& L = fired.ledger();
  EXPECT_GT(L.D_damp, 0.0);
  EXPECT_NEAR(L.residual(), plain.ledger().residual(), 1e-3 * std::abs(plain.ledger().residual()) + 1e-30);
}

TEST(Fire, RelaxesAnOverCompressedPackingFasterThanLocalDamping) {
  Simulation fire = squeezed(true, 1);
  Simulation damp = squeezed(false, 1);
  const double start = mean_unbalanced(fire);
  ASSERT_GT(start, 0.0);
  fire.step(1500);
  damp.step(1500);
  // In the same number of steps FIRE brings the unbalanced force down by more than two orders
  // of magnitude, and several times further than the damped dynamics (measured: 6.5e-3 of the
  // start against 4.7e-2).
  EXPECT_LT(mean_unbalanced(fire), 1e-2 * start);
  EXPECT_LT(mean_unbalanced(fire), 0.25 * mean_unbalanced(damp));
  EXPECT_GT(fire.fire_state().freezes, 0);
  // the kinetic energy FIRE removes is booked: the balance closes as well as with damping
  EXPECT_LT(fire.ledger().balance_error(), 2.0 * damp.ledger().balance_error() + 1e-6);
  omp_set_num_threads(2);
  parallel_min_items() = 4096;
}

TEST(Fire, SameBitsAtOneAndTwoThreadsAndAcrossACheckpoint) {
  Simulation a = squeezed(true, 1);
  a.step(400);
  Simulation b = squeezed(true, 2);
  b.step(200);
  const auto file = std::filesystem::temp_directory_path() / "granlab_fire_checkpoint.bin";
  b.save(file.string());
  Simulation c = Simulation::restore(file.string());
  std::filesystem::remove(file);
  c.step(200);
  EXPECT_TRUE(testing::identical(testing::snapshot(a), testing::snapshot(c)));
  EXPECT_EQ(a.fire_state().alpha, c.fire_state().alpha);
  EXPECT_EQ(a.fire_state().freezes, c.fire_state().freezes);
  omp_set_num_threads(2);
  parallel_min_items() = 4096;
}

TEST(AffineAxis, ParticlesFollowTheWallsHomogeneously) {
  // Two spheres at 1/4 and 3/4 of the height; the top wall moves down by 10 % in one step
  // (prescribed velocity); with affine following on z their heights scale by 0.9 from the
  // bottom wall (plus their own v Δt = 0), x and y untouched.
  ParticleSet ps;
  ps.add_particle({3e-4, 5e-4, 2.5e-4}, 1e-4, 2.655e13);
  ps.add_particle({7e-4, 5e-4, 7.5e-4}, 1e-4, 2.655e13);
  SimulationConfig cfg = testing::lab_config();
  Simulation sim(std::move(ps), Box{{0, 0, 0}, {1e-3, 1e-3, 1e-3}, {}}, cfg);
  sim.set_affine_axis(2);
  sim.set_wall_velocity(WallId::z_hi, -1e-4 / cfg.dt);
  sim.step(1);
  EXPECT_NEAR(sim.wall(WallId::z_hi).position, 0.9e-3, 1e-15);
  const auto snap = testing::snapshot(sim);
  EXPECT_NEAR(snap.x[0].z, 0.9 * 2.5e-4, 1e-15);
  EXPECT_NEAR(snap.x[1].z, 0.9 * 7.5e-4, 1e-15);
  EXPECT_EQ(snap.x[0].x, 3e-4);
  EXPECT_EQ(snap.x[1].y, 5e-4);
  // off again: the wall moves alone
  sim.set_affine_axis(-1);
  sim.step(1);
  EXPECT_NEAR(testing::snapshot(sim).x[1].z, 0.9 * 7.5e-4, 1e-15);
  EXPECT_THROW(sim.set_affine_axis(3), Error);
}

}  // namespace
}  // namespace granlab::engine
