#pragma once
// The rolling reference curve of Jiang, Shen & Wang (2015), Eq. 18 (paper Fig. 4).
//
// All quantities here are dimensionless: rotations are in units of theta_r0 = F_n / (K_n R)
// (the rotation at which the far edge of the contact disc separates, Eq. 15) and moments in
// units of M_r0 = F_n R / 4 (Eq. 15). With K_r = K_n R^2 / 4 the elastic branch is M = theta.
//
// Beyond theta = 1 the contact width shrinks to L = a R with a going from 2 (whole disc) down
// to 0, and the curve is given parametrically in a (Eq. 18). theta(a) is strictly decreasing on
// (0, 2]: d theta / d a = -pi C3 / D^2 with C3 > 0 (C3 is the area of the loaded circular
// segment), so it can be inverted by bisection on a.

namespace granlab::theory {

// One point of the reference curve (dimensionless).
struct RollingPoint {
  double theta_ratio;   // theta_r / theta_r0
  double moment_ratio;  // M_r / M_r0
};

// The point of Eq. 18 at contact-width parameter a = L / R, a in (0, 2]. a = 2 gives (1, 1);
// a -> 0 gives theta -> infinity and M -> 4. Throws std::invalid_argument outside (0, 2].
RollingPoint rolling_point(double a);

// d(theta_r / theta_r0) / da along Eq. 18 (negative on (0, 2)). Throws outside (0, 2].
double rolling_dtheta_da(double a);

// Eq. 18 in the parameter u = sqrt(2 - a), u in [0, sqrt(2)): the same curve with 2 - a = u^2
// carried exactly, which keeps it accurate near a = 2 (theta -> 1+), where Eq. 18's square
// roots are singular in a but analytic in u. Also gives d(theta/theta0)/du (>= 0).
struct RollingPointU {
  double theta_ratio;
  double moment_ratio;
  double dtheta_du;
};
RollingPointU rolling_point_at_u(double u);

// The a in (0, 2] at which theta(a) = theta_ratio, for theta_ratio >= 1 (bisection on a).
// Throws std::invalid_argument for theta_ratio < 1 or NaN.
double rolling_width_at(double theta_ratio);

// The reference M_r / M_r0 at theta_r / theta_r0 >= 0: the elastic branch M = theta for
// theta <= 1 (Eq. 15), Eq. 18 beyond (inverted numerically); 4 at +infinity.
double rolling_moment(double theta_ratio);

namespace detail {

// Numerator and denominator of Eq. 18: M = numerator / denominator, theta = pi / denominator,
// with denominator D = 2 C1 + C2 C3 and numerator N = 8 C1 C2 + C4. Also dD/da (= C3).
struct RollingTerms {
  double denominator;
  double numerator;
  double denominator_slope;
};

// Eq. 18's C1..C4 evaluated as written. Both D and N vanish like a^(5/2) as a -> 0 while their
// terms are O(a^(1/2)), so the relative rounding error grows like eps / a^2.
RollingTerms rolling_terms_closed_form(double a);
RollingTerms rolling_terms_closed_form(double a, double two_minus_a);  // 2 - a given exactly

// Taylor expansion of the same D and N about a = 0 (truncated after a^(5/2 + 8)), used for
// small a where the closed form cancels.
RollingTerms rolling_terms_series(double a);

// Below this a the series is used, above it the closed form (both ~1e-14 relative there).
inline constexpr double kSeriesBelow = 0.1;

}  // namespace detail

}  // namespace granlab::theory
