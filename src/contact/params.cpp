#include "contact/params.hpp"

#include <cmath>
#include <numbers>

namespace granlab::contact {

namespace {

// The rolling and twisting dashpots of Table 1, given c_n and c_s, with the springs
// (set_rotational_springs).
void set_rotational_dashpots(ContactParams& p, bool rolling, bool twisting) {
  const double R2 = p.R * p.R;
  if (rolling) p.c_r = 0.25 * R2 * p.c_n;  // c_r = ¼ R² c_n (Table 1)
  if (twisting) p.c_t = 0.5 * R2 * p.c_s;  // c_t = ½ R² c_s (Table 1)
}

}  // namespace

ContactParams sphere_sphere_params(const ModelParams& m, double r_i, double r_j) {
  ContactParams p = sphere_sphere_springs(m, r_i, r_j);
  p.c_n = m.c_n;
  p.c_s = m.c_s;
  set_rotational_dashpots(p, m.rolling && p.R > 0.0, m.twisting && p.R > 0.0);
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
  const bool rolling = w.rolling && m.rolling, twisting = w.twisting && m.twisting && w.mu > 0.0;
  set_rotational_springs(p, m, p.R > 0.0, rolling, twisting);
  set_rotational_dashpots(p, rolling && p.R > 0.0, twisting && p.R > 0.0);
  return p;
}

double normal_damping_from_restitution(double eta, double K_n, double reduced_mass) {
  const double l = std::log(eta);  // Eq. 2b
  return 2.0 * std::sqrt(K_n * reduced_mass) * std::abs(l) / std::sqrt(l * l + std::numbers::pi * std::numbers::pi);
}

}  // namespace granlab::contact
