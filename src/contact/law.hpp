#pragma once
// The Jiang–Shen–Wang (2015) contact law (Table 1), as small pure functions per direction,
// composed in the fixed order of docs/contact-model.md, "The law, in order": carry history →
// normal → tangential → rolling → twisting, each using the new elastic normal force.

#include <algorithm>
#include <cmath>
#include <type_traits>

#include "contact/motion.hpp"
#include "contact/params.hpp"
#include "contact/state.hpp"
#include "core/lanes.hpp"
#include "core/rotation.hpp"
#include "core/vec3.hpp"

namespace granlab::contact {

// Every function below is written once on a lane type S (core/lanes.hpp): S = double is one
// contact — the law as it reads — and a pack (core/pack.hpp) evaluates several contacts at
// once with the same IEEE operations per lane, i.e. the same bits as one at a time. Branches
// are per-lane selections: select(m, a, b); any_lane only skips work that no lane needs.

// Energy dissipated in one step, per mechanism [J] (Eqs. 37–40; docs/contact-model.md, "Energy").
template <class S>
struct BasicDissipation {
// The names are those of the whole chain: the ledger (engine/energy_ledger.hpp), a sample's
// state and the history.csv columns (docs/outputs.md).
  S D_s{0.0};     // plastic: tangential sliding
  S D_r{0.0};     // plastic: rolling at the rolling limit
  S D_t{0.0};     // plastic: twisting at the twisting limit
  S D_visc{0.0};  // viscous: all four dashpots (normal + tangential + rolling + twisting)
};
using Dissipation = BasicDissipation<double>;
template <class S>
inline BasicDissipation<S>& operator+=(BasicDissipation<S>& a, const BasicDissipation<S>& b) {
  a.D_s += b.D_s;
  a.D_r += b.D_r;
  a.D_t += b.D_t;
  a.D_visc += b.D_visc;
  return a;
}

// What one evaluation of a contact gives. Forces and moments are those on body i; body j
// receives −force_i and −(M_r + M_t n), plus its own lever-arm torque.
template <class S>
struct BasicContactResult {
  S F_n_elastic{0.0};      // K_n u_n [N] (the limits use this)
  S F_n{0.0};              // total normal force, elastic + dashpot, never tensile [N]
  VecOf<S> F_s;            // total tangential force on i (elastic + dashpot) [N]
  VecOf<S> M_r;            // total rolling moment on i (elastic + dashpot) [N m]
  S M_t{0.0};              // total twisting moment on i about n (elastic + dashpot) [N m]
  VecOf<S> force_i;        // F_n n + F_s [N]
  VecOf<S> torque_i;       // (−r'_i n) × F_s + M_r + M_t n, about i's centre [N m]
  VecOf<S> torque_j;       // (r'_j n) × (−F_s) − M_r − M_t n, about j's centre [N m]
  MaskOf<S> sliding{false};   // the tangential trial force exceeded μ F_n and was scaled back
  MaskOf<S> rolling{false};   // the rolling trial moment exceeded ζ_c F_n R / 4
  MaskOf<S> twisting{false};  // the twisting trial moment exceeded 0.65 μ F_n R
  BasicDissipation<S> dissipated;  // this step's dissipation [J]
};
using ContactResult = BasicContactResult<double>;

// --- the four directions (each testable alone) ---------------------------------------------

// Normal (Table 1 row 1): elastic K_n u_n and dashpot c_n u̇ (u̇ = overlap growth rate),
// total never tensile. Returns {elastic, total}; adds the dashpot's work to *viscous [J]
// (pointer may be null: no energy tracking).
template <class S>
struct BasicNormalForce {
  S elastic{0.0};  // [N]
  S total{0.0};    // [N]
};
using NormalForce = BasicNormalForce<double>;
template <class S>
[[gnu::always_inline]] inline BasicNormalForce<S> normal_force(const BasicContactParams<S>& p, std::type_identity_t<S> u_n,
                                        std::type_identity_t<S> du_n, std::type_identity_t<S> dt,
                                        std::type_identity_t<S>* viscous) {
  BasicNormalForce<S> f;
  f.elastic = p.K_n * u_n;  // F_n = K_n u_n (Table 1), u_n > 0 in contact
  f.total = f.elastic;
  const MaskOf<S> on = p.c_n > 0.0 && dt > 0.0;
  if (any_lane(on)) {
    // Dashpot c_n × (overlap growth rate), opposing the relative normal motion; the total
    // normal force is never tensile, so the dashpot force is clipped at −K_n u_n.
    const S dashpot = lane_max(p.c_n * du_n / dt, -f.elastic);
    f.total = select(on, f.elastic + dashpot, f.elastic);
    // its work on the relative motion (≥ 0 unless clipped)
    if (viscous) *viscous = select(on, *viscous + dashpot * du_n, *viscous);
  }
  return f;
}

// An incremental spring with a cap on the norm of its (vector) value: F ← F − K Δu; if
// |F| > cap, F is scaled back onto the cap and cap (|F_trial| − cap)/K is added to *plastic
// (may be null).
// Used for the tangential force and the rolling moment. Returns true when at the limit.
template <class V>
[[gnu::always_inline]] inline MaskOf<ScalarOf<V>> capped_vector_spring(V& F, const V& increment, ScalarOf<V> K,
                                                ScalarOf<V> cap, ScalarOf<V>* plastic) {
  using S = ScalarOf<V>;
  F -= K * increment;  // trial: F ← F − K Δu (Table 1)
  const S trial2 = norm2(F);
  const MaskOf<S> over = !(trial2 <= cap * cap);
  if (!any_lane(over)) return over;
  const S trial = lane_sqrt(trial2);
  F = select(over, F * (cap / trial), F);  // scaled back onto the cap: the excess is plastic
  // D_p += F_cap (|F_trial| − F_cap)/K (docs/contact-model.md, "Energy")
  if (plastic) *plastic = select(over, *plastic + cap * (trial - cap) / K, *plastic);
  return over;
}
// The same for a signed scalar (the twisting moment).
template <class S>
[[gnu::always_inline]] inline MaskOf<S> capped_scalar_spring(S& M, std::type_identity_t<S> increment,
                                      std::type_identity_t<S> K, std::type_identity_t<S> cap,
                                      std::type_identity_t<S>* plastic) {
  M -= K * increment;
  const S trial = lane_abs(M);
  const MaskOf<S> over = !(trial <= cap);
  if (!any_lane(over)) return over;
  M = select(over, lane_copysign(cap, M), M);
  if (plastic) *plastic = select(over, *plastic + cap * (trial - cap) / K, *plastic);
  return over;
}

// --- carrying the history with the contact (docs/contact-model.md, "History in a moving
// contact frame") ------------------------------------------------------------------------------

namespace detail {

// sin φ and cos φ. For |φ| ≤ 1/64 (every realistic step: φ is a spin angle per step) by
// their Taylor series to φ⁷ / φ⁶: truncation below 1e-19 relative, i.e. exact to rounding,
// and far cheaper than a libm call. Larger angles: std::sin / std::cos.
template <class S>
[[gnu::always_inline]] inline void sin_cos(S phi, S& s, S& c) {
  const S p2 = phi * phi;
  s = phi * (1.0 - p2 * (1.0 / 6.0) * (1.0 - p2 * (1.0 / 20.0) * (1.0 - p2 * (1.0 / 42.0))));
  c = 1.0 - p2 * 0.5 * (1.0 - p2 * (1.0 / 12.0) * (1.0 - p2 * (1.0 / 30.0)));
  for_each_lane(!(lane_abs(phi) <= 0.015625), [&](int l) {
    set_lane(s, l, std::sin(lane(phi, l)));
    set_lane(c, l, std::cos(lane(phi, l)));
  });
}

// v with its component along the unit vector n removed, and its length kept. When that
// component is at round-off level (the carried vectors are tangent to within rounding), the
// projection changes the length by < 1e-20 relative and the rescaling (sqrt, division) is
// skipped; otherwise the length is restored exactly as before.
template <class V>
[[gnu::always_inline]] inline V onto_plane_keep_length(const V& v, const V& n) {
  using S = ScalarOf<V>;
  const S vn = dot(v, n);
  const V t = v - vn * n;
  const S len2 = norm2(v);
  const MaskOf<S> tangent = vn * vn <= 1e-20 * len2;  // includes v = 0
  if (all_lanes(tangent)) return t;
  const S t2 = norm2(t);
  const V rescaled = t * lane_sqrt(len2 / t2);
  return select(tangent, t, select(t2 == 0.0, V{}, rescaled));
}

}  // namespace detail

// Rotate the stored tangential force and rolling moment with the contact (docs/contact-model.md,
// "History in a moving contact frame"): by the
// minimal rotation taking the previous normal a onto the new normal b = n, then about b by
// φ = dspin; they are then projected exactly onto the tangent plane with their lengths kept
// (to rounding). The stored vectors are tangent to a (the law keeps them so), which makes the
// composed rotation cheap and exact: with c = a·b, k = a × b, for v ⊥ a
//   minimal rotation   M v = v − (b·v)/(1 + c) (a + b)       (= c v + k×v + k (k·v)/(1 + c))
//   then about b       S M v = cos φ v + sin φ b × v − (b·v) g,  g = (cos φ (a + b) − sin φ k)/(1 + c)
// — no sqrt, one division, and one set-up (c, g, sin φ, cos φ) for both vectors.
template <class S>
[[gnu::always_inline]] inline void carry_history(BasicContactState<S>& s, const VecOf<S>& n,
                                                 std::type_identity_t<S> dspin) {
  using V = VecOf<S>;
  const MaskOf<S> fresh = is_zero(s.n);  // a new contact: nothing stored yet
  if (all_lanes(fresh)) {
    s.n = n;
    return;
  }
  const V& a = s.n;
  const S c = dot(a, n);
  const MaskOf<S> direct = c > 0.0;
  V F, M;
  if (any_lane(direct)) {
    S sn = 0.0, cs = 1.0;
    detail::sin_cos(dspin, sn, cs);
    const S inv_1pc = 1.0 / (1.0 + c);
    const V g = (cs * (a + n) - sn * cross(a, n)) * inv_1pc;
    F = cs * s.F_s + sn * cross(n, s.F_s) - dot(n, s.F_s) * g;
    M = cs * s.M_r + sn * cross(n, s.M_r) - dot(n, s.M_r) * g;
  }
  // The normal turned by ≥ 90° in one step (not physical, but defined): Rodrigues.
  for_each_lane(!direct && !fresh, [&](int l) {
    const Vec3 al = lane(a, l), nl = lane(n, l);
    const double phi = lane(dspin, l);
    set_lane(F, l, rotate_about(rotate_minimal(lane(s.F_s, l), al, nl), nl, phi));
    set_lane(M, l, rotate_about(rotate_minimal(lane(s.M_r, l), al, nl), nl, phi));
  });
  s.F_s = select(fresh, s.F_s, detail::onto_plane_keep_length(F, n));
  s.M_r = select(fresh, s.M_r, detail::onto_plane_keep_length(M, n));
  s.n = n;
}

namespace detail {

// One of Table 1's rows 2–4: the incremental spring `stored` (a vector in the tangent plane,
// or a signed scalar about n) of stiffness K, capped at `cap` — where K > 0 (elsewhere it does
// not exist and stays as it is) — and its dashpot c Δ/Δt, active only while elastic. `total`
// receives the elastic value plus the dashpot (zero where the spring does not exist). Returns
// the lanes at the limit; adds the plastic and viscous work when the pointers are set.
template <bool Dashpots, class S, class T>
[[gnu::always_inline]] inline MaskOf<S> spring_row(T& stored, T& total, const T& increment, S K,
                                                   S cap, S c, S inv_dt, S* plastic, S* viscous) {
  constexpr bool scalar = std::is_same_v<T, S>;
  const MaskOf<S> on = K > 0.0;
  if (!any_lane(on)) return MaskOf<S>{false};
  T value = stored;
  S work = plastic ? *plastic : S(0.0);
  MaskOf<S> limit;
  if constexpr (scalar) {
    limit = on && capped_scalar_spring(value, increment, K, cap, plastic ? &work : nullptr);
  } else {
    limit = on && capped_vector_spring(value, increment, K, cap, plastic ? &work : nullptr);
  }
  stored = select(on, value, stored);
  total = select(on, stored, T{});
  if (plastic) *plastic = select(on, work, *plastic);
  if constexpr (Dashpots) {
    const MaskOf<S> damp = on && !limit && c > 0.0;
    if (any_lane(damp)) {
      const T dashpot = -c * inv_dt * increment;
      total = select(damp, total + dashpot, total);
      S power;  // the dashpot's work on the increment
      if constexpr (scalar) {
        power = dashpot * increment;
      } else {
        power = dot(dashpot, increment);
      }
      if (viscous) *viscous = select(damp, *viscous - power, *viscous);
    }
  }
  return limit;
}

}  // namespace detail

// --- the composed law -------------------------------------------------------------------------

// One step of one contact (or of a pack of contacts). Updates the history in `s` and returns
// forces, moments and the step's dissipation (left zero when Energy is false: the forces and
// the history are the same either way). Dashpots = false compiles the dashpot terms out: only
// for contacts whose c_n, c_s, c_r, c_t are all zero (then the result is the same bits as
// with true). A contact that is not touching must be discarded by the caller.
template <bool Energy, bool Dashpots, class S>
[[gnu::always_inline]] inline BasicContactResult<S> evaluate_as(const BasicContactParams<S>& p,
                                                                BasicContactState<S>& s,
                                                                const BasicContactMotion<S>& m) {
  using V = VecOf<S>;
  BasicContactResult<S> r;
  BasicDissipation<S>* d = Energy ? &r.dissipated : nullptr;
  S* const viscous = d ? &d->D_visc : nullptr;
  const V& n = m.n;

  carry_history(s, n, m.dspin);  // docs/contact-model.md, "History in a moving contact frame"

  // Normal (Table 1, row 1).
  BasicNormalForce<S> fn;
  if constexpr (Dashpots) {
    fn = normal_force(p, m.u_n, m.du_n, m.dt, viscous);
  } else {
    fn.elastic = p.K_n * m.u_n;
    fn.total = fn.elastic;
  }
  r.F_n_elastic = fn.elastic;
  r.F_n = fn.total;
  [[maybe_unused]] S inv_dt = 0.0;
  if constexpr (Dashpots) inv_dt = select(m.dt > 0.0, 1.0 / m.dt, S(0.0));

  // Tangential (Table 1, row 2): F_s ← F_s − K_s Δu_s, |F_s| ≤ μ F_n.
  r.sliding = detail::spring_row<Dashpots>(s.F_s, r.F_s, m.du_s, p.K_s, p.mu * fn.elastic, p.c_s,
                                           inv_dt, d ? &d->D_s : nullptr, viscous);

  // Rolling and twisting parts of the relative rotation (Eq. 33).
  const S dtheta_t = dot(m.dtheta, n);
  const V dtheta_r = m.dtheta - dtheta_t * n;

  // Rolling (Table 1, row 3): M_r ← M_r − K_r Δθ_r, |M_r| ≤ ζ_c F_n R / 4.
  r.rolling = detail::spring_row<Dashpots>(s.M_r, r.M_r, dtheta_r, p.K_r,
                                           p.roll_cap_per_Fn * fn.elastic, p.c_r, inv_dt,
                                           d ? &d->D_r : nullptr, viscous);

  // Twisting (Table 1, row 4): M_t ← M_t − K_t Δθ_t, |M_t| ≤ 0.65 μ F_n R.
  r.twisting = detail::spring_row<Dashpots>(s.M_t, r.M_t, dtheta_t, p.K_t,
                                            p.twist_cap_per_Fn * fn.elastic, p.c_t, inv_dt,
                                            d ? &d->D_t : nullptr, viscous);

  // Forces and moments on i and j (docs/contact-model.md, "Forces and moments"):
  // T_i = (−r'_i n) × F_s + M, T_j = (r'_j n) × (−F_s) − M, both from the one cross product
  // n × F_s.
  r.force_i = r.F_n * n + r.F_s;
  const V moment_i = r.M_r + r.M_t * n;
  const V nxF = cross(n, r.F_s);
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

// Elastic energy stored in a contact, per direction (Eq. 37) [J]; the same names (and this
// type) in the ledger's sums, a sample's state and the history.csv columns.
struct ElasticEnergy {
  double E_n = 0.0;  // normal: F_n²/(2 K_n) with the elastic F_n
  double E_s = 0.0;  // tangential: |F_s|²/(2 K_s)
  double E_r = 0.0;  // rolling: |M_r|²/(2 K_r)
  double E_t = 0.0;  // twisting: M_t²/(2 K_t)
  double total() const { return E_n + E_s + E_r + E_t; }
};
inline ElasticEnergy& operator+=(ElasticEnergy& a, const ElasticEnergy& b) {
  a.E_n += b.E_n;
  a.E_s += b.E_s;
  a.E_r += b.E_r;
  a.E_t += b.E_t;
  return a;
}
ElasticEnergy elastic_energy(const ContactParams& p, const ContactState& s, double u_n);

}  // namespace granlab::contact
