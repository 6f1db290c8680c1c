#include "core/parallel.hpp"
#include "integration/velocity_verlet.hpp"

namespace granlab::integration {

void kick(std::span<Vec3> v, std::span<Vec3> w, std::span<const Vec3> force,
          std::span<const Vec3> damping_force, std::span<const Vec3> torque,
          std::span<const Vec3> damping_torque, std::span<const double> inv_mass,
          std::span<const double> inv_inertia, double h) {
  const std::size_t n = v.size();
#pragma omp parallel for schedule(static) if (n >= parallel_min_items())
  for (std::size_t i = 0; i < n; ++i) {
    kick_one(v[i], w[i], force[i] + damping_force[i], torque[i] + damping_torque[i], inv_mass[i],
             inv_inertia[i], h);
  }
}

void drift(std::span<Vec3> x, std::span<const Vec3> v, double dt, const Box& box) {
  const std::size_t n = x.size();
#pragma omp parallel for schedule(static) if (n >= parallel_min_items())
  for (std::size_t i = 0; i < n; ++i) {
    drift_one(x[i], v[i], dt, box);
  }
}

}  // namespace granlab::integration
