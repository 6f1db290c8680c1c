#pragma once
// The elastic-perfectly-plastic (EPP) plateau b from equal work (Jiang, Shen & Wang 2015,
// Section 2, Figs. 4 and 6): the simplified law M = min(theta, b) (dimensionless, theta in units
// of theta_0, M in units of M_0) must do the same work as the reference curve between
// theta = 0 and theta = X, the upper limit (the paper takes X = 5).
//
// For rolling b is the local crushing parameter zeta_c (in units of M_r0 = F_n R / 4); for
// twisting b is the plateau in units of M_t0 = mu F_n R / 2 (the paper's 0.65 mu F_n R is
// 1.3 M_t0).

namespace granlab::theory {

inline constexpr double kDefaultUpper = 5.0;        // the paper's upper limit theta/theta0 = 5
inline constexpr double kDefaultTolerance = 1e-12;  // work-integral tolerance, units of X^2/2

// Work of the EPP law, integral_0^X min(theta, b) d theta = X b - b^2 / 2, for 0 <= b <= X.
double epp_work(double plateau, double upper);

// The b in [0, X] with epp_work(b, X) = work; needs 0 <= work <= X^2 / 2.
double plateau_for_work(double work, double upper);

// Work of the reference curves, integral_0^X M_ref(theta) d theta, computed numerically:
// 1/2 for the elastic part plus the integral of the hardening branch beyond theta = 1.
// Rolling (Eq. 18) integrates in the curve's own parameter, a = 2 - u^2, u in [0, sqrt(2 - a_X)]
// (theta(a_X) = X): integral M dtheta = integral M(a(u)) (dtheta/da)(-2u) du, whose integrand is
// smooth in u (the square roots of Eq. 18 are analytic in u). Twisting (Eq. 30) integrates in
// theta. The quadrature's absolute tolerance is tolerance * X^2 / 2 (X^2 / 2 bounds the work:
// it is the work of the elastic line); the plateau's error is that over X - b.
double rolling_reference_work(double upper, double tolerance = kDefaultTolerance);
double twisting_reference_work(double upper, double tolerance = kDefaultTolerance);

// The equal-work plateaus at upper limit X (> 1).
double rolling_plateau(double upper = kDefaultUpper, double tolerance = kDefaultTolerance);
double twisting_plateau(double upper = kDefaultUpper, double tolerance = kDefaultTolerance);

}  // namespace granlab::theory
