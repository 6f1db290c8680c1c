#pragma once
// The Jiang–Shen–Wang (2015) contact law (Table 1), as small pure functions per direction,
// composed in the fixed order of spec §3: carry history → normal → tangential → rolling →
// twisting, each using the new elastic normal force.

#include "contact/motion.hpp"
#include "contact/params.hpp"
#include "contact/state.hpp"
#include "core/vec3.hpp"

namespace granlab::contact {

// Energy dissipated in one step, per mechanism [J] (Eqs. 37–40, spec §6).
struct Dissipation {
  double plastic_s = 0.0;  // tangential sliding
  double plastic_r = 0.0;  // rolling at the rolling limit
  double plastic_t = 0.0;  // twisting at the twisting limit
  double viscous = 0.0;    // all four dashpots (normal + tangential + rolling + twisting)
};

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
NormalForce normal_force(const ContactParams& p, double u_n, double du_n, double dt,
                         double* viscous);

// An incremental spring with a cap on the norm of its (vector) value: F ← F − K Δu; if
// |F| > cap, F is scaled back onto the cap and cap (|F_trial| − cap)/K is added to *plastic
// (may be null).
// Used for the tangential force and the rolling moment. Returns true when at the limit.
bool capped_vector_spring(Vec3& F, const Vec3& increment, double K, double cap, double* plastic);
// The same for a signed scalar (the twisting moment).
bool capped_scalar_spring(double& M, double increment, double K, double cap, double* plastic);

// --- the composed law -------------------------------------------------------------------------

// Rotate the stored tangential force and rolling moment with the contact (spec §5): by the
// rotation taking the previous normal onto motion.n, then about motion.n by motion.dspin;
// they are kept exactly in the tangent plane with their lengths unchanged.
void carry_history(ContactState& s, const Vec3& n, double dspin);

// One step of one contact. Updates the history in `s` and returns forces, moments and the
// step's dissipation (left zero when track_energy is false: the forces and the history are
// the same either way). A contact that is not touching must be discarded by the caller.
ContactResult evaluate(const ContactParams& p, ContactState& s, const ContactMotion& m,
                       bool track_energy = true);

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
