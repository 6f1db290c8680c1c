#pragma once
// The particles: spheres in structure-of-arrays form. Index order is the memory order (the
// engine re-sorts it spatially); the stable global id identifies a particle for its whole life
// (contacts, checkpoints and measurements refer to ids, never to indices).

#include <cstdint>
#include <span>
#include <vector>

#include "core/vec3.hpp"

namespace granlab::engine {

using ParticleId = std::uint64_t;

class ParticleSet {
 public:
  // Add a sphere of radius r [m] and density rho [kg/m³] at x [m] with velocity v [m/s],
  // angular velocity w [rad/s] and a layer tag (for pictures). Mass m = ρ 4/3 π r³,
  // moment of inertia I = 2/5 m r². Returns its id (0, 1, 2, ... in order of addition).
  ParticleId add_particle(const Vec3& x, double r, double rho, int layer = 0, const Vec3& v = {},
                          const Vec3& w = {});

  std::size_t size() const { return id.size(); }

  // Reorder: the particle at index order[k] moves to index k (order is a permutation).
  void permute(std::span<const std::uint32_t> order);

  // Per-particle state [SI]:
  std::vector<Vec3> x;        // centre [m]
  std::vector<Vec3> v;        // velocity [m/s]
  std::vector<Vec3> w;        // angular velocity [rad/s]
  std::vector<double> radius;       // [m]
  std::vector<double> mass;         // [kg]
  std::vector<double> inv_mass;     // [1/kg]
  std::vector<double> inertia;      // 2/5 m r² [kg m²]
  std::vector<double> inv_inertia;  // [1/(kg m²)]
  std::vector<int> layer;           // layer tag
  std::vector<ParticleId> id;       // stable global id
  // Forces of the last evaluation (kept for the first half-kick of the next step):
  std::vector<Vec3> force;           // unbalanced contact force [N]
  std::vector<Vec3> torque;          // unbalanced contact moment [N m]
  std::vector<Vec3> damping_force;   // local damping force [N]
  std::vector<Vec3> damping_torque;  // local damping moment [N m]

  ParticleId next_id() const { return next_id_; }        // id of the next add_particle
  void set_next_id(ParticleId n) { next_id_ = n; }        // (checkpoint restore)

 private:
  ParticleId next_id_ = 0;
};

}  // namespace granlab::engine
