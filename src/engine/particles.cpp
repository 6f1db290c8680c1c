#include "engine/particles.hpp"

#include <numbers>
#include <string>

#include "core/error.hpp"

namespace granlab::engine {

ParticleId ParticleSet::add_particle(const Vec3& xp, double r, double rho, int layer_tag,
                                     const Vec3& vp, const Vec3& wp) {
  if (!(r > 0.0) || !(rho > 0.0)) {
    throw Error("add_particle: radius " + std::to_string(r) + " m and density " +
                std::to_string(rho) + " kg/m^3 must both be > 0");
  }
  const double m = rho * 4.0 / 3.0 * std::numbers::pi * r * r * r;  // m = ρ 4/3 π r³
  const double I = 0.4 * m * r * r;                                  // I = 2/5 m r²
  x.push_back(xp);
  v.push_back(vp);
  w.push_back(wp);
  radius.push_back(r);
  mass.push_back(m);
  inv_mass.push_back(1.0 / m);
  inertia.push_back(I);
  inv_inertia.push_back(1.0 / I);
  layer.push_back(layer_tag);
  id.push_back(next_id_);
  force.emplace_back();
  torque.emplace_back();
  damping_force.emplace_back();
  damping_torque.emplace_back();
  return next_id_++;
}

namespace {
template <class T>
void apply(std::vector<T>& a, std::span<const std::uint32_t> order) {
  std::vector<T> b(a.size());
  for (std::size_t k = 0; k < order.size(); ++k) b[k] = a[order[k]];
  a.swap(b);
}
}  // namespace

void ParticleSet::permute(std::span<const std::uint32_t> order) {
  apply(x, order);
  apply(v, order);
  apply(w, order);
  apply(radius, order);
  apply(mass, order);
  apply(inv_mass, order);
  apply(inertia, order);
  apply(inv_inertia, order);
  apply(layer, order);
  apply(id, order);
  apply(force, order);
  apply(torque, order);
  apply(damping_force, order);
  apply(damping_torque, order);
}

}  // namespace granlab::engine
