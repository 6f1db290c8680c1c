// Rolling reference curve, Eq. 18 of Jiang, Shen & Wang (2015) (dimensionless).
#include "theory/rolling_curve.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <initializer_list>
#include <limits>
#include <stdexcept>

namespace granlab::theory {
namespace {

TEST(RollingCurve, FullDiscIsThePointOneOne) {
  const RollingPoint p = rolling_point(2.0);  // a = 2: the whole disc is still in contact
  EXPECT_NEAR(p.theta_ratio, 1.0, 1e-15);
  EXPECT_NEAR(p.moment_ratio, 1.0, 1e-15);
  EXPECT_DOUBLE_EQ(rolling_moment(1.0), 1.0);
  EXPECT_DOUBLE_EQ(rolling_width_at(1.0), 2.0);
}

TEST(RollingCurve, ElasticBranchBelowOne) {
  for (double t : {0.0, 0.25, 0.5, 0.999}) EXPECT_DOUBLE_EQ(rolling_moment(t), t);
}

TEST(RollingCurve, SlopeIsOneFromBothSides) {
  // Left of theta = 1 the secant slope is that of the elastic branch; right of it the secant
  // slope tends to 1 (the deviation shrinks like h^(3/2)).
  double previous_gap = 1.0;
  for (double h : {1e-2, 1e-3, 1e-4, 1e-5}) {
    const double left = (rolling_moment(1.0) - rolling_moment(1.0 - h)) / h;
    const double right = (rolling_moment(1.0 + h) - rolling_moment(1.0)) / h;
    EXPECT_NEAR(left, 1.0, 1e-9) << "h = " << h;
    const double gap = std::abs(right - 1.0);
    EXPECT_LT(gap, 2.0 * std::pow(h, 1.5)) << "h = " << h;
    EXPECT_LT(gap, previous_gap) << "h = " << h;
    previous_gap = gap;
  }
  // The same along the parameter, free of the inversion: (M - 1)/(theta - 1) -> 1 as a -> 2.
  for (double u : {1e-2, 1e-3, 1e-4}) {
    const RollingPointU p = rolling_point_at_u(u);
    EXPECT_NEAR((p.moment_ratio - 1.0) / (p.theta_ratio - 1.0), 1.0, 2.0 * u * u) << "u = " << u;
  }
}

TEST(RollingCurve, TendsToFourAsContactWidthVanishes) {
  double previous_gap = 4.0;
  for (double t : {1e1, 1e2, 1e4, 1e6, 1e8, 1e10, 1e12}) {
    const double m = rolling_moment(t);
    EXPECT_LT(m, 4.0);
    const double gap = 4.0 - m;
    EXPECT_LT(gap, previous_gap) << "theta = " << t;
    previous_gap = gap;
  }
  EXPECT_LT(previous_gap, 1e-4);
  EXPECT_DOUBLE_EQ(rolling_moment(std::numeric_limits<double>::infinity()), 4.0);
  // The closed form of Eq. 18 itself (no series) at small a: M -> 4 while theta -> infinity.
  for (double a : {1e-1, 1e-2, 1e-3}) {
    const detail::RollingTerms t = detail::rolling_terms_closed_form(a);
    EXPECT_NEAR(t.numerator / t.denominator, 4.0, 2.0 * a) << "a = " << a;
  }
  EXPECT_GT(rolling_point(1e-3).theta_ratio, 1e7);
}

TEST(RollingCurve, ThetaDecreasesAndMomentIncreasesAlongTheCurve) {
  // theta(a) must be strictly monotone for the bisection; M(theta) increasing.
  RollingPoint previous = rolling_point(2.0);
  const int n = 20000;
  for (int i = n - 1; i >= 1; --i) {
    const double a = 2.0 * i / n;  // a from 2 down to 1e-4
    const RollingPoint p = rolling_point(a);
    ASSERT_GT(p.theta_ratio, previous.theta_ratio) << "a = " << a;
    ASSERT_GT(p.moment_ratio, previous.moment_ratio) << "a = " << a;
    ASSERT_LT(rolling_dtheta_da(a), 0.0) << "a = " << a;
    previous = p;
  }
  double last = 0.0;
  for (int i = 1; i <= 5000; ++i) {
    const double t = 0.01 * i;
    const double m = rolling_moment(t);
    ASSERT_GT(m, last) << "theta = " << t;
    ASSERT_LE(m, t) << "the curve stays below the elastic line";
    last = m;
  }
}

TEST(RollingCurve, DerivativeMatchesFiniteDifference) {
  for (double a : {0.01, 0.05, 0.2, 0.5, 1.0, 1.5, 1.9}) {
    const double h = 1e-6 * a;
    const double fd =
        (rolling_point(a + h).theta_ratio - rolling_point(a - h).theta_ratio) / (2 * h);
    EXPECT_NEAR(rolling_dtheta_da(a) / fd, 1.0, 1e-6) << "a = " << a;
  }
  for (double u : {0.1, 0.5, 1.0, 1.3}) {
    const double h = 1e-6;
    const double fd =
        (rolling_point_at_u(u + h).theta_ratio - rolling_point_at_u(u - h).theta_ratio) / (2 * h);
    EXPECT_NEAR(rolling_point_at_u(u).dtheta_du / fd, 1.0, 1e-6) << "u = " << u;
  }
}

TEST(RollingCurve, SeriesAndClosedFormAgreeAroundTheSwitch) {
  for (double a = 0.04; a <= 0.2; a += 0.01) {
    const detail::RollingTerms c = detail::rolling_terms_closed_form(a);
    const detail::RollingTerms s = detail::rolling_terms_series(a);
    EXPECT_NEAR(c.denominator / s.denominator, 1.0, 1e-11) << "a = " << a;
    EXPECT_NEAR(c.numerator / s.numerator, 1.0, 1e-11) << "a = " << a;
    EXPECT_NEAR(c.denominator_slope / s.denominator_slope, 1.0, 1e-11) << "a = " << a;
  }
}

TEST(RollingCurve, ParameterUIsTheSameCurve) {
  for (double u : {0.05, 0.3, 0.7, 1.0, 1.2, 1.35, 1.4}) {
    const RollingPointU p = rolling_point_at_u(u);
    const RollingPoint q = rolling_point(2.0 - u * u);
    EXPECT_NEAR(p.theta_ratio / q.theta_ratio, 1.0, 1e-12) << "u = " << u;
    EXPECT_NEAR(p.moment_ratio / q.moment_ratio, 1.0, 1e-12) << "u = " << u;
  }
}

TEST(RollingCurve, InversionRoundTrips) {
  for (double t : {1.0 + 1e-9, 1.0001, 1.5, 2.0, 5.0, 10.0, 100.0, 1e6, 1e20, 1e100}) {
    const double a = rolling_width_at(t);
    EXPECT_GT(a, 0.0);
    EXPECT_LE(a, 2.0);
    EXPECT_NEAR(rolling_point(a).theta_ratio / t, 1.0, 1e-12) << "theta = " << t;
  }
}

TEST(RollingCurve, RejectsOutOfDomain) {
  EXPECT_THROW(rolling_point(0.0), std::invalid_argument);
  EXPECT_THROW(rolling_point(2.0000001), std::invalid_argument);
  EXPECT_THROW(rolling_point(std::nan("")), std::invalid_argument);
  EXPECT_THROW(rolling_width_at(0.5), std::invalid_argument);
  EXPECT_THROW(rolling_width_at(std::numeric_limits<double>::infinity()), std::invalid_argument);
  EXPECT_THROW(rolling_moment(-1.0), std::invalid_argument);
  EXPECT_THROW(rolling_moment(std::nan("")), std::invalid_argument);
  EXPECT_THROW(rolling_point_at_u(-0.1), std::invalid_argument);
  EXPECT_THROW(rolling_point_at_u(1.5), std::invalid_argument);
}

}  // namespace
}  // namespace granlab::theory
