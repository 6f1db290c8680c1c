// Equal-work elastic-perfectly-plastic plateaus (Jiang, Shen & Wang 2015, Figs. 4 and 6).
#include "theory/plateau.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <initializer_list>
#include <stdexcept>

#include "theory/rolling_curve.hpp"
#include "theory/twisting_curve.hpp"

namespace granlab::theory {
namespace {

// Composite Simpson with n (even) panels: an integration independent of the library's.
double composite_simpson(const std::function<double(double)>& f, double lo, double hi, int n) {
  const double h = (hi - lo) / n;
  double sum = f(lo) + f(hi);
  for (int i = 1; i < n; ++i) sum += (i % 2 == 1 ? 4.0 : 2.0) * f(lo + i * h);
  return sum * h / 3.0;
}

// integral_0^X M_rolling(theta) dtheta done in theta (through the numerical inverse of Eq. 18),
// not in the curve parameter: theta = 1 + (X - 1) t^2 on [1, X] (the substitution smooths the
// (theta - 1)^(5/2) behaviour at theta = 1), plus the elastic 1/2.
double rolling_work_in_theta(double upper, int n) {
  const auto f = [upper](double t) {
    return rolling_moment(1.0 + (upper - 1.0) * t * t) * 2.0 * (upper - 1.0) * t;
  };
  return 0.5 + composite_simpson(f, 0.0, 1.0, n);
}

// integral_0^X min(theta, b) dtheta by quadrature, split at the corner b.
double epp_work_by_quadrature(double plateau, double upper) {
  const auto f = [plateau](double t) { return std::min(t, plateau); };
  return composite_simpson(f, 0.0, plateau, 2) + composite_simpson(f, plateau, upper, 2);
}

// Twisting by hand: integral_0^1 t dt + integral_1^X (4/3 - t^-3 / 3) dt
//   = 1/2 + 4 (X - 1) / 3 + (X^-2 - 1) / 6, and X b - b^2/2 = W gives b = X - sqrt(X^2 - 2W).
double twisting_work_by_hand(double x) {
  return 0.5 + 4.0 * (x - 1.0) / 3.0 + (1.0 / (x * x) - 1.0) / 6.0;
}
double twisting_plateau_by_hand(double x) {
  return x - std::sqrt(x * x - 2.0 * twisting_work_by_hand(x));
}

TEST(Plateau, EppWorkIsTheAreaUnderMinThetaB) {
  for (double x : {2.0, 5.0, 10.0}) {
    for (double b : {0.0, 0.5, 1.0, 1.7, x}) {
      EXPECT_NEAR(epp_work(b, x), epp_work_by_quadrature(b, x), 1e-12);
      EXPECT_NEAR(plateau_for_work(epp_work(b, x), x), b, 1e-12);
    }
  }
  EXPECT_THROW(epp_work(6.0, 5.0), std::invalid_argument);
  EXPECT_THROW(plateau_for_work(12.6, 5.0), std::invalid_argument);  // > X^2 / 2
  EXPECT_THROW(plateau_for_work(-1.0, 5.0), std::invalid_argument);
}

TEST(Plateau, TwistingMatchesTheHandWorkedClosedForm) {
  // At X = 5: W = 851/150, X^2 - 2W = 1024/75, so b = 5 - 32 / sqrt(75) = 5 - 32 sqrt(3) / 15.
  EXPECT_NEAR(twisting_work_by_hand(5.0), 851.0 / 150.0, 1e-14);
  EXPECT_NEAR(twisting_plateau(5.0), 5.0 - 32.0 * std::sqrt(3.0) / 15.0, 1e-12);
  for (double x : {1.01, 1.5, 2.0, 3.0, 4.0, 6.0, 8.0, 10.0, 100.0, 1e4}) {
    EXPECT_NEAR(twisting_reference_work(x), twisting_work_by_hand(x), 1e-12 * x * x) << x;
    EXPECT_NEAR(twisting_plateau(x), twisting_plateau_by_hand(x), 1e-10) << "X = " << x;
  }
}

TEST(Plateau, RollingEqualWorkIdentityByIndependentIntegration) {
  for (double x : {2.0, 5.0, 10.0}) {
    const double b = rolling_plateau(x);
    const double reference = rolling_work_in_theta(x, 4000);
    EXPECT_NEAR(rolling_reference_work(x), reference, 1e-10) << "X = " << x;
    EXPECT_NEAR(epp_work_by_quadrature(b, x), reference, 1e-10) << "X = " << x;
  }
}

TEST(Plateau, IndependentIntegrationConverges) {
  // Simpson's error falls ~16x per halving of h; the finest two agree to far below 1e-9.
  const double w1 = rolling_work_in_theta(5.0, 250);
  const double w2 = rolling_work_in_theta(5.0, 500);
  const double w3 = rolling_work_in_theta(5.0, 1000);
  const double w4 = rolling_work_in_theta(5.0, 2000);
  EXPECT_LT(std::abs(w4 - w3), std::abs(w3 - w2));
  EXPECT_LT(std::abs(w3 - w2), std::abs(w2 - w1));
  EXPECT_GT(std::abs(w2 - w1) / std::abs(w3 - w2), 8.0);
  EXPECT_LT(std::abs(w4 - w3), 1e-11);
}

TEST(Plateau, LibraryIntegrationConvergesWithTolerance) {
  // The adaptive quadrature's result settles as the tolerance shrinks: the plateau at the
  // default tolerance (1e-12) is within 1e-9 of the ones at 1e-10 and 1e-13.
  for (double x : {2.0, 5.0, 10.0}) {
    double previous = rolling_reference_work(x, 1e-6);
    double previous_change = 1.0;
    for (double tol : {1e-8, 1e-10, 1e-12, 1e-13}) {
      const double w = rolling_reference_work(x, tol);
      const double change = std::abs(w - previous);
      EXPECT_LE(change, 1e-6 * x * x);
      EXPECT_LE(change, previous_change + 1e-14);
      previous_change = change;
      previous = w;
    }
    EXPECT_NEAR(rolling_plateau(x), rolling_plateau(x, 1e-10), 1e-9);
    EXPECT_NEAR(rolling_plateau(x), rolling_plateau(x, 1e-13), 1e-11);
    EXPECT_NEAR(twisting_plateau(x), twisting_plateau(x, 1e-13), 1e-11);
  }
}

TEST(Plateau, GrowsWithTheUpperLimitAndStaysBelowTheAsymptote) {
  double last_rolling = 1.0;
  double last_twisting = 1.0;
  for (double x = 1.05; x <= 60.0; x *= 1.1) {
    const double br = rolling_plateau(x);
    const double bt = twisting_plateau(x);
    EXPECT_GT(br, last_rolling) << "X = " << x;
    EXPECT_GT(bt, last_twisting) << "X = " << x;
    EXPECT_LT(br, std::min(x, 4.0));
    EXPECT_LT(bt, std::min(x, 4.0 / 3.0));
    last_rolling = br;
    last_twisting = bt;
  }
  EXPECT_LT(rolling_plateau(1e4), rolling_plateau(1e6));
  EXPECT_LT(rolling_plateau(1e6), 4.0);
}

TEST(Plateau, RejectsUpperLimitsAtOrBelowOne) {
  EXPECT_THROW(rolling_plateau(1.0), std::invalid_argument);
  EXPECT_THROW(twisting_plateau(0.5), std::invalid_argument);
  EXPECT_THROW(rolling_plateau(std::nan("")), std::invalid_argument);
  EXPECT_THROW(twisting_plateau(INFINITY), std::invalid_argument);
}

}  // namespace
}  // namespace granlab::theory
