#include "measurements/wall_stress.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <string>

#include "core/error.hpp"

namespace granlab::measurements {

namespace {

void check_box(const WallBox& box, const char* which) {
  for (int k = 0; k < 3; ++k) {
    if (!(box.length_m(k) > 0.0)) {
      std::ostringstream s;
      s << which << " box side " << "xyz"[k] << " = " << box.length_m(k) << " m must be > 0";
      throw Error(s.str());
    }
  }
}

}  // namespace

WallStress wall_stress(const WallForces& f, const WallBox& box) {
  check_box(box, "wall stress:");
  const double lx = box.length_m(0), ly = box.length_m(1), lz = box.length_m(2);
  WallStress s;
  // Stress = wall force / current wall area, mean of the two opposite walls.
  s.sigma_1 = 0.5 * (f.z_lo + f.z_hi) / (lx * ly);
  s.sigma_2 = 0.5 * (f.y_lo + f.y_hi) / (lx * lz);
  s.sigma_3 = 0.5 * (f.x_lo + f.x_hi) / (ly * lz);
  s.q = s.sigma_1 - s.sigma_3;
  s.p = (s.sigma_1 + s.sigma_2 + s.sigma_3) / 3.0;
  const double sum = s.sigma_1 + s.sigma_3;
  if (sum > 0.0) {
    s.sin_phi_m = std::clamp(s.q / sum, -1.0, 1.0);
    s.phi_m_deg = std::asin(s.sin_phi_m) * 180.0 / std::numbers::pi;
  }
  return s;
}

WallStrain wall_strain(const WallBox& reference, const WallBox& current) {
  check_box(reference, "wall strain: reference");
  check_box(current, "wall strain: current");
  // Engineering strain ε_i = −ΔL_i / L_i0, compression positive.
  const auto eps = [&](int k) {
    return (reference.length_m(k) - current.length_m(k)) / reference.length_m(k);
  };
  WallStrain e;
  e.eps_1 = eps(2);
  e.eps_2 = eps(1);
  e.eps_3 = eps(0);
  e.eps_v = 1.0 - current.volume_m3() / reference.volume_m3();
  e.eps_v_sum = e.eps_1 + e.eps_2 + e.eps_3;
  return e;
}

}  // namespace granlab::measurements
