#include "theory/twisting_curve.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace granlab::theory {

double twisting_moment(double theta_ratio) {
  if (std::isnan(theta_ratio) || theta_ratio < 0.0) {
    throw std::invalid_argument("twisting_moment: theta/theta0 = " + std::to_string(theta_ratio) +
                                " must be >= 0");
  }
  if (theta_ratio <= 1.0) return theta_ratio;  // elastic branch, Eq. 27: M_t = K_t theta_t
  // Eq. 30 (dimensionless): M_t/M_t0 = 4/3 - (1/3) (theta_t/theta_t0)^-3.
  return 4.0 / 3.0 - 1.0 / (3.0 * theta_ratio * theta_ratio * theta_ratio);
}

}  // namespace granlab::theory
