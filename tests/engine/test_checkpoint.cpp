// Save / restore: a restarted run continues bit-identically.

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "assembly.hpp"
#include "core/error.hpp"

namespace granlab::engine {
namespace {

using walls::WallId;

Simulation make() {
  testing::Lattice L;
  L.nx = L.ny = L.nz = 6;
  L.spacing = 2.02e-4;
  L.speed = 5e-5;
  L.spin = 0.5;
  auto [ps, box] = testing::make_lattice(L, {true, false, false});
  SimulationConfig cfg = testing::lab_config();
  cfg.wall_model.mu = 0.3;
  cfg.wall_model.rolling = true;
  cfg.skin = 3e-6;
  Simulation sim(std::move(ps), box, cfg);
  sim.set_wall_servo(WallId::y_hi, 4e4);
  sim.set_wall_velocity(WallId::z_hi, -3e-5);
  return sim;
}

TEST(Checkpoint, RestoredRunIsBitIdentical) {
  const std::string path =
      (std::filesystem::temp_directory_path() / "granlab_test_checkpoint.bin").string();
  Simulation a = make();
  a.step(150);
  a.save(path);
  a.step(200);

  Simulation b = Simulation::restore(path);
  EXPECT_EQ(b.step_count(), 150);
  b.step(200);
  std::filesystem::remove(path);

  EXPECT_EQ(a.step_count(), b.step_count());
  EXPECT_GT(a.neighbour_builds(), 2);
  EXPECT_TRUE(testing::identical(testing::snapshot(a), testing::snapshot(b)));
  for (int w = 0; w < walls::kWallCount; ++w) {
    EXPECT_EQ(a.wall(static_cast<WallId>(w)).position, b.wall(static_cast<WallId>(w)).position);
    EXPECT_EQ(a.wall(static_cast<WallId>(w)).force, b.wall(static_cast<WallId>(w)).force);
  }
  EXPECT_EQ(a.contact_count(), b.contact_count());
  EXPECT_NEAR(a.ledger().residual(), b.ledger().residual(), 1e-12 * a.ledger().supplied());
  EXPECT_NEAR(a.ledger().plastic(), b.ledger().plastic(), 1e-12 * a.ledger().plastic());
}

TEST(Checkpoint, RejectsAFileThatIsNotACheckpoint) {
  const std::string path =
      (std::filesystem::temp_directory_path() / "granlab_test_not_checkpoint.bin").string();
  std::ofstream(path) << "hello";
  EXPECT_THROW(Simulation::restore(path), Error);
  std::filesystem::remove(path);
  EXPECT_THROW(Simulation::restore(path), Error);
}

}  // namespace
}  // namespace granlab::engine
