#pragma once
// Measurement spheres (docs/measurements.md, "Measurement spheres"): the void ratio inside a
// sphere from the EXACT sphere–sphere intersection volumes.

#include <cstddef>
#include <span>
#include <vector>

#include "core/vec3.hpp"
#include "measurements/box.hpp"

namespace granlab::measurements {

// Volume [m³] common to two spheres of radii R and r [m] whose centres are d [m] apart:
//   d >= R + r            : 0 (apart or tangent)
//   d <= |R − r|          : (4/3) π min(R, r)³ (the smaller one inside the larger)
//   otherwise (lens)      : π (R + r − d)² (d² + 2dr − 3r² + 2dR + 6rR − 3R²) / (12 d)
// (the lens is two spherical caps of heights h_R = (r − R + d)(r + R − d)/(2d) and
// h_r = (R − r + d)(R + r − d)/(2d), each π h² (3ρ − h)/3; summed and simplified).
double sphere_intersection_volume_m3(double R_m, double r_m, double d_m);

struct SphereVoidRatio {
  double sphere_volume_m3 = 0.0;  // V_meas = (4/3) π R³
  double solid_volume_m3 = 0.0;   // Σ of the particles' volumes inside the sphere (exact)
  double void_ratio = 0.0;        // (V_meas − V_solid)/V_solid; +∞ if V_solid = 0
};

// Void ratio inside the measurement sphere (centre, radius [m]) for particles (positions,
// radii [m]), by a loop over all particles with a bounding-distance early-out.
SphereVoidRatio sphere_void_ratio(const Vec3& centre, double radius_m,
                                  std::span<const Vec3> positions,
                                  std::span<const double> radii_m);

// The uniformity check (docs/measurements.md, "Uniformity check"): about 20 measurement spheres
// of about 800 particles each, spread over the sample, must have void ratios within ±10 % of
// their mean.
struct UniformityOptions {
  std::size_t sphere_count = 20;             // factored exactly as nx·ny·nz (see .cpp)
  double particles_per_sphere = 800.0;       // target particle count per sphere
  double tolerance = 0.10;                   // allowed |e_k − ē| / ē
};
struct UniformityCheck {
  double radius_m = 0.0;           // radius used (may be capped, see radius_capped)
  bool radius_capped = false;      // the target radius was too large for the sample: the
                                   // largest radius that keeps the spheres distinct was used
  double particles_per_sphere = 0.0;  // particles a sphere holds at radius_m (V_meas φ / V̄_p)
  std::vector<Vec3> centres;       // sphere centres [m]
  std::vector<double> void_ratios; // void ratio in each sphere
  double mean_void_ratio = 0.0;    // ē (arithmetic mean of the spheres' void ratios)
  double max_relative_deviation = 0.0;  // max_k |e_k − ē| / ē
  bool pass = false;               // max_relative_deviation <= tolerance
};
// Radius from the target count: V_meas = n_target · V̄_p / φ (V̄_p mean particle volume,
// φ = V_solids / V_box the box's solid fraction), R = (3 V_meas / 4π)^(1/3), capped at
// min_k L_k/(n_k + 1) so that neighbouring centres stay at least R apart (a small sample gets
// smaller spheres, not copies of one). Centres on a regular nx × ny × nz lattice over the
// positions where the sphere is fully inside the box.
UniformityCheck uniformity_check(const WallBox& box, std::span<const Vec3> positions,
                                 std::span<const double> radii_m,
                                 const UniformityOptions& options = {});

}  // namespace granlab::measurements
