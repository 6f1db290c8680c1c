#pragma once
// Void ratio of the sample (docs/measurements.md, "Void ratio"): e = V_box / V_solids − 1.

#include <span>

#include "measurements/box.hpp"

namespace granlab::measurements {

// Σ (4/3) π r³ over the radii [m] → [m³].
double solids_volume_m3(std::span<const double> radii_m);

// e = V_box / V_solids − 1. Throws granlab::Error if V_solids <= 0 or V_box <= 0.
double void_ratio(double box_volume_m3, double solids_volume_m3);
double void_ratio(const WallBox& box, std::span<const double> radii_m);

// The largest |e_reached − e_target| for which a prepared sample counts as at its target void
// ratio; beyond it the run reports the difference (summary.json, report.md, a warning).
inline constexpr double kVoidRatioTolerance = 0.01;

// True when both values are finite and |e_reached − e_target| > kVoidRatioTolerance.
bool void_ratio_off_target(double e_reached, double e_target);

}  // namespace granlab::measurements
