#include "contact/params.hpp"

#include <cmath>
#include <numbers>

namespace granlab::contact {

namespace {

// Rolling and twisting rows of Table 1 for a disc of radius R, given K_n, K_s, c_n, c_s.
void set_rotational_rows(ContactParams& p, const ModelParams& m, bool rolling, bool twisting) {
  const double R2 = p.R * p.R;
  if (rolling) {
    p.K_r = 0.25 * p.K_n * R2;                // K_r = ¼ K_n R² (Table 1)
    p.roll_cap_per_Fn = 0.25 * m.zeta_c * p.R;  // M_r,max = ζ_c F_n R / 4 (Table 1)
    p.c_r = 0.25 * R2 * p.c_n;                // c_r = ¼ R² c_n (Table 1)
  }
  if (twisting) {
    p.K_t = m.equal_stiffness ? 0.25 * p.K_n * R2  // Fig. 19 variant: K_t = K_r
                              : 0.5 * p.K_s * R2;  // K_t = ½ K_s R² (Table 1)
    p.twist_cap_per_Fn = 0.65 * p.mu * p.R;        // M_t,max = 0.65 μ F_n R (Table 1, Eq. 31)
    p.c_t = 0.5 * R2 * p.c_s;                      // c_t = ½ R² c_s (Table 1)
  }
}

}  // namespace

ContactParams sphere_sphere_params(const ModelParams& m, double r_i, double r_j) {
  ContactParams p;
  p.r_bar = 2.0 * r_i * r_j / (r_i + r_j);  // Eq. 35
  p.R = m.beta * p.r_bar;                    // Eq. 34
  p.K_n = 2.0 * p.r_bar * m.E;               // Table 1
  p.K_s = p.K_n / m.xi;                      // ξ = K_n / K_s
  p.mu = m.mu;
  p.c_n = m.c_n;
  p.c_s = m.c_s;
  set_rotational_rows(p, m, m.rolling && p.R > 0.0, m.twisting && p.R > 0.0);
  return p;
}

ContactParams sphere_wall_params(const ModelParams& m, const WallModel& w, double r_i) {
  ContactParams p;
  p.r_bar = 2.0 * r_i;  // Eq. 35 with r_j → ∞
  p.R = m.beta * p.r_bar;
  p.K_n = w.K_n > 0.0 ? w.K_n : 2.0 * p.r_bar * m.E;
  p.c_n = m.c_n;
  if (w.mu > 0.0) {
    p.K_s = p.K_n / m.xi;
    p.mu = w.mu;
    p.c_s = m.c_s;
  }
  set_rotational_rows(p, m, w.rolling && m.rolling && p.R > 0.0,
                      w.twisting && m.twisting && w.mu > 0.0 && p.R > 0.0);
  return p;
}

double normal_damping_from_restitution(double eta, double K_n, double reduced_mass) {
  const double l = std::log(eta);  // Eq. 2b
  return 2.0 * std::sqrt(K_n * reduced_mass) * std::abs(l) / std::sqrt(l * l + std::numbers::pi * std::numbers::pi);
}

}  // namespace granlab::contact
