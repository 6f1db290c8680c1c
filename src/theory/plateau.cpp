#include "theory/plateau.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "theory/quadrature.hpp"
#include "theory/rolling_curve.hpp"
#include "theory/twisting_curve.hpp"

namespace granlab::theory {

namespace {

void check_upper(double upper, const char* where) {
  if (!(upper > 1.0) || !std::isfinite(upper)) {
    throw std::invalid_argument(std::string(where) + ": upper limit X = " + std::to_string(upper) +
                                " must be finite and > 1");
  }
}

// The quadrature's absolute tolerance: `tolerance` in units of the elastic work X^2 / 2.
double absolute(double tolerance, double upper) {
  return tolerance * 0.5 * upper * upper;
}

double checked(const QuadratureResult& r, const char* where) {
  if (!r.converged || !std::isfinite(r.value)) {
    throw std::runtime_error(std::string(where) + ": quadrature did not converge");
  }
  return r.value;
}

}  // namespace

double epp_work(double plateau, double upper) {
  if (!(plateau >= 0.0 && plateau <= upper)) {
    throw std::invalid_argument("epp_work: plateau b = " + std::to_string(plateau) +
                                " must be in [0, X = " + std::to_string(upper) + "]");
  }
  // integral_0^b theta d theta + integral_b^X b d theta.
  return upper * plateau - 0.5 * plateau * plateau;
}

double plateau_for_work(double work, double upper) {
  const double most = 0.5 * upper * upper;  // work of the purely elastic line, b = X
  if (!(work >= 0.0 && work <= most)) {
    throw std::invalid_argument("plateau_for_work: work " + std::to_string(work) +
                                " must be in [0, X^2/2 = " + std::to_string(most) + "]");
  }
  // Root in [0, X] of b^2/2 - X b + work = 0, i.e. b = X - sqrt(X^2 - 2 work), written without
  // the cancellation of the difference.
  return 2.0 * work / (upper + std::sqrt(upper * upper - 2.0 * work));
}

double rolling_reference_work(double upper, double tolerance) {
  check_upper(upper, "rolling_reference_work");
  const double a_upper = rolling_width_at(upper);
  const double u_upper = std::sqrt(2.0 - a_upper);
  // Eq. 18 along a = 2 - u^2: integral_1^X M dtheta = integral_0^u_X M (dtheta/du) du.
  const auto integrand = [](double u) {
    const RollingPointU p = rolling_point_at_u(u);
    return p.moment_ratio * p.dtheta_du;
  };
  const double hardening =
      checked(integrate_adaptive_simpson(integrand, 0.0, u_upper, absolute(tolerance, upper)),
              "rolling_reference_work");
  return 0.5 + hardening;  // 0.5 = integral_0^1 theta d theta (elastic branch, Eq. 15)
}

double twisting_reference_work(double upper, double tolerance) {
  check_upper(upper, "twisting_reference_work");
  const double hardening =
      checked(integrate_adaptive_simpson(twisting_moment, 1.0, upper, absolute(tolerance, upper)),
              "twisting_reference_work");
  return 0.5 + hardening;  // 0.5 = integral_0^1 theta d theta (elastic branch, Eq. 27)
}

double rolling_plateau(double upper, double tolerance) {
  return plateau_for_work(rolling_reference_work(upper, tolerance), upper);
}

double twisting_plateau(double upper, double tolerance) {
  return plateau_for_work(twisting_reference_work(upper, tolerance), upper);
}

}  // namespace granlab::theory
