#pragma once
// Relative motion of the two bodies at a contact over one time step (Eqs. 32–33), with the
// conventions of docs/contact-model.md, "Kinematics": n points from j to i; all quantities are
// of i relative to j.
// Inline: these run once per contact per step in the engine's force loop.

#include <cmath>
#include <optional>

#include "core/lanes.hpp"
#include "core/vec3.hpp"

namespace granlab::contact {

// S: double for one contact, or a pack of lanes (core/lanes.hpp) for several at once.
template <class S>
struct BasicContactMotion {
  VecOf<S> n;           // unit normal, from j to i
  S u_n{0.0};           // overlap at the end of the step [m] (> 0 in contact)
  S du_n{0.0};          // overlap increment over the step [m] (> 0 = approach)
  VecOf<S> du_s;        // tangential displacement increment of i rel. j at the contact [m]
  VecOf<S> dtheta;      // relative rotation increment (ω_i − ω_j) Δt [rad] (Eq. 33)
  S dspin{0.0};         // mean spin about n over the step, ½(ω_i + ω_j)·n Δt [rad]
                        // (docs/contact-model.md, "History in a moving contact frame")
  S arm_i{0.0};         // branch length centre of i → contact point [m]
  S arm_j{0.0};         // branch length centre of j → contact point [m] (0 for a wall)
  S dt{0.0};            // time step [s]
};
using ContactMotion = BasicContactMotion<double>;

namespace detail {

// Increments from the relative velocity v_c of i's contact point with respect to j's
// (Eq. 32) and the relative angular velocity (Eq. 33).
template <class S>
[[gnu::always_inline]] inline void fill_increments(BasicContactMotion<S>& m, const VecOf<S>& v_c, const VecOf<S>& w_rel,
                            S spin_mean) {
  const S vn = dot(v_c, m.n);        // < 0 = approach
  m.du_n = -vn * m.dt;                    // overlap growth
  m.du_s = (v_c - vn * m.n) * m.dt;       // Eq. 32b: Δu_s = u̇_s Δt
  m.dtheta = w_rel * m.dt;                // Eq. 33: Δθ = (ω_i − ω_j) Δt
  m.dspin = spin_mean * m.dt;
}

}  // namespace detail

// Sphere i and sphere j that are known to overlap: dist2 = |d_ij|² < (r_i + r_j)², d_ij =
// x_i − x_j (minimum image). For callers that have already made the cheap overlap test
// (the engine's force loop); sphere_sphere_motion below is the checked form. S: one contact
// (double) or a pack of lanes.
template <class S>
[[gnu::always_inline]] inline BasicContactMotion<S> sphere_sphere_motion_touching(const VecOf<S>& d_ij, S dist2,
                                                           const VecOf<S>& v_i, const VecOf<S>& w_i,
                                                           S r_i, const VecOf<S>& v_j,
                                                           const VecOf<S>& w_j, S r_j, S dt) {
  // sqrt and division side by side (not one after the other): 1/|d| = |d| · (1/|d|²).
  const S dist = lane_sqrt(dist2);
  const S inv_dist2 = 1.0 / dist2;
  BasicContactMotion<S> m;
  m.n = d_ij * (dist * inv_dist2);  // from j to i
  m.u_n = (r_i + r_j) - dist;
  m.arm_i = r_i - 0.5 * m.u_n;  // r'_i
  m.arm_j = r_j - 0.5 * m.u_n;  // r'_j
  m.dt = dt;
  // Eq. 32: v_c = v_i − v_j + r'_i n × ω_i + r'_j n × ω_j
  const VecOf<S> v_c = v_i - v_j + cross(m.n, w_i * m.arm_i + w_j * m.arm_j);
  detail::fill_increments(m, v_c, w_i - w_j, 0.5 * dot(w_i + w_j, m.n));
  return m;
}

// Sphere i and sphere j. d_ij = x_i − x_j (already minimum-imaged in a periodic box) [m];
// velocities [m/s], angular velocities [rad/s], radii [m]. Branch lengths r'_s = r_s − u_n/2.
// Returns nothing when the spheres do not overlap.
inline std::optional<ContactMotion> sphere_sphere_motion(const Vec3& d_ij, const Vec3& v_i,
                                                         const Vec3& w_i, double r_i,
                                                         const Vec3& v_j, const Vec3& w_j,
                                                         double r_j, double dt) {
  const double dist2 = norm2(d_ij);
  const double reach = r_i + r_j;
  if (dist2 >= reach * reach) return std::nullopt;
  return sphere_sphere_motion_touching(d_ij, dist2, v_i, w_i, r_i, v_j, w_j, r_j, dt);
}

// Sphere i and a planar wall with unit normal n_w pointing into the sphere's side, moving
// (translating) at v_w, when the sphere's centre is at gap = (x_i − p)·n_w < r_i from the
// plane (p a point of it): the sphere reaches the plane. Branch length r_i − u_n (contact
// point on the plane). S: one contact (double) or a pack of lanes.
template <class S>
[[gnu::always_inline]] inline BasicContactMotion<S> sphere_wall_motion_touching(
    S gap, const VecOf<S>& v_i, const VecOf<S>& w_i, S r_i, const VecOf<S>& n_w,
    const VecOf<S>& v_w, S dt) {
  BasicContactMotion<S> m;
  m.n = n_w;  // from the wall (j) to the sphere (i)
  m.u_n = r_i - gap;
  m.arm_i = gap;  // contact point on the plane: r_i − u_n
  m.arm_j = 0.0;
  m.dt = dt;
  // The wall translates without spinning: its contact point moves at v_w.
  const VecOf<S> v_c = v_i - v_w + cross(m.n, w_i * m.arm_i);
  detail::fill_increments(m, v_c, w_i, 0.5 * dot(w_i, m.n));
  return m;
}

// The checked form: returns nothing when the sphere does not reach the plane.
inline std::optional<ContactMotion> sphere_wall_motion(const Vec3& x_i, const Vec3& v_i,
                                                       const Vec3& w_i, double r_i, const Vec3& p,
                                                       const Vec3& n_w, const Vec3& v_w,
                                                       double dt) {
  const double gap = dot(x_i - p, n_w);  // distance of the centre from the plane
  if (gap >= r_i) return std::nullopt;
  return sphere_wall_motion_touching(gap, v_i, w_i, r_i, n_w, v_w, dt);
}

}  // namespace granlab::contact
