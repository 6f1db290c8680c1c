// Bit-identical results: 1 vs 2 threads, repeats, ledger on/off, Morton re-sorting on/off, the
// pair table's layout (candidate sets, their order and the rebuilds, by the skin).

#include <gtest/gtest.h>
#include <omp.h>

#include "assembly.hpp"
#include "core/parallel.hpp"
#include "contact/model.hpp"

namespace granlab::engine {
namespace {

using testing::Snapshot;
using walls::WallId;

struct Outcome {
  Snapshot snap;
  std::array<Vec3, walls::kWallCount> wall_force;
  std::array<double, walls::kWallCount> wall_pos;
  std::int64_t builds = 0;
  bool sorted = false;  // the memory order differs from the id order at the end
  EnergyLedger ledger;
};

// A busy scenario: 343 spheres with random motion, all mechanisms on, two servo walls, two
// moving walls, one periodic axis (y), small skin so that the lists are rebuilt often.
// alpha < 0: the config's local damping throughout; else alpha for the first third, none for
// the second, alpha again for the last (the undamped path skips the damping terms).
Outcome scenario(int threads, bool ledger, int sort_every, std::int64_t steps = 300,
                 double alpha = -1.0, double skin = 2e-6, int edge = 7) {
  omp_set_num_threads(threads);
  parallel_min_items() = 0;  // parallel regions even for this small system
  testing::Lattice L;
  L.nx = L.ny = L.nz = edge;
  L.spacing = 2.02e-4;
  L.speed = 5e-5;
  L.spin = 0.5;
  auto [ps, box] = testing::make_lattice(L, {false, true, false});
  SimulationConfig cfg = testing::lab_config();
  cfg.model.c_n = contact::normal_damping_from_restitution(0.8, 2e4, 50.0);
  cfg.wall_model.mu = 0.2;
  cfg.ledger = ledger;
  cfg.sort_every = sort_every;
  cfg.skin = skin;
  Simulation sim(std::move(ps), box, cfg);
  sim.set_wall_servo(WallId::x_lo, 5e4);
  sim.set_wall_servo(WallId::x_hi, 5e4);
  sim.set_wall_velocity(WallId::z_lo, 2e-5);
  sim.set_wall_velocity(WallId::z_hi, -2e-5);
  if (alpha < 0.0) {
    sim.step(steps);
  } else {
    sim.set_local_damping(alpha);
    sim.step(steps / 3);
    sim.set_local_damping(0.0);
    sim.step(steps / 3);
    sim.set_local_damping(alpha);
    sim.step(steps - 2 * (steps / 3));
  }
  Outcome r;
  r.snap = testing::snapshot(sim);
  for (int w = 0; w < walls::kWallCount; ++w) {
    r.wall_force[w] = sim.wall(static_cast<WallId>(w)).force;
    r.wall_pos[w] = sim.wall(static_cast<WallId>(w)).position;
  }
  r.builds = sim.neighbour_builds();
  for (std::size_t i = 0; i < sim.particles().size(); ++i) r.sorted |= sim.particles().id[i] != i;
  r.ledger = sim.ledger();
  omp_set_num_threads(2);
  parallel_min_items() = 4096;
  return r;
}

TEST(Determinism, OneAndTwoThreadsGiveIdenticalBits) {
  const Outcome a = scenario(1, true, 20);
  const Outcome b = scenario(2, true, 20);
  EXPECT_GT(a.builds, 3);
  EXPECT_TRUE(testing::identical(a.snap, b.snap));
  EXPECT_EQ(a.wall_force, b.wall_force);
  EXPECT_EQ(a.wall_pos, b.wall_pos);
  EXPECT_EQ(a.ledger.W, b.ledger.W);
  EXPECT_EQ(a.ledger.D_damp, b.ledger.D_damp);
  EXPECT_EQ(a.ledger.elastic.total(), b.ledger.elastic.total());
}

TEST(Determinism, ThreeThreadsOverManyBlocksGiveTheBitsOfOne) {
  // 2197 spheres: 9 blocks of particles and several of pairs, so that each thread of two or
  // three sums blocks whose pairs it evaluated itself and blocks whose pairs another thread
  // evaluated (contacts_and_forces), with the shares moving from step to step.
  const Outcome a = scenario(1, true, 20, 150, -1.0, 2e-6, 13);
  const Outcome b = scenario(2, true, 20, 150, -1.0, 2e-6, 13);
  const Outcome c = scenario(3, true, 20, 150, -1.0, 2e-6, 13);
  EXPECT_GT(a.builds, 1);
  EXPECT_TRUE(testing::identical(a.snap, b.snap));
  EXPECT_TRUE(testing::identical(a.snap, c.snap));
  EXPECT_EQ(a.wall_force, c.wall_force);
  EXPECT_EQ(a.ledger.W, c.ledger.W);
  EXPECT_EQ(a.ledger.D_damp, c.ledger.D_damp);
  EXPECT_EQ(a.ledger.elastic.total(), c.ledger.elastic.total());
}

TEST(Determinism, RepeatGivesIdenticalBits) {
  const Outcome a = scenario(2, true, 20);
  const Outcome b = scenario(2, true, 20);
  EXPECT_TRUE(testing::identical(a.snap, b.snap));
  EXPECT_EQ(a.wall_force, b.wall_force);
}

TEST(Determinism, LedgerOnOrOffGivesTheSameTrajectory) {
  const Outcome on = scenario(2, true, 20);
  const Outcome off = scenario(2, false, 20);
  EXPECT_TRUE(testing::identical(on.snap, off.snap));
  EXPECT_EQ(on.wall_pos, off.wall_pos);
  EXPECT_EQ(off.ledger.D_damp, 0.0);  // it really was off
}

TEST(Determinism, UndampedStepsGiveTheSameTrajectoryWithTheLedgerOnOrOff) {
  // Without the ledger an undamped step neither computes nor adds the damping terms; with it,
  // they are computed (±0): the trajectories must still agree to the bit, at 1 and 2 threads.
  const Outcome on = scenario(2, true, 20, 300, 0.3);
  const Outcome off = scenario(2, false, 20, 300, 0.3);
  const Outcome off1 = scenario(1, false, 20, 300, 0.3);
  EXPECT_TRUE(testing::identical(on.snap, off.snap));
  EXPECT_TRUE(testing::identical(off.snap, off1.snap));
  EXPECT_EQ(on.wall_pos, off.wall_pos);
  const Outcome damped = scenario(2, false, 20, 300, 0.3 + 0.1);
  EXPECT_FALSE(testing::identical(damped.snap, off.snap));  // the damping did act
}

TEST(Determinism, ReSortingParticlesDoesNotChangeResults) {
  const Outcome sorted = scenario(2, true, 1);    // Morton re-sort at every rebuild
  const Outcome unsorted = scenario(2, true, 0);  // never
  EXPECT_TRUE(sorted.sorted);
  EXPECT_FALSE(unsorted.sorted);
  EXPECT_TRUE(testing::identical(sorted.snap, unsorted.snap));
  EXPECT_EQ(sorted.wall_force, unsorted.wall_force);
  EXPECT_EQ(sorted.wall_pos, unsorted.wall_pos);
  // The ledger sums run in memory order: equal to rounding.
  EXPECT_NEAR(sorted.ledger.elastic.total(), unsorted.ledger.elastic.total(),
              1e-12 * unsorted.ledger.elastic.total());
}

TEST(Determinism, TheTableLayoutAndItsRebuildsDoNotChangeResults) {
  // A ten times larger skin: other candidates (twice as many), in another order in the table's
  // blocks (overlapping pairs first), rebuilt at other steps, re-sorted at other builds. Every
  // contact and every per-particle sum (by partner id) is the same, so the trajectory is too.
  const Outcome fine = scenario(2, true, 1);
  const Outcome wide = scenario(2, true, 1, 300, -1.0, 2e-5);
  const Outcome wide1 = scenario(1, true, 1, 300, -1.0, 2e-5);
  EXPECT_GT(fine.builds, 3 * wide.builds);
  EXPECT_GE(wide.builds, 1);
  EXPECT_TRUE(testing::identical(fine.snap, wide.snap));
  EXPECT_TRUE(testing::identical(wide.snap, wide1.snap));
  EXPECT_EQ(fine.wall_force, wide.wall_force);
  EXPECT_EQ(fine.wall_pos, wide.wall_pos);
  EXPECT_EQ(wide.ledger.elastic.total(), wide1.ledger.elastic.total());
  // The ledger sums run in table order: equal to rounding.
  EXPECT_NEAR(fine.ledger.elastic.total(), wide.ledger.elastic.total(),
              1e-12 * fine.ledger.elastic.total());
}

}  // namespace
}  // namespace granlab::engine
