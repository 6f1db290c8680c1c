#include "contact/motion.hpp"

#include <cmath>

namespace granlab::contact {

namespace {

// Increments from the relative velocity v_c of i's contact point with respect to j's
// (Eq. 32) and the relative angular velocity (Eq. 33).
void fill_increments(ContactMotion& m, const Vec3& v_c, const Vec3& w_rel, double spin_mean) {
  const double vn = dot(v_c, m.n);        // < 0 = approach
  m.du_n = -vn * m.dt;                    // overlap growth
  m.du_s = (v_c - vn * m.n) * m.dt;       // Eq. 32b: Δu_s = u̇_s Δt
  m.dtheta = w_rel * m.dt;                // Eq. 33: Δθ = (ω_i − ω_j) Δt
  m.dspin = spin_mean * m.dt;
}

}  // namespace

std::optional<ContactMotion> sphere_sphere_motion(const Vec3& d_ij, const Vec3& v_i,
                                                  const Vec3& w_i, double r_i, const Vec3& v_j,
                                                  const Vec3& w_j, double r_j, double dt) {
  const double dist2 = norm2(d_ij);
  const double reach = r_i + r_j;
  if (dist2 >= reach * reach) return std::nullopt;
  const double dist = std::sqrt(dist2);
  ContactMotion m;
  m.n = d_ij / dist;  // from j to i
  m.u_n = reach - dist;
  m.arm_i = r_i - 0.5 * m.u_n;  // r'_i
  m.arm_j = r_j - 0.5 * m.u_n;  // r'_j
  m.dt = dt;
  // Eq. 32: v_c = v_i − v_j + r'_i n × ω_i + r'_j n × ω_j
  const Vec3 v_c = v_i - v_j + cross(m.n, w_i * m.arm_i + w_j * m.arm_j);
  fill_increments(m, v_c, w_i - w_j, 0.5 * dot(w_i + w_j, m.n));
  return m;
}

std::optional<ContactMotion> sphere_wall_motion(const Vec3& x_i, const Vec3& v_i, const Vec3& w_i,
                                                double r_i, const Vec3& p, const Vec3& n_w,
                                                const Vec3& v_w, double dt) {
  const double gap = dot(x_i - p, n_w);  // distance of the centre from the plane
  if (gap >= r_i) return std::nullopt;
  ContactMotion m;
  m.n = n_w;  // from the wall (j) to the sphere (i)
  m.u_n = r_i - gap;
  m.arm_i = gap;  // contact point on the plane: r_i − u_n
  m.arm_j = 0.0;
  m.dt = dt;
  // The wall translates without spinning: its contact point moves at v_w.
  const Vec3 v_c = v_i - v_w + cross(m.n, w_i * m.arm_i);
  fill_increments(m, v_c, w_i, 0.5 * dot(w_i, m.n));
  return m;
}

}  // namespace granlab::contact
