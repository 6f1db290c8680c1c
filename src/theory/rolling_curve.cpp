#include "theory/rolling_curve.hpp"

#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

namespace granlab::theory {

namespace {

constexpr double kPi = std::numbers::pi;

void check_width(double a, const char* where) {
  if (!(a > 0.0 && a <= 2.0)) {
    throw std::invalid_argument(std::string(where) + ": contact-width parameter a = " +
                                std::to_string(a) + " is outside (0, 2]");
  }
}

// Taylor coefficients of D(a) / (sqrt(2) a^(5/2)) and N(a) / (sqrt(2) a^(5/2)) about a = 0,
// obtained by expanding Eq. 18's C1..C4 (asin, sqrt) in powers of a by hand/computer algebra;
// they are properties of Eq. 18, not fitted numbers. The leading ratio 32/15 : 8/15 = 4 is the
// a -> 0 limit M_r -> 4 M_r0.
constexpr std::array<double, 9> kDenominatorSeries = {
    8.0 / 15.0,      -2.0 / 35.0,     -1.0 / 252.0,       -1.0 / 1584.0,       -5.0 / 36608.0,
    -7.0 / 199680.0, -7.0 / 696320.0, -33.0 / 10584064.0, -143.0 / 139460608.0};
constexpr std::array<double, 9> kNumeratorSeries = {
    32.0 / 15.0,  -8.0 / 7.0,     1.0 / 9.0,      1.0 / 132.0,     1.0 / 832.0,
    1.0 / 3840.0, 7.0 / 104448.0, 3.0 / 155648.0, 11.0 / 1835008.0};

}  // namespace

namespace detail {

RollingTerms rolling_terms_closed_form(double a) {
  return rolling_terms_closed_form(a, 2.0 - a);
}

RollingTerms rolling_terms_closed_form(double a, double two_minus_a) {
  // Eq. 18 (dimensionless). w = sqrt(2a - a^2) is written sqrt(a (2 - a)) with 2 - a passed in
  // exactly, because w has a square-root singularity at a = 2. pi/2 - asin(1 - a) = acos(1 - a)
  // is evaluated as 2 asin(sqrt(a/2)) for a <= 1 and pi - 2 asin(sqrt((2 - a)/2)) for a > 1
  // (exact identities), each accurate where the other is ill-conditioned.
  const double w = std::sqrt(a * two_minus_a);
  const double c = 1.0 - a;
  const double arc = a <= 1.0 ? 2.0 * std::asin(std::sqrt(0.5 * a))
                              : kPi - 2.0 * std::asin(std::sqrt(0.5 * two_minus_a));
  const double c1 = w * w * w / 3.0;                              // C1 = sqrt((2a - a^2)^3) / 3
  const double c2 = a - 1.0;                                      // C2 = a - 1
  const double c3 = arc - c * w;                                  // C3 = pi/2 - asin(1-a) - (1-a) w
  const double c4 = arc + (4.0 * a - 1.0 - 2.0 * a * a) * c * w;  // C4 of Eq. 18
  RollingTerms t{};
  t.denominator = 2.0 * c1 + c2 * c3;  // Eq. 18: theta = pi / (2 C1 + C2 C3)
  t.numerator = 8.0 * c1 * c2 + c4;    // Eq. 18: M = (8 C1 C2 + C4) / (2 C1 + C2 C3)
  // d(2 C1 + C2 C3)/da = 2 (1 - a) w + C3 + (a - 1) 2 w = C3 (since dC3/da = 2 w).
  t.denominator_slope = c3;
  return t;
}

RollingTerms rolling_terms_series(double a) {
  // D = sqrt(2) a^(5/2) sum_k d_k a^k, N = sqrt(2) a^(5/2) sum_k n_k a^k (expansion of Eq. 18);
  // dD/da = sqrt(2) a^(3/2) sum_k (k + 5/2) d_k a^k. Horner from the highest power.
  double d = 0.0;
  double n = 0.0;
  double dd = 0.0;
  for (std::size_t i = kDenominatorSeries.size(); i-- > 0;) {
    d = d * a + kDenominatorSeries[i];
    n = n * a + kNumeratorSeries[i];
    dd = dd * a + (static_cast<double>(i) + 2.5) * kDenominatorSeries[i];
  }
  const double scale = std::numbers::sqrt2 * a * std::sqrt(a);  // sqrt(2) a^(3/2)
  RollingTerms t{};
  t.denominator = scale * a * d;
  t.numerator = scale * a * n;
  t.denominator_slope = scale * dd;
  return t;
}

}  // namespace detail

namespace {

detail::RollingTerms rolling_terms(double a) {
  return a < detail::kSeriesBelow ? detail::rolling_terms_series(a)
                                  : detail::rolling_terms_closed_form(a);
}

}  // namespace

RollingPointU rolling_point_at_u(double u) {
  if (!(u >= 0.0 && u * u < 2.0)) {
    throw std::invalid_argument("rolling_point_at_u: u = " + std::to_string(u) +
                                " is outside [0, sqrt(2))");
  }
  const double two_minus_a = u * u;
  const double a = 2.0 - two_minus_a;
  const detail::RollingTerms t = a < detail::kSeriesBelow
                                     ? detail::rolling_terms_series(a)
                                     : detail::rolling_terms_closed_form(a, two_minus_a);
  // Eq. 18 with a = 2 - u^2; dtheta/du = (dtheta/da)(da/du) = (-pi D'/D^2)(-2u).
  const double d2 = t.denominator * t.denominator;
  return RollingPointU{kPi / t.denominator, t.numerator / t.denominator,
                       2.0 * u * kPi * t.denominator_slope / d2};
}

RollingPoint rolling_point(double a) {
  check_width(a, "rolling_point");
  const detail::RollingTerms t = rolling_terms(a);
  // Eq. 18: theta_r/theta_r0 = pi / D, M_r/M_r0 = N / D.
  return RollingPoint{kPi / t.denominator, t.numerator / t.denominator};
}

double rolling_dtheta_da(double a) {
  check_width(a, "rolling_dtheta_da");
  const detail::RollingTerms t = rolling_terms(a);
  // From Eq. 18: d(pi / D)/da = -pi D' / D^2.
  return -kPi * t.denominator_slope / (t.denominator * t.denominator);
}

double rolling_width_at(double theta_ratio) {
  if (!(theta_ratio >= 1.0) || std::isinf(theta_ratio)) {
    throw std::invalid_argument("rolling_width_at: theta/theta0 = " + std::to_string(theta_ratio) +
                                " must be finite and >= 1");
  }
  if (theta_ratio == 1.0) return 2.0;
  // theta(a) decreases from +infinity (a -> 0) to 1 (a = 2): bracket [lo, hi] with
  // theta(lo) >= theta_ratio >= theta(hi), then bisect until the bracket cannot shrink.
  double hi = 2.0;
  double lo = 1.0;
  while (rolling_point(lo).theta_ratio < theta_ratio) {
    hi = lo;
    lo *= 0.5;
    if (lo < 1e-300) {
      throw std::invalid_argument("rolling_width_at: theta/theta0 = " +
                                  std::to_string(theta_ratio) + " is beyond the curve's range");
    }
  }
  for (int iteration = 0; iteration < 2000; ++iteration) {
    const double mid = 0.5 * (lo + hi);
    if (!(mid > lo && mid < hi)) break;
    if (rolling_point(mid).theta_ratio < theta_ratio) {
      hi = mid;
    } else {
      lo = mid;
    }
  }
  return 0.5 * (lo + hi);
}

double rolling_moment(double theta_ratio) {
  if (std::isnan(theta_ratio) || theta_ratio < 0.0) {
    throw std::invalid_argument("rolling_moment: theta/theta0 = " + std::to_string(theta_ratio) +
                                " must be >= 0");
  }
  if (theta_ratio <= 1.0) return theta_ratio;  // elastic branch, Eq. 15: M_r = K_r theta_r
  if (std::isinf(theta_ratio)) {
    // a -> 0 limit of Eq. 18: the ratio of the leading series coefficients (= 4).
    return kNumeratorSeries[0] / kDenominatorSeries[0];
  }
  return rolling_point(rolling_width_at(theta_ratio)).moment_ratio;
}

}  // namespace granlab::theory
