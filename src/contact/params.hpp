#pragma once
// Per-contact parameters, computed once when a contact forms (the YADE "phys" step):
// geometry → stiffnesses, strengths and damping coefficients of the four interactions.

#include "contact/model.hpp"
#include "core/lanes.hpp"

namespace granlab::contact {

// S: double for one contact, or a pack of lanes (core/lanes.hpp) for several at once.
template <class S>
struct BasicContactParams {
  S r_bar{0.0};  // common radius 2 r_i r_j/(r_i + r_j) (Eq. 35) [m]
  S R{0.0};      // contact-disc radius β r̄ (Eq. 34) [m]
  S K_n{0.0};    // normal stiffness 2 r̄ E [N/m]
  S K_s{0.0};    // tangential stiffness K_n/ξ [N/m]; 0 = no tangential spring
  S K_r{0.0};    // rolling stiffness ¼ K_n R² [N m/rad]; 0 = no rolling resistance
  S K_t{0.0};    // twisting stiffness ½ K_s R² [N m/rad]; 0 = no twisting resistance
  S mu{0.0};     // friction: tangential cap μ F_n, twisting cap 0.65 μ F_n R [-]
  S roll_cap_per_Fn{0.0};   // rolling cap / F_n = ζ_c R / 4 [m]
  S twist_cap_per_Fn{0.0};  // twisting cap / F_n = 0.65 μ R [m]
  S c_n{0.0};    // normal dashpot [N s/m]
  S c_s{0.0};    // tangential dashpot [N s/m]
  S c_r{0.0};    // rolling dashpot ¼ R² c_n [N m s/rad]
  S c_t{0.0};    // twisting dashpot ½ R² c_s [N m s/rad]
};
using ContactParams = BasicContactParams<double>;

// The parameters the law reads, each named once, by how often it reads them: the springs and
// their limits at every step (for_each_spring_param), the dashpots only when a contact has
// them (for_each_dashpot_param). r̄ and R are never read by the law (they only derive the
// others). Each field is given to f as an accessor, field(p) → p.<name>, for any struct that
// has the names (BasicContactParams<S> of any lane type).
template <class F>
[[gnu::always_inline]] inline void for_each_spring_param(F&& f) {
  f([](auto& p) -> auto& { return p.K_n; });
  f([](auto& p) -> auto& { return p.K_s; });
  f([](auto& p) -> auto& { return p.K_r; });
  f([](auto& p) -> auto& { return p.K_t; });
  f([](auto& p) -> auto& { return p.mu; });
  f([](auto& p) -> auto& { return p.roll_cap_per_Fn; });
  f([](auto& p) -> auto& { return p.twist_cap_per_Fn; });
}
template <class F>
[[gnu::always_inline]] inline void for_each_dashpot_param(F&& f) {
  f([](auto& p) -> auto& { return p.c_n; });
  f([](auto& p) -> auto& { return p.c_s; });
  f([](auto& p) -> auto& { return p.c_r; });
  f([](auto& p) -> auto& { return p.c_t; });
}

// The rolling and twisting springs and limits of Table 1 for a disc of radius p.R, given
// p.K_n, p.K_s and p.mu: those of `rolling` and of `twisting` where the disc has a radius
// (`disc`); the others stay zero. S: double for one contact, a pack for several (each lane
// with the bits of the one-contact formula).
template <class S>
[[gnu::always_inline]] inline void set_rotational_springs(BasicContactParams<S>& p, const ModelParams& m,
                                                          const MaskOf<S>& disc, bool rolling,
                                                          bool twisting) {
  const S R2 = p.R * p.R;
  if (rolling) {
    p.K_r = select(disc, 0.25 * p.K_n * R2, S(0.0));                  // K_r = ¼ K_n R²
    p.roll_cap_per_Fn = select(disc, 0.25 * m.zeta_c * p.R, S(0.0));  // M_r,max = ζ_c F_n R / 4
  }
  if (twisting) {
    p.K_t = select(disc,
                   m.equal_stiffness ? 0.25 * p.K_n * R2  // Fig. 19 variant: K_t = K_r
                                     : 0.5 * p.K_s * R2,  // K_t = ½ K_s R²
                   S(0.0));
    p.twist_cap_per_Fn = select(disc, 0.65 * p.mu * p.R, S(0.0));  // M_t,max = 0.65 μ F_n R (Eq. 31)
  }
}

// The geometry, springs and limits of a sphere–sphere contact between radii r_i and r_j [m]
// (Table 1, Eqs. 34–35): r̄, R and the fields of for_each_spring_param; the dashpots stay
// zero. For one contact (S = double; sphere_sphere_params adds the dashpots) or for a pack:
// the pair pass derives a pack's springs from the radii it has gathered.
template <class S>
[[gnu::always_inline]] inline BasicContactParams<S> sphere_sphere_springs(const ModelParams& m,
                                                                         const S& r_i, const S& r_j) {
  BasicContactParams<S> p;
  p.r_bar = 2.0 * r_i * r_j / (r_i + r_j);  // Eq. 35
  p.R = m.beta * p.r_bar;                    // Eq. 34
  p.K_n = 2.0 * p.r_bar * m.E;               // Table 1
  p.K_s = p.K_n / m.xi;                      // ξ = K_n / K_s
  p.mu = m.mu;
  set_rotational_springs(p, m, p.R > 0.0, m.rolling, m.twisting);
  return p;
}

// Sphere–sphere contact between radii r_i and r_j [m] (Table 1, Eqs. 34–35).
ContactParams sphere_sphere_params(const ModelParams& m, double r_i, double r_j);

// Sphere–wall contact of a sphere of radius r_i [m] with a plane (r̄ → 2 r_i).
ContactParams sphere_wall_params(const ModelParams& m, const WallModel& w, double r_i);

}  // namespace granlab::contact
