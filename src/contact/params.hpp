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
// has the names (BasicContactParams<S> of any lane type, or a table's hot copy of the springs).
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

// Sphere–sphere contact between radii r_i and r_j [m] (Table 1, Eqs. 34–35).
ContactParams sphere_sphere_params(const ModelParams& m, double r_i, double r_j);

// Sphere–wall contact of a sphere of radius r_i [m] with a plane (r̄ → 2 r_i).
ContactParams sphere_wall_params(const ModelParams& m, const WallModel& w, double r_i);

}  // namespace granlab::contact
