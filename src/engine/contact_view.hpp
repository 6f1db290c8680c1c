#pragma once
// A read-only view of one current contact, for measurements (fabric, limit fractions, ...).

#include <cstdint>

#include "contact/params.hpp"
#include "contact/state.hpp"
#include "core/vec3.hpp"
#include "engine/particles.hpp"
#include "walls/wall.hpp"

namespace granlab::engine {

struct ContactView {
  bool is_wall = false;     // sphere–wall contact (then id_j is unused and wall is set)
  ParticleId id_i = 0;      // the particle with the lower id (or the sphere at a wall)
  ParticleId id_j = 0;      // the other particle
  walls::WallId wall = walls::WallId::x_lo;
  std::uint32_t index_i = 0, index_j = 0;  // current particle indices (change on re-sort)
  Vec3 normal;              // unit normal from j (or the wall) to i
  double overlap = 0.0;     // u_n [m]
  Vec3 contact_point;       // x_i − r'_i n [m] (unwrapped from i's side)
  Vec3 force_i;             // total force on i, last step [N]
  double F_n_elastic = 0.0; // K_n u_n [N]
  Vec3 F_s;                 // stored elastic tangential force on i [N]
  Vec3 M_r;                 // stored elastic rolling moment on i [N m]
  double M_t = 0.0;         // stored elastic twisting moment on i about n [N m]
  bool sliding = false, rolling = false, twisting = false;  // at the limit, last step
  // |value| / cap with the caps of Table 1 (0 when the direction is off or the cap is 0):
  double sliding_ratio = 0.0;   // |F_s| / (μ F_n)
  double rolling_ratio = 0.0;   // |M_r| / (ζ_c F_n R / 4)
  double twisting_ratio = 0.0;  // |M_t| / (0.65 μ F_n R)
  const contact::ContactParams* params = nullptr;
  contact::ContactState state;  // the stored history
};

}  // namespace granlab::engine
