// PFC servo formula (hand-worked), its cap and signs; wall normals and stress sign.

#include <gtest/gtest.h>

#include "walls/servo.hpp"
#include "walls/wall.hpp"

namespace granlab::walls {
namespace {

TEST(Servo, GainFromAreaStiffnessAndStep) {
  // A = 1e-6 m², k = 1e5 N/m, Δt = 1e-2 s, α = 0.5: G = 0.5·1e-6/(1e5·1e-2) = 5e-10 m/(s Pa).
  // Error +2e4 Pa → retreat at 1e-5 m/s; the wall force then drops by k v Δt = 1e-2 N,
  // which is half of the force error A·Δσ = 2e-2 N.
  const double v = servo_outward_speed(1.2e5, 1.0e5, 1e-6, 1e5, 1e-2, 0.5, 1.0);
  EXPECT_DOUBLE_EQ(v, 1e-5);
  EXPECT_DOUBLE_EQ(1e5 * v * 1e-2, 0.5 * 1e-6 * 2e4);
  EXPECT_DOUBLE_EQ(servo_outward_speed(0.8e5, 1.0e5, 1e-6, 1e5, 1e-2, 0.5, 1.0), -1e-5);
}

TEST(Servo, CappedAndApproachesWithoutContacts) {
  EXPECT_DOUBLE_EQ(servo_outward_speed(1e9, 0.0, 1e-6, 1e5, 1e-2, 0.5, 3e-6), 3e-6);
  EXPECT_DOUBLE_EQ(servo_outward_speed(0.0, 1e5, 1e-6, 0.0, 1e-2, 0.5, 3e-6), -3e-6);
  EXPECT_DOUBLE_EQ(servo_outward_speed(1e5, 1e5, 1e-6, 0.0, 1e-2, 0.5, 3e-6), 0.0);
}

TEST(Wall, InwardNormalsAndCompressiveStressPositive) {
  EXPECT_EQ(inward_normal(WallId::x_lo), (Vec3{1, 0, 0}));
  EXPECT_EQ(inward_normal(WallId::z_hi), (Vec3{0, 0, -1}));
  Wall top;
  top.force = {0.0, 0.0, -3.0};  // the top wall pushes the particles down
  EXPECT_DOUBLE_EQ(normal_stress(WallId::z_hi, top, 2.0), 1.5);
  EXPECT_EQ(wall_name(WallId::y_hi), "y+");
}

}  // namespace
}  // namespace granlab::walls
