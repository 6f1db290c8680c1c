// Twisting reference curve, Eq. 30 of Jiang, Shen & Wang (2015) (dimensionless).
#include "theory/twisting_curve.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <initializer_list>
#include <limits>
#include <stdexcept>

namespace granlab::theory {
namespace {

TEST(TwistingCurve, ElasticThenEq30) {
  for (double t : {0.0, 0.3, 1.0}) EXPECT_DOUBLE_EQ(twisting_moment(t), t);
  EXPECT_NEAR(twisting_moment(2.0), 4.0 / 3.0 - 1.0 / 24.0, 1e-15);
  EXPECT_NEAR(twisting_moment(5.0), 4.0 / 3.0 - 1.0 / 375.0, 1e-15);
}

TEST(TwistingCurve, SlopeIsOneFromBothSides) {
  for (double h : {1e-3, 1e-4, 1e-5}) {
    EXPECT_NEAR((twisting_moment(1.0) - twisting_moment(1.0 - h)) / h, 1.0, 1e-9);
    // Right of 1: M = 1 + h - 2 h^2 + O(h^3).
    EXPECT_NEAR((twisting_moment(1.0 + h) - twisting_moment(1.0)) / h, 1.0, 3.0 * h);
  }
}

TEST(TwistingCurve, TendsToFourThirdsMonotonically) {
  double last = 0.0;
  for (int i = 1; i <= 10000; ++i) {
    const double m = twisting_moment(0.01 * i);
    ASSERT_GT(m, last);
    ASSERT_LT(m, 4.0 / 3.0);
    last = m;
  }
  EXPECT_NEAR(twisting_moment(1e6), 4.0 / 3.0, 1e-15);
  EXPECT_DOUBLE_EQ(twisting_moment(std::numeric_limits<double>::infinity()), 4.0 / 3.0);
}

TEST(TwistingCurve, RejectsNegativeAndNaN) {
  EXPECT_THROW(twisting_moment(-0.1), std::invalid_argument);
  EXPECT_THROW(twisting_moment(std::nan("")), std::invalid_argument);
}

}  // namespace
}  // namespace granlab::theory
