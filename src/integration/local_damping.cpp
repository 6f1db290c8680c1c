#include "core/parallel.hpp"
#include "integration/local_damping.hpp"

namespace granlab::integration {

void apply_local_damping(std::span<const Vec3> force, std::span<const Vec3> v,
                         std::span<const Vec3> torque, std::span<const Vec3> w, double alpha,
                         std::span<Vec3> damping_force, std::span<Vec3> damping_torque) {
  const std::size_t n = force.size();
#pragma omp parallel for schedule(static) if (n >= parallel_min_items())
  for (std::size_t i = 0; i < n; ++i) {
    damping_force[i] = local_damping(force[i], v[i], alpha);
    damping_torque[i] = local_damping(torque[i], w[i], alpha);
  }
}

}  // namespace granlab::integration
