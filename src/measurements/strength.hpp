#pragma once
// Strength of a shearing run (docs/measurements.md, "Strength window"): peak friction angle =
// max of φ_m; residual = mean of φ_m over the final strain window. The same final-window mean
// gives the critical-state q, p, e and CN of a run (docs/measurements.md, "Critical-state
// window").

#include <cstddef>
#include <span>

namespace granlab::measurements {

// Default final window: the last 0.05 of axial strain (5 % strain, absolute), e.g. 30–35 % for
// a CTC run to 35 %.
inline constexpr double kDefaultFinalWindowStrain = 0.05;

// Mean of values[k] over the samples with strain[k] >= max(strain) − window (strains are
// axial strains, dimensionless, not necessarily sorted). Throws granlab::Error for empty or
// different-length series or window < 0.
double final_window_mean(std::span<const double> strain, std::span<const double> values,
                         double window = kDefaultFinalWindowStrain);

struct Strength {
  double peak_phi_deg = 0.0;        // max φ_m [degrees]
  double strain_at_peak = 0.0;      // axial strain where it is reached (first maximum)
  double residual_phi_deg = 0.0;    // final_window_mean of φ_m [degrees]
  std::size_t residual_samples = 0; // samples in the final window
};
Strength strength(std::span<const double> strain, std::span<const double> phi_m_deg,
                  double window = kDefaultFinalWindowStrain);

}  // namespace granlab::measurements
