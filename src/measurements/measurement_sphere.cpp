#include "measurements/measurement_sphere.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>
#include <string>

#include "core/error.hpp"

namespace granlab::measurements {

namespace {

constexpr double kFourThirdsPi = 4.0 / 3.0 * std::numbers::pi;

}  // namespace

double sphere_intersection_volume_m3(double R, double r, double d) {
  d = std::abs(d);
  if (d >= R + r) return 0.0;
  if (d <= std::abs(R - r)) {
    const double m = std::min(R, r);
    return kFourThirdsPi * m * m * m;
  }
  // Lens (see header): π (R + r − d)² (d² + 2dr − 3r² + 2dR + 6rR − 3R²) / (12 d).
  const double a = R + r - d;
  return std::numbers::pi * a * a *
         (d * d + 2.0 * d * r - 3.0 * r * r + 2.0 * d * R + 6.0 * r * R - 3.0 * R * R) /
         (12.0 * d);
}

SphereVoidRatio sphere_void_ratio(const Vec3& centre, double radius_m,
                                  std::span<const Vec3> positions,
                                  std::span<const double> radii_m) {
  if (positions.size() != radii_m.size()) {
    throw Error("measurement sphere: " + std::to_string(positions.size()) + " positions but " +
                std::to_string(radii_m.size()) + " radii (must be equal)");
  }
  if (!(radius_m > 0.0)) {
    std::ostringstream s;
    s << "measurement sphere: radius " << radius_m << " m must be > 0";
    throw Error(s.str());
  }
  SphereVoidRatio out;
  out.sphere_volume_m3 = kFourThirdsPi * radius_m * radius_m * radius_m;
  for (std::size_t k = 0; k < positions.size(); ++k) {
    const double reach = radius_m + radii_m[k];
    const Vec3 dx = positions[k] - centre;
    if (std::abs(dx.x) >= reach || std::abs(dx.y) >= reach || std::abs(dx.z) >= reach) continue;
    out.solid_volume_m3 += sphere_intersection_volume_m3(radius_m, radii_m[k], norm(dx));
  }
  // e = (V_meas − V_solid)/V_solid
  out.void_ratio = out.solid_volume_m3 > 0.0
                       ? (out.sphere_volume_m3 - out.solid_volume_m3) / out.solid_volume_m3
                       : std::numeric_limits<double>::infinity();
  return out;
}

namespace {

// nx·ny·nz = count, chosen so the lattice spacings L_k / n_k are as equal as possible
// (smallest max/min spacing ratio; first found wins on ties).
std::array<std::size_t, 3> lattice_counts(std::size_t count, const WallBox& box) {
  std::array<std::size_t, 3> best{1, 1, count};
  double best_score = std::numeric_limits<double>::infinity();
  for (std::size_t nx = 1; nx <= count; ++nx) {
    if (count % nx != 0) continue;
    for (std::size_t ny = 1; ny <= count / nx; ++ny) {
      if ((count / nx) % ny != 0) continue;
      const std::size_t nz = count / nx / ny;
      const std::array<std::size_t, 3> n{nx, ny, nz};
      double smax = 0.0, smin = std::numeric_limits<double>::infinity();
      for (int k = 0; k < 3; ++k) {
        const double s = box.length_m(k) / static_cast<double>(n[static_cast<std::size_t>(k)]);
        smax = std::max(smax, s);
        smin = std::min(smin, s);
      }
      if (smax / smin < best_score) {
        best_score = smax / smin;
        best = n;
      }
    }
  }
  return best;
}

}  // namespace

UniformityCheck uniformity_check(const WallBox& box, std::span<const Vec3> positions,
                                 std::span<const double> radii_m,
                                 const UniformityOptions& options) {
  if (options.sphere_count == 0) throw Error("uniformity check: sphere count must be >= 1");
  if (!(options.particles_per_sphere > 0.0)) {
    throw Error("uniformity check: particles per sphere must be > 0");
  }
  if (radii_m.empty()) throw Error("uniformity check: no particles");
  for (int k = 0; k < 3; ++k) {
    if (!(box.length_m(k) > 0.0)) throw Error("uniformity check: the box has a side <= 0");
  }
  double solids = 0.0;
  for (double r : radii_m) solids += kFourThirdsPi * r * r * r;
  const double mean_particle_volume = solids / static_cast<double>(radii_m.size());
  const double solid_fraction = solids / box.volume_m3();
  // V_meas = n_target V̄_p / φ, R = (3 V_meas / 4π)^(1/3)
  const double v_meas = options.particles_per_sphere * mean_particle_volume / solid_fraction;
  UniformityCheck out;
  out.radius_m = std::cbrt(v_meas / kFourThirdsPi);
  // The radius follows the sample: along each axis k, n_k centres spread over L_k − 2R stay at
  // least R apart when R ≤ L_k/(n_k + 1) (for n_k = 1: the sphere fits, R ≤ L_k/2). A small
  // sample thus gets smaller spheres that still measure sphere_count distinct regions.
  const std::array<std::size_t, 3> n = lattice_counts(options.sphere_count, box);
  for (int k = 0; k < 3; ++k) {
    const double r_max = box.length_m(k) / static_cast<double>(n[static_cast<std::size_t>(k)] + 1);
    if (out.radius_m > r_max) {
      out.radius_m = r_max;
      out.radius_capped = true;
    }
  }
  // particles held = V_meas φ / V̄_p
  out.particles_per_sphere =
      kFourThirdsPi * out.radius_m * out.radius_m * out.radius_m * solid_fraction / mean_particle_volume;
  // Centre coordinate i of n along axis k: spread from lo + R to hi − R (the middle if n = 1).
  const auto coordinate = [&](int k, std::size_t i) {
    const std::size_t nk = n[static_cast<std::size_t>(k)];
    const double a = box.lo[k] + out.radius_m;
    const double b = box.hi[k] - out.radius_m;
    if (nk == 1) return 0.5 * (a + b);
    return a + (b - a) * static_cast<double>(i) / static_cast<double>(nk - 1);
  };
  for (std::size_t ix = 0; ix < n[0]; ++ix)
    for (std::size_t iy = 0; iy < n[1]; ++iy)
      for (std::size_t iz = 0; iz < n[2]; ++iz)
        out.centres.push_back({coordinate(0, ix), coordinate(1, iy), coordinate(2, iz)});

  double sum = 0.0;
  for (const Vec3& c : out.centres) {
    out.void_ratios.push_back(sphere_void_ratio(c, out.radius_m, positions, radii_m).void_ratio);
    sum += out.void_ratios.back();
  }
  out.mean_void_ratio = sum / static_cast<double>(out.void_ratios.size());
  for (double e : out.void_ratios) {
    out.max_relative_deviation =
        std::max(out.max_relative_deviation, std::abs(e - out.mean_void_ratio) / out.mean_void_ratio);
  }
  out.pass = out.max_relative_deviation <= options.tolerance;
  return out;
}

}  // namespace granlab::measurements
