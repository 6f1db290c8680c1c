#pragma once
// Per-contact parameters, computed once when a contact forms (the YADE "phys" step):
// geometry → stiffnesses, strengths and damping coefficients of the four interactions.

#include "contact/model.hpp"

namespace granlab::contact {

struct ContactParams {
  double r_bar = 0.0;  // common radius 2 r_i r_j/(r_i + r_j) (Eq. 35) [m]
  double R = 0.0;      // contact-disc radius β r̄ (Eq. 34) [m]
  double K_n = 0.0;    // normal stiffness 2 r̄ E [N/m]
  double K_s = 0.0;    // tangential stiffness K_n/ξ [N/m]; 0 = no tangential spring
  double K_r = 0.0;    // rolling stiffness ¼ K_n R² [N m/rad]; 0 = no rolling resistance
  double K_t = 0.0;    // twisting stiffness ½ K_s R² [N m/rad]; 0 = no twisting resistance
  double mu = 0.0;     // friction: tangential cap μ F_n, twisting cap 0.65 μ F_n R [-]
  double roll_cap_per_Fn = 0.0;   // rolling cap / F_n = ζ_c R / 4 [m]
  double twist_cap_per_Fn = 0.0;  // twisting cap / F_n = 0.65 μ R [m]
  double c_n = 0.0;    // normal dashpot [N s/m]
  double c_s = 0.0;    // tangential dashpot [N s/m]
  double c_r = 0.0;    // rolling dashpot ¼ R² c_n [N m s/rad]
  double c_t = 0.0;    // twisting dashpot ½ R² c_s [N m s/rad]
};

// Sphere–sphere contact between radii r_i and r_j [m] (Table 1, Eqs. 34–35).
ContactParams sphere_sphere_params(const ModelParams& m, double r_i, double r_j);

// Sphere–wall contact of a sphere of radius r_i [m] with a plane (r̄ → 2 r_i).
ContactParams sphere_wall_params(const ModelParams& m, const WallModel& w, double r_i);

}  // namespace granlab::contact
