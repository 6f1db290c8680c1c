// Servo-controlled walls bring a box of spheres to a target isotropic stress.

#include <gtest/gtest.h>

#include <cmath>

#include "assembly.hpp"

namespace granlab::engine {
namespace {

using walls::WallId;

TEST(ServoWall, BoxReachesTargetStressOnAllWalls) {
  testing::Lattice L;
  L.spacing = 2.2e-4;  // 125 spheres with gaps: the walls must close them first
  auto [ps, box] = testing::make_lattice(L);
  Simulation sim(std::move(ps), box, testing::lab_config());
  const double target = 1e5;  // 100 kPa
  for (int w = 0; w < walls::kWallCount; ++w) sim.set_wall_servo(static_cast<WallId>(w), target);
  // The servo brings every wall within 1 % after ~1500 steps; the assembly then settles
  // (kinetic energy 1e-6 → 1e-9 J) and the error falls to ~1e-4.
  sim.step(6000);
  double worst = 0.0;
  for (int w = 0; w < walls::kWallCount; ++w) {
    const auto id = static_cast<WallId>(w);
    const double err = std::abs(sim.wall_stress(id) - target) / target;
    worst = std::max(worst, err);
    EXPECT_GE(sim.wall(id).contacts, 3) << walls::wall_name(id);
    std::printf("wall %s: stress %.1f Pa (error %.2e), displacement %.3e m\n",
                std::string(walls::wall_name(id)).c_str(), sim.wall_stress(id), err,
                sim.wall(id).displacement());
  }
  EXPECT_LT(worst, 0.01);  // stress error < 1 % on every wall
  RecordProperty("max_stress_error", std::to_string(worst));
  // Opposite walls carry equal and opposite total forces at equilibrium (within the error).
  EXPECT_NEAR(sim.wall(WallId::z_lo).force.z, -sim.wall(WallId::z_hi).force.z,
              0.02 * std::abs(sim.wall(WallId::z_hi).force.z));
}

TEST(ServoWall, StressIsForceOverCurrentArea) {
  testing::Lattice L;
  auto [ps, box] = testing::make_lattice(L);
  Simulation sim(std::move(ps), box, testing::lab_config());
  sim.set_wall_velocity(WallId::z_hi, -1e-5);
  sim.set_wall_velocity(WallId::x_hi, 2e-5);
  sim.step(200);
  const double Lx = sim.wall(WallId::x_hi).position - sim.wall(WallId::x_lo).position;
  const double Ly = sim.wall(WallId::y_hi).position - sim.wall(WallId::y_lo).position;
  EXPECT_DOUBLE_EQ(sim.wall_area(WallId::z_hi), Lx * Ly);
  EXPECT_NEAR(sim.wall(WallId::x_hi).displacement(), 200 * 2e-5 * 5e-3, 1e-15);
  EXPECT_DOUBLE_EQ(sim.wall_stress(WallId::z_hi), -sim.wall(WallId::z_hi).force.z / (Lx * Ly));
}

}  // namespace
}  // namespace granlab::engine
