// Peak and residual friction angles and final-window means.
#include "measurements/strength.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "core/error.hpp"

using namespace granlab::measurements;

TEST(Strength, PeakAndResidual) {
  // Strains k/64 (exact in binary), k = 0 … 22 (max 0.34375); window 4/64 = 0.0625 holds
  // k = 18 … 22 with φ = 31, 30, 29, 30, 30 → residual 30°. Peak 40° at k = 3.
  std::vector<double> strain, phi;
  for (int k = 0; k <= 22; ++k) {
    strain.push_back(k / 64.0);
    double v = k <= 3 ? 25.0 + 5.0 * k : 40.0 - 0.5 * (k - 3);
    phi.push_back(v);
  }
  phi[18] = 31.0;
  phi[19] = 30.0;
  phi[20] = 29.0;
  phi[21] = 30.0;
  phi[22] = 30.0;
  const Strength s = strength(strain, phi, 4.0 / 64.0);
  EXPECT_DOUBLE_EQ(s.peak_phi_deg, 40.0);
  EXPECT_DOUBLE_EQ(s.strain_at_peak, 3.0 / 64.0);
  EXPECT_DOUBLE_EQ(s.residual_phi_deg, 30.0);
  EXPECT_EQ(s.residual_samples, 5u);
  // Window 0: only the last sample.
  EXPECT_DOUBLE_EQ(final_window_mean(strain, phi, 0.0), 30.0);
}

TEST(Strength, RejectsBadSeries) {
  const std::vector<double> a{0.0, 0.1}, b{1.0};
  EXPECT_THROW(strength(a, b), granlab::Error);
  EXPECT_THROW(final_window_mean(a, a, -0.1), granlab::Error);
  EXPECT_THROW(strength(std::vector<double>{}, std::vector<double>{}), granlab::Error);
}
