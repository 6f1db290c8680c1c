#pragma once
// The sphere–sphere contact law, fused for the force loop: contact::sphere_sphere_motion +
// contact::evaluate (contact-model.md §3–5, Table 1, Eqs. 32–33) in one inline function with
// the *same arithmetic in the same order*, so the results are bit-identical to the reference
// law (asserted in tests/engine/test_pair_kernel.cpp). What it saves: the rotation taking the
// old normal to the new one and the spin rotation's sin/cos are set up once for both stored
// vectors (F_s, M_r) instead of once per vector; no ContactMotion/ContactResult temporaries;
// the dissipation bookkeeping is compiled only when the ledger is on (template flag).

#include <algorithm>
#include <cstdint>
#include <cmath>
#include <numbers>

#include "contact/law.hpp"
#include "contact/params.hpp"
#include "contact/state.hpp"
#include "core/vec3.hpp"

namespace granlab::engine {

struct PairOutput {
  Vec3 force_i, torque_i, torque_j;  // [N], [N m]
  std::uint8_t flags = 0;            // ContactFlag bits
  double u_n = 0.0;                  // overlap [m]
};

namespace kernel_detail {

// rotate_minimal (core/rotation.hpp), its set-up split from its application.
struct MinimalRotation {
  bool identity = false, antiparallel = false;
  Vec3 k;
  double c = 1.0, s = 0.0;
};
inline MinimalRotation minimal_rotation(const Vec3& a, const Vec3& b) {
  MinimalRotation r;
  const Vec3 axis = cross(a, b);
  r.s = norm(axis);
  r.c = dot(a, b);
  if (r.s < 1e-300) {
    if (r.c > 0.0) {
      r.identity = true;
    } else {
      r.antiparallel = true;
      Vec3 t = std::abs(a.x) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
      r.k = tangential_part(t, a) / norm(tangential_part(t, a));
      r.c = std::cos(std::numbers::pi);
      r.s = std::sin(std::numbers::pi);
    }
    return r;
  }
  r.k = axis / r.s;
  return r;
}
inline Vec3 apply(const Vec3& v, const Vec3& k, double c, double s) {
  return v * c + cross(k, v) * s + k * (dot(k, v) * (1.0 - c));
}
inline Vec3 onto_plane_keep_length(const Vec3& v, const Vec3& n) {
  const double len2 = norm2(v);
  if (len2 == 0.0) return v;
  const Vec3 t = tangential_part(v, n);
  const double t2 = norm2(t);
  if (t2 == 0.0) return Vec3{};
  return t * std::sqrt(len2 / t2);
}
inline bool capped_vector(Vec3& F, const Vec3& inc, double K, double cap, double* plastic) {
  F -= K * inc;
  const double trial2 = norm2(F);
  if (trial2 <= cap * cap) return false;
  const double trial = std::sqrt(trial2);
  F *= cap / trial;
  *plastic += cap * (trial - cap) / K;
  return true;
}
inline bool capped_scalar(double& M, double inc, double K, double cap, double* plastic) {
  M -= K * inc;
  const double trial = std::abs(M);
  if (trial <= cap) return false;
  M = std::copysign(cap, M);
  *plastic += cap * (trial - cap) / K;
  return true;
}

}  // namespace kernel_detail

// One step of one touching-or-not pair; d = x_i − x_j (minimum image). Returns false (and
// touches nothing) when the spheres do not overlap. `diss` may be null when !Ledger.
template <bool Ledger>
inline bool pair_kernel(const contact::ContactParams& p, contact::ContactState& st, const Vec3& d,
                        const Vec3& v_i, const Vec3& w_i, double r_i, const Vec3& v_j,
                        const Vec3& w_j, double r_j, double dt, PairOutput& out,
                        contact::Dissipation* diss) {
  using namespace kernel_detail;
  // --- kinematics (Eqs. 32–33), as contact::sphere_sphere_motion --------------------------
  const double dist2 = norm2(d);
  const double reach = r_i + r_j;
  if (dist2 >= reach * reach) return false;
  const double dist = std::sqrt(dist2);
  const Vec3 n = d / dist;
  const double u_n = reach - dist;
  const double arm_i = r_i - 0.5 * u_n, arm_j = r_j - 0.5 * u_n;
  const Vec3 v_c = v_i - v_j + cross(n, w_i * arm_i + w_j * arm_j);
  const double vn = dot(v_c, n);
  const double du_n = -vn * dt;
  const Vec3 du_s = (v_c - vn * n) * dt;
  const Vec3 dtheta = (w_i - w_j) * dt;
  const double dspin = (0.5 * dot(w_i + w_j, n)) * dt;
  const double inv_dt = dt > 0.0 ? 1.0 / dt : 0.0;

  // --- carry the history with the contact (§5), as contact::carry_history ----------------
  if (st.n == Vec3{}) {
    st.n = n;
  } else {
    const MinimalRotation rot = minimal_rotation(st.n, n);
    if (!rot.identity) {
      st.F_s = apply(st.F_s, rot.k, rot.c, rot.s);
      st.M_r = apply(st.M_r, rot.k, rot.c, rot.s);
    }
    if (dspin != 0.0) {
      const double c = std::cos(dspin), s = std::sin(dspin);
      st.F_s = apply(st.F_s, n, c, s);
      st.M_r = apply(st.M_r, n, c, s);
    }
    st.F_s = onto_plane_keep_length(st.F_s, n);
    st.M_r = onto_plane_keep_length(st.M_r, n);
    st.n = n;
  }

  // --- the four directions (Table 1), as contact::evaluate --------------------------------
  double viscous = 0.0, plastic_s = 0.0, plastic_r = 0.0, plastic_t = 0.0;
  const double Fn_el = p.K_n * u_n;
  double Fn = Fn_el;
  if (p.c_n > 0.0 && dt > 0.0) {
    const double dashpot = std::max(p.c_n * du_n / dt, -Fn_el);
    Fn = Fn_el + dashpot;
    viscous += dashpot * du_n;
  }
  Vec3 F_s, M_r;
  double M_t = 0.0;
  std::uint8_t flags = 0;
  if (p.K_s > 0.0) {
    const bool sliding = capped_vector(st.F_s, du_s, p.K_s, p.mu * Fn_el, &plastic_s);
    F_s = st.F_s;
    if (sliding) flags |= 1;
    if (!sliding && p.c_s > 0.0) {
      const Vec3 visc = -p.c_s * inv_dt * du_s;
      F_s += visc;
      viscous -= dot(visc, du_s);
    }
  }
  const double dtheta_t = dot(dtheta, n);
  const Vec3 dtheta_r = dtheta - dtheta_t * n;
  if (p.K_r > 0.0) {
    const bool rolling = capped_vector(st.M_r, dtheta_r, p.K_r, p.roll_cap_per_Fn * Fn_el, &plastic_r);
    M_r = st.M_r;
    if (rolling) flags |= 2;
    if (!rolling && p.c_r > 0.0) {
      const Vec3 visc = -p.c_r * inv_dt * dtheta_r;
      M_r += visc;
      viscous -= dot(visc, dtheta_r);
    }
  }
  if (p.K_t > 0.0) {
    const bool twisting = capped_scalar(st.M_t, dtheta_t, p.K_t, p.twist_cap_per_Fn * Fn_el, &plastic_t);
    M_t = st.M_t;
    if (twisting) flags |= 4;
    if (!twisting && p.c_t > 0.0) {
      const double visc = -p.c_t * inv_dt * dtheta_t;
      M_t += visc;
      viscous -= visc * dtheta_t;
    }
  }
  out.force_i = Fn * n + F_s;
  const Vec3 moment_i = M_r + M_t * n;
  out.torque_i = cross(-arm_i * n, F_s) + moment_i;
  out.torque_j = cross(arm_j * n, -F_s) - moment_i;
  out.flags = flags;
  out.u_n = u_n;
  if constexpr (Ledger) *diss = {plastic_s, plastic_r, plastic_t, viscous};
  return true;
}

}  // namespace granlab::engine
