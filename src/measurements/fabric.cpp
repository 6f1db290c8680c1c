#include "measurements/fabric.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace granlab::measurements {

std::size_t fabric_bin(double angle_deg) {
  double a = std::fmod(angle_deg, 360.0);
  if (a < 0.0) a += 360.0;
  if (a >= 360.0) a = 0.0;  // −tiny + 360 may round to 360
  const auto k = static_cast<std::size_t>(std::floor(a / kFabricBinDeg));
  return std::min(k, kFabricBins - 1);
}

namespace {

// Adds contact c to rose `rose` with in-plane components (u, v) of its normal.
void count(Rose& rose, const MeasuredContact& c, double u, double v, double min_projection) {
  if (std::hypot(u, v) < min_projection) return;
  const double theta = std::atan2(v, u) * 180.0 / std::numbers::pi;
  // n and −n: the opposite direction is θ + 180° (not atan2(−v, −u), whose ±180° branch cut
  // would send axis-aligned normals to inconsistent bins).
  const std::size_t b1 = fabric_bin(theta);
  const std::size_t b2 = fabric_bin(theta + 180.0);
  ++rose.contacts;
  const bool s = at_sliding_limit(c), r = at_rolling_limit(c), t = at_twisting_limit(c);
  for (std::size_t b : {b1, b2}) {
    rose.all[b] += 1.0;
    if (s) rose.sliding[b] += 1.0;
    if (r) rose.rolling[b] += 1.0;
    if (t) rose.twisting[b] += 1.0;
  }
}

void normalise(Rose& rose) {
  if (rose.contacts == 0) return;
  const double scale = 1.0 / (2.0 * static_cast<double>(rose.contacts));
  for (auto* h : {&rose.all, &rose.sliding, &rose.rolling, &rose.twisting}) {
    for (double& v : *h) v *= scale;
  }
}

}  // namespace

Fabric contact_fabric(std::span<const MeasuredContact> contacts, const WallBox& box,
                      const FabricOptions& options) {
  Fabric f;
  for (const MeasuredContact& c : contacts) {
    // Only contacts farther than the exclusion distance (the lab: 2 d_max) from every wall
    // (docs/measurements.md, "Fabric").
    if (box.distance_to_walls_m(c.point) < options.wall_exclusion_m) {
      ++f.excluded_near_wall;
      continue;
    }
    count(f.xz, c, c.normal.x, c.normal.z, options.min_projection);
    count(f.xy, c, c.normal.x, c.normal.y, options.min_projection);
  }
  normalise(f.xz);
  normalise(f.xy);
  return f;
}

}  // namespace granlab::measurements
