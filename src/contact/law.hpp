#pragma once
// The Jiang–Shen–Wang (2015) contact law (Table 1), as small pure functions per direction,
// composed in the fixed order of spec §3: carry history → normal → tangential → rolling →
// twisting, each using the new elastic normal force.

#include <algorithm>
#include <cmath>

#include "contact/motion.hpp"
#include "contact/params.hpp"
#include "contact/state.hpp"
#include "core/rotation.hpp"
#include "core/vec3.hpp"

namespace granlab::contact {

// Energy dissipated in one step, per mechanism [J] (Eqs. 37–40, spec §6).
struct Dissipation {
  double plastic_s = 0.0;  // tangential sliding
  double plastic_r = 0.0;  // rolling at the rolling limit
  double plastic_t = 0.0;  // twisting at the twisting limit
  double viscous = 0.0;    // all four dashpots (normal + tangential + rolling + twisting)
};
inline Dissipation& operator+=(Dissipation& a, const Dissipation& b) {
  a.plastic_s += b.plastic_s;
  a.plastic_r += b.plastic_r;
  a.plastic_t += b.plastic_t;
  a.viscous += b.viscous;
  return a;
}

// What one evaluation of a contact gives. Forces and moments are those on body i; body j
// receives −force_i and −(M_r + M_t n), plus its own lever-arm torque.
struct ContactResult {
  double F_n_elastic = 0.0;  // K_n u_n [N] (the limits use this)
  double F_n = 0.0;          // total normal force, elastic + dashpot, never tensile [N]
  Vec3 F_s;                  // total tangential force on i (elastic + dashpot) [N]
  Vec3 M_r;                  // total rolling moment on i (elastic + dashpot) [N m]
  double M_t = 0.0;          // total twisting moment on i about n (elastic + dashpot) [N m]
  Vec3 force_i;              // F_n n + F_s [N]
  Vec3 torque_i;             // (−r'_i n) × F_s + M_r + M_t n, about i's centre [N m]
  Vec3 torque_j;             // (r'_j n) × (−F_s) − M_r − M_t n, about j's centre [N m]
  bool sliding = false;      // the tangential trial force exceeded μ F_n and was scaled back
  bool rolling = false;      // the rolling trial moment exceeded ζ_c F_n R / 4
  bool twisting = false;     // the twisting trial moment exceeded 0.65 μ F_n R
  Dissipation dissipated;    // this step's dissipation [J]
};

// --- the four directions (each testable alone) ---------------------------------------------

// Normal (Table 1 row 1): elastic K_n u_n and dashpot c_n u̇ (u̇ = overlap growth rate),
// total never tensile. Returns {elastic, total}; adds the dashpot's work to *viscous [J]
// (pointer may be null: no energy tracking).
struct NormalForce {
  double elastic = 0.0;  // [N]
  double total = 0.0;    // [N]
};
inline NormalForce normal_force(const ContactParams& p, double u_n, double du_n, double dt,
                                double* viscous) {
  NormalForce f;
  f.elastic = p.K_n * u_n;  // F_n = K_n u_n (Table 1), u_n > 0 in contact
  f.total = f.elastic;
  if (p.c_n > 0.0 && dt > 0.0) {
    // Dashpot c_n × (overlap growth rate), opposing the relative normal motion; the total
    // normal force is never tensile, so the dashpot force is clipped at −K_n u_n.
    const double dashpot = std::max(p.c_n * du_n / dt, -f.elastic);
    f.total = f.elastic + dashpot;
    if (viscous) *viscous += dashpot * du_n;  // its work on the relative motion (≥ 0 unless clipped)
  }
  return f;
}

// An incremental spring with a cap on the norm of its (vector) value: F ← F − K Δu; if
// |F| > cap, F is scaled back onto the cap and cap (|F_trial| − cap)/K is added to *plastic
// (may be null).
// Used for the tangential force and the rolling moment. Returns true when at the limit.
inline bool capped_vector_spring(Vec3& F, const Vec3& increment, double K, double cap,
                                 double* plastic) {
  F -= K * increment;  // trial: F ← F − K Δu (Table 1)
  const double trial2 = norm2(F);
  if (trial2 <= cap * cap) return false;
  const double trial = std::sqrt(trial2);
  F *= cap / trial;  // scaled back onto the cap: the excess is plastic
  if (plastic) *plastic += cap * (trial - cap) / K;  // spec §6: D_p += F_cap (|F_trial| − F_cap)/K
  return true;
}
// The same for a signed scalar (the twisting moment).
inline bool capped_scalar_spring(double& M, double increment, double K, double cap,
                                 double* plastic) {
  M -= K * increment;
  const double trial = std::abs(M);
  if (trial <= cap) return false;
  M = std::copysign(cap, M);
  if (plastic) *plastic += cap * (trial - cap) / K;
  return true;
}

// --- carrying the history with the contact (spec §5) ------------------------------------------

namespace detail {

// sin φ and cos φ. For |φ| ≤ 1/64 (every realistic step: φ is a spin angle per step) by
// their Taylor series to φ⁷ / φ⁶: truncation below 1e-19 relative, i.e. exact to rounding,
// and far cheaper than a libm call. Larger angles: std::sin / std::cos.
inline void sin_cos(double phi, double& s, double& c) {
  if (std::abs(phi) <= 0.015625) {
    const double p2 = phi * phi;
    s = phi * (1.0 - p2 * (1.0 / 6.0) * (1.0 - p2 * (1.0 / 20.0) * (1.0 - p2 * (1.0 / 42.0))));
    c = 1.0 - p2 * 0.5 * (1.0 - p2 * (1.0 / 12.0) * (1.0 - p2 * (1.0 / 30.0)));
  } else {
    s = std::sin(phi);
    c = std::cos(phi);
  }
}

// v with its component along the unit vector n removed, and its length kept. When that
// component is at round-off level (the carried vectors are tangent to within rounding), the
// projection changes the length by < 1e-20 relative and the rescaling (sqrt, division) is
// skipped; otherwise the length is restored exactly as before.
inline Vec3 onto_plane_keep_length(const Vec3& v, const Vec3& n) {
  const double vn = dot(v, n);
  const Vec3 t = v - vn * n;
  const double len2 = norm2(v);
  if (vn * vn <= 1e-20 * len2) return t;  // includes v = 0
  const double t2 = norm2(t);
  if (t2 == 0.0) return Vec3{};
  return t * std::sqrt(len2 / t2);
}

}  // namespace detail

// Rotate the stored tangential force and rolling moment with the contact (spec §5): by the
// minimal rotation taking the previous normal a onto the new normal b = n, then about b by
// φ = dspin; they are then projected exactly onto the tangent plane with their lengths kept
// (to rounding). The stored vectors are tangent to a (the law keeps them so), which makes the
// composed rotation cheap and exact: with c = a·b, k = a × b, for v ⊥ a
//   minimal rotation   M v = v − (b·v)/(1 + c) (a + b)       (= c v + k×v + k (k·v)/(1 + c))
//   then about b       S M v = cos φ v + sin φ b × v − (b·v) g,  g = (cos φ (a + b) − sin φ k)/(1 + c)
// — no sqrt, one division, and one set-up (c, g, sin φ, cos φ) for both vectors.
[[gnu::always_inline]] inline void carry_history(ContactState& s, const Vec3& n, double dspin) {
  if (s.n == Vec3{}) {  // a new contact: nothing stored yet
    s.n = n;
    return;
  }
  const Vec3& a = s.n;
  const double c = dot(a, n);
  Vec3 F, M;
  if (c > 0.0) {
    double sn = 0.0, cs = 1.0;
    detail::sin_cos(dspin, sn, cs);
    const double inv_1pc = 1.0 / (1.0 + c);
    const Vec3 g = (cs * (a + n) - sn * cross(a, n)) * inv_1pc;
    F = cs * s.F_s + sn * cross(n, s.F_s) - dot(n, s.F_s) * g;
    M = cs * s.M_r + sn * cross(n, s.M_r) - dot(n, s.M_r) * g;
  } else {  // the normal turned by ≥ 90° in one step (not physical, but defined): Rodrigues
    F = rotate_about(rotate_minimal(s.F_s, a, n), n, dspin);
    M = rotate_about(rotate_minimal(s.M_r, a, n), n, dspin);
  }
  s.F_s = detail::onto_plane_keep_length(F, n);
  s.M_r = detail::onto_plane_keep_length(M, n);
  s.n = n;
}

// --- the composed law -------------------------------------------------------------------------

// One step of one contact. Updates the history in `s` and returns forces, moments and the
// step's dissipation (left zero when Energy is false: the forces and the history are the
// same either way). Dashpots = false compiles the dashpot terms out: only for contacts whose
// c_n, c_s, c_r, c_t are all zero (then the result is the same bits as with true).
// A contact that is not touching must be discarded by the caller.
template <bool Energy, bool Dashpots>
[[gnu::always_inline]] inline ContactResult evaluate_as(const ContactParams& p, ContactState& s,
                                                     const ContactMotion& m) {
  ContactResult r;
  Dissipation* d = Energy ? &r.dissipated : nullptr;
  double* const viscous = d ? &d->viscous : nullptr;
  const Vec3& n = m.n;

  carry_history(s, n, m.dspin);  // spec §5

  // Normal (Table 1, row 1).
  NormalForce fn;
  if constexpr (Dashpots) {
    fn = normal_force(p, m.u_n, m.du_n, m.dt, viscous);
  } else {
    fn.elastic = p.K_n * m.u_n;
    fn.total = fn.elastic;
  }
  r.F_n_elastic = fn.elastic;
  r.F_n = fn.total;
  [[maybe_unused]] const double inv_dt = Dashpots && m.dt > 0.0 ? 1.0 / m.dt : 0.0;

  // Tangential (Table 1, row 2): F_s ← F_s − K_s Δu_s, |F_s| ≤ μ F_n.
  if (p.K_s > 0.0) {
    r.sliding = capped_vector_spring(s.F_s, m.du_s, p.K_s, p.mu * fn.elastic, d ? &d->plastic_s : nullptr);
    r.F_s = s.F_s;
    if constexpr (Dashpots) {
      if (!r.sliding && p.c_s > 0.0) {  // dashpot only while elastic
        const Vec3 dashpot = -p.c_s * inv_dt * m.du_s;
        r.F_s += dashpot;
        if (d) d->viscous -= dot(dashpot, m.du_s);
      }
    }
  }

  // Rolling and twisting parts of the relative rotation (Eq. 33).
  const double dtheta_t = dot(m.dtheta, n);
  const Vec3 dtheta_r = m.dtheta - dtheta_t * n;

  // Rolling (Table 1, row 3): M_r ← M_r − K_r Δθ_r, |M_r| ≤ ζ_c F_n R / 4.
  if (p.K_r > 0.0) {
    r.rolling = capped_vector_spring(s.M_r, dtheta_r, p.K_r, p.roll_cap_per_Fn * fn.elastic,
                                     d ? &d->plastic_r : nullptr);
    r.M_r = s.M_r;
    if constexpr (Dashpots) {
      if (!r.rolling && p.c_r > 0.0) {
        const Vec3 dashpot = -p.c_r * inv_dt * dtheta_r;
        r.M_r += dashpot;
        if (d) d->viscous -= dot(dashpot, dtheta_r);
      }
    }
  }

  // Twisting (Table 1, row 4): M_t ← M_t − K_t Δθ_t, |M_t| ≤ 0.65 μ F_n R.
  if (p.K_t > 0.0) {
    r.twisting = capped_scalar_spring(s.M_t, dtheta_t, p.K_t, p.twist_cap_per_Fn * fn.elastic,
                                      d ? &d->plastic_t : nullptr);
    r.M_t = s.M_t;
    if constexpr (Dashpots) {
      if (!r.twisting && p.c_t > 0.0) {
        const double dashpot = -p.c_t * inv_dt * dtheta_t;
        r.M_t += dashpot;
        if (d) d->viscous -= dashpot * dtheta_t;
      }
    }
  }

  // Forces and moments on i and j (spec §4): T_i = (−r'_i n) × F_s + M, T_j = (r'_j n) ×
  // (−F_s) − M, both from the one cross product n × F_s.
  r.force_i = r.F_n * n + r.F_s;
  const Vec3 moment_i = r.M_r + r.M_t * n;
  const Vec3 nxF = cross(n, r.F_s);
  r.torque_i = moment_i - m.arm_i * nxF;
  r.torque_j = -(m.arm_j * nxF) - moment_i;
  return r;
}

// Whether a contact's dashpots are all off (evaluate_as<·, false> then applies).
inline bool no_dashpots(const ContactParams& p) {
  return !(p.c_n > 0.0) && !(p.c_s > 0.0) && !(p.c_r > 0.0) && !(p.c_t > 0.0);
}

// One step of one contact (the law): as evaluate_as, variant chosen from the parameters.
inline ContactResult evaluate(const ContactParams& p, ContactState& s, const ContactMotion& m,
                              bool track_energy = true) {
  if (no_dashpots(p))
    return track_energy ? evaluate_as<true, false>(p, s, m) : evaluate_as<false, false>(p, s, m);
  return track_energy ? evaluate_as<true, true>(p, s, m) : evaluate_as<false, true>(p, s, m);
}

// --- energy -----------------------------------------------------------------------------------

// Elastic energy stored in a contact, per direction (Eq. 37) [J].
struct ElasticEnergy {
  double normal = 0.0;      // F_n²/(2 K_n) with the elastic F_n
  double tangential = 0.0;  // |F_s|²/(2 K_s)
  double rolling = 0.0;     // |M_r|²/(2 K_r)
  double twisting = 0.0;    // M_t²/(2 K_t)
  double total() const { return normal + tangential + rolling + twisting; }
};
ElasticEnergy elastic_energy(const ContactParams& p, const ContactState& s, double u_n);

}  // namespace granlab::contact
