#pragma once
// Relative motion of the two bodies at a contact over one time step (Eqs. 32–33), with the
// conventions of spec §4: n points from j to i; all quantities are of i relative to j.

#include <optional>

#include "core/vec3.hpp"

namespace granlab::contact {

struct ContactMotion {
  Vec3 n;               // unit normal, from j to i
  double u_n = 0.0;     // overlap at the end of the step [m] (> 0 in contact)
  double du_n = 0.0;    // overlap increment over the step [m] (> 0 = approach)
  Vec3 du_s;            // tangential displacement increment of i rel. j at the contact [m]
  Vec3 dtheta;          // relative rotation increment (ω_i − ω_j) Δt [rad] (Eq. 33)
  double dspin = 0.0;   // mean spin about n over the step, ½(ω_i + ω_j)·n Δt [rad] (§5)
  double arm_i = 0.0;   // branch length centre of i → contact point [m]
  double arm_j = 0.0;   // branch length centre of j → contact point [m] (0 for a wall)
  double dt = 0.0;      // time step [s]
};

// Sphere i and sphere j. d_ij = x_i − x_j (already minimum-imaged in a periodic box) [m];
// velocities [m/s], angular velocities [rad/s], radii [m]. Branch lengths r'_s = r_s − u_n/2.
// Returns nothing when the spheres do not overlap.
std::optional<ContactMotion> sphere_sphere_motion(const Vec3& d_ij, const Vec3& v_i,
                                                  const Vec3& w_i, double r_i, const Vec3& v_j,
                                                  const Vec3& w_j, double r_j, double dt);

// Sphere i and a planar wall through point p with unit normal n_w pointing into the
// sphere's side, moving (translating) at v_w. Branch length r_i − u_n (contact point on the
// plane). Returns nothing when the sphere does not reach the plane.
std::optional<ContactMotion> sphere_wall_motion(const Vec3& x_i, const Vec3& v_i, const Vec3& w_i,
                                                double r_i, const Vec3& p, const Vec3& n_w,
                                                const Vec3& v_w, double dt);

}  // namespace granlab::contact
