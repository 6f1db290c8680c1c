#include "theory/quadrature.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <initializer_list>
#include <numbers>
#include <stdexcept>

namespace granlab::theory {
namespace {

TEST(AdaptiveSimpson, CubicsAreExact) {
  const QuadratureResult r =
      integrate_adaptive_simpson([](double x) { return 2 * x * x * x - x + 3; }, -1.0, 2.0, 1e-12);
  EXPECT_TRUE(r.converged);
  EXPECT_NEAR(r.value, 0.5 * (16.0 - 1.0) - 0.5 * (4.0 - 1.0) + 9.0, 1e-13);
}

TEST(AdaptiveSimpson, SmoothIntegrandsToTolerance) {
  for (double tol : {1e-6, 1e-9, 1e-12}) {
    const QuadratureResult r =
        integrate_adaptive_simpson([](double x) { return std::exp(x); }, 0.0, 3.0, tol);
    EXPECT_TRUE(r.converged);
    EXPECT_NEAR(r.value, std::exp(3.0) - 1.0, tol);
    const QuadratureResult s = integrate_adaptive_simpson([](double x) { return std::cos(x); }, 0.0,
                                                          std::numbers::pi / 2, tol);
    EXPECT_NEAR(s.value, 1.0, tol);
  }
}

TEST(AdaptiveSimpson, EndpointSingularityRefines) {
  // integral_0^1 x^(3/2) dx = 2/5: the panels crowd at x = 0 and the tolerance is met.
  const QuadratureResult r =
      integrate_adaptive_simpson([](double x) { return x * std::sqrt(x); }, 0.0, 1.0, 1e-12);
  EXPECT_TRUE(r.converged);
  EXPECT_NEAR(r.value, 0.4, 1e-12);
  // integral_0^1 sqrt(x) dx = 2/3: the first panel never meets its halved tolerance (it is
  // flagged), yet the value is still accurate.
  const QuadratureResult s =
      integrate_adaptive_simpson([](double x) { return std::sqrt(x); }, 0.0, 1.0, 1e-10);
  EXPECT_NEAR(s.value, 2.0 / 3.0, 1e-9);
}

TEST(AdaptiveSimpson, ReportsAnUnreachableTolerance) {
  // A jump cannot be resolved to 1e-300 within the evaluation budget: flagged, not hung.
  const QuadratureResult r = integrate_adaptive_simpson(
      [](double x) { return x < 0.3 ? 0.0 : 1.0; }, 0.0, 1.0, 1e-300, 40, 10000);
  EXPECT_FALSE(r.converged);
  EXPECT_NEAR(r.value, 0.7, 1e-3);
  EXPECT_LE(r.evaluations, 10100);
}

TEST(AdaptiveSimpson, RejectsBadArguments) {
  const auto f = [](double x) { return x; };
  EXPECT_THROW(integrate_adaptive_simpson(f, 0.0, 1.0, 0.0), std::invalid_argument);
  EXPECT_THROW(integrate_adaptive_simpson(f, 0.0, INFINITY, 1e-6), std::invalid_argument);
  EXPECT_DOUBLE_EQ(integrate_adaptive_simpson(f, 1.0, 1.0, 1e-6).value, 0.0);
}

}  // namespace
}  // namespace granlab::theory
