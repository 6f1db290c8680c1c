// Critical-state line fit on points with known answers.
#include "measurements/critical_state.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/error.hpp"

using namespace granlab::measurements;

TEST(CriticalStateFit, ExactLineIsRecovered) {
  const double gamma = 0.95, lambda = 0.08;
  std::vector<CriticalStatePoint> pts;
  for (double p : {50e3, 100e3, 200e3, 400e3}) {
    pts.push_back({p, gamma - lambda * std::log10(p / 1e3)});
  }
  const CriticalStateLine l = fit_critical_state_line(pts);
  EXPECT_NEAR(l.gamma, gamma, 1e-12);
  EXPECT_NEAR(l.lambda, lambda, 1e-12);
  EXPECT_NEAR(l.r_squared, 1.0, 1e-12);
}

TEST(CriticalStateFit, HandWorkedScatter) {
  // x = log10(p/kPa) = 0, 1, 2 with e = 1.0, 0.9, 0.9: x̄ = 1, ē = 0.9333, Sxy = −0.1, Sxx = 2,
  // slope −0.05 → λ = 0.05, Γ = ē + 0.05 = 0.98333; residuals 1/60, −1/30, 1/60:
  // SS_res = 1/600, SS_tot = 1/150 → R² = 0.75.
  const std::vector<CriticalStatePoint> pts{{1e3, 1.0}, {1e4, 0.9}, {1e5, 0.9}};
  const CriticalStateLine l = fit_critical_state_line(pts);
  EXPECT_NEAR(l.lambda, 0.05, 1e-12);
  EXPECT_NEAR(l.gamma, 0.9 + 1.0 / 30.0 + 0.05, 1e-12);
  EXPECT_NEAR(l.r_squared, 0.75, 1e-12);
}

TEST(CriticalStateFit, RejectsDegenerateInput) {
  EXPECT_THROW(fit_critical_state_line(std::vector<CriticalStatePoint>{{1e5, 0.8}}),
               granlab::Error);
  EXPECT_THROW(fit_critical_state_line(std::vector<CriticalStatePoint>{{1e5, 0.8}, {1e5, 0.7}}),
               granlab::Error);
  EXPECT_THROW(fit_critical_state_line(std::vector<CriticalStatePoint>{{0.0, 0.8}, {1e5, 0.7}}),
               granlab::Error);
}
