#include "walls/servo.hpp"

#include <algorithm>

namespace granlab::walls {

double servo_outward_speed(double stress_measured, double stress_target, double area,
                           double stiffness, double dt, double relaxation, double max_speed) {
  const double error = stress_measured - stress_target;  // > 0: too much stress, retreat
  if (error == 0.0) return 0.0;
  if (stiffness <= 0.0) return error > 0.0 ? max_speed : -max_speed;
  const double gain = relaxation * area / (stiffness * dt);  // G = α A / (k Δt) [m/(s Pa)]
  return std::clamp(gain * error, -max_speed, max_speed);
}

}  // namespace granlab::walls
