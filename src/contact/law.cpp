#include "contact/law.hpp"

#include <algorithm>
#include <cmath>

#include "core/rotation.hpp"

namespace granlab::contact {

NormalForce normal_force(const ContactParams& p, double u_n, double du_n, double dt,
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

bool capped_vector_spring(Vec3& F, const Vec3& increment, double K, double cap, double* plastic) {
  F -= K * increment;  // trial: F ← F − K Δu (Table 1)
  const double trial2 = norm2(F);
  if (trial2 <= cap * cap) return false;
  const double trial = std::sqrt(trial2);
  F *= cap / trial;  // scaled back onto the cap: the excess is plastic
  if (plastic) *plastic += cap * (trial - cap) / K;  // spec §6: D_p += F_cap (|F_trial| − F_cap)/K
  return true;
}

bool capped_scalar_spring(double& M, double increment, double K, double cap, double* plastic) {
  M -= K * increment;
  const double trial = std::abs(M);
  if (trial <= cap) return false;
  M = std::copysign(cap, M);
  if (plastic) *plastic += cap * (trial - cap) / K;
  return true;
}

namespace {

// Keep a carried vector exactly in the tangent plane of n with its length unchanged.
Vec3 onto_plane_keep_length(const Vec3& v, const Vec3& n) {
  const double len2 = norm2(v);
  if (len2 == 0.0) return v;
  const Vec3 t = tangential_part(v, n);
  const double t2 = norm2(t);
  if (t2 == 0.0) return Vec3{};
  return t * std::sqrt(len2 / t2);
}

}  // namespace

void carry_history(ContactState& s, const Vec3& n, double dspin) {
  if (s.n == Vec3{}) {  // a new contact: nothing stored yet
    s.n = n;
    return;
  }
  s.F_s = rotate_minimal(s.F_s, s.n, n);
  s.M_r = rotate_minimal(s.M_r, s.n, n);
  if (dspin != 0.0) {
    s.F_s = rotate_about(s.F_s, n, dspin);
    s.M_r = rotate_about(s.M_r, n, dspin);
  }
  s.F_s = onto_plane_keep_length(s.F_s, n);
  s.M_r = onto_plane_keep_length(s.M_r, n);
  s.n = n;
}

ContactResult evaluate(const ContactParams& p, ContactState& s, const ContactMotion& m,
                       bool track_energy) {
  ContactResult r;
  // With energy tracking off nothing is accumulated; the forces must come out identical.
  Dissipation* d = track_energy ? &r.dissipated : nullptr;
  double* const viscous = d ? &d->viscous : nullptr;
  const Vec3& n = m.n;
  const double inv_dt = m.dt > 0.0 ? 1.0 / m.dt : 0.0;

  carry_history(s, n, m.dspin);  // spec §5

  // Normal (Table 1, row 1).
  const NormalForce fn = normal_force(p, m.u_n, m.du_n, m.dt, viscous);
  r.F_n_elastic = fn.elastic;
  r.F_n = fn.total;

  // Tangential (Table 1, row 2): F_s ← F_s − K_s Δu_s, |F_s| ≤ μ F_n.
  if (p.K_s > 0.0) {
    r.sliding = capped_vector_spring(s.F_s, m.du_s, p.K_s, p.mu * fn.elastic, d ? &d->plastic_s : nullptr);
    r.F_s = s.F_s;
    if (!r.sliding && p.c_s > 0.0) {  // dashpot only while elastic
      const Vec3 dashpot = -p.c_s * inv_dt * m.du_s;
      r.F_s += dashpot;
      if (d) d->viscous -= dot(dashpot, m.du_s);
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
    if (!r.rolling && p.c_r > 0.0) {
      const Vec3 dashpot = -p.c_r * inv_dt * dtheta_r;
      r.M_r += dashpot;
      if (d) d->viscous -= dot(dashpot, dtheta_r);
    }
  }

  // Twisting (Table 1, row 4): M_t ← M_t − K_t Δθ_t, |M_t| ≤ 0.65 μ F_n R.
  if (p.K_t > 0.0) {
    r.twisting = capped_scalar_spring(s.M_t, dtheta_t, p.K_t, p.twist_cap_per_Fn * fn.elastic,
                                      d ? &d->plastic_t : nullptr);
    r.M_t = s.M_t;
    if (!r.twisting && p.c_t > 0.0) {
      const double dashpot = -p.c_t * inv_dt * dtheta_t;
      r.M_t += dashpot;
      if (d) d->viscous -= dashpot * dtheta_t;
    }
  }

  // Forces and moments on i and j (spec §4).
  r.force_i = r.F_n * n + r.F_s;
  const Vec3 moment_i = r.M_r + r.M_t * n;
  r.torque_i = cross(-m.arm_i * n, r.F_s) + moment_i;
  r.torque_j = cross(m.arm_j * n, -r.F_s) - moment_i;
  return r;
}

ElasticEnergy elastic_energy(const ContactParams& p, const ContactState& s, double u_n) {
  ElasticEnergy e;
  e.normal = 0.5 * p.K_n * u_n * u_n;  // F_n²/(2K_n) with F_n = K_n u_n
  if (p.K_s > 0.0) e.tangential = 0.5 * norm2(s.F_s) / p.K_s;
  if (p.K_r > 0.0) e.rolling = 0.5 * norm2(s.M_r) / p.K_r;
  if (p.K_t > 0.0) e.twisting = 0.5 * s.M_t * s.M_t / p.K_t;
  return e;
}

}  // namespace granlab::contact
