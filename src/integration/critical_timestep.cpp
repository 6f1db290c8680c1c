#include "integration/critical_timestep.hpp"

#include <cmath>

namespace granlab::integration {

CriticalStep critical_time_step(std::span<const double> mass, std::span<const double> inertia,
                                std::span<const double> k_trans, std::span<const double> k_rot) {
  CriticalStep c;
  for (std::size_t i = 0; i < mass.size(); ++i) {
    if (k_trans[i] > 0.0) {
      const double t = std::sqrt(mass[i] / k_trans[i]);
      if (t < c.dt_crit) c = {t, i, false};
    }
    if (k_rot[i] > 0.0) {
      const double t = std::sqrt(inertia[i] / k_rot[i]);
      if (t < c.dt_crit) c = {t, i, true};
    }
  }
  return c;
}

}  // namespace granlab::integration
