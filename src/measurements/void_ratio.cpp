#include "measurements/void_ratio.hpp"

#include <cmath>
#include <numbers>
#include <sstream>
#include <string>

#include "core/error.hpp"

namespace granlab::measurements {

double solids_volume_m3(std::span<const double> radii_m) {
  double v = 0.0;
  for (double r : radii_m) v += r * r * r;
  return 4.0 / 3.0 * std::numbers::pi * v;
}

double void_ratio(double box_volume_m3, double solids_volume_m3) {
  if (!(solids_volume_m3 > 0.0) || !(box_volume_m3 > 0.0)) {
    std::ostringstream s;
    s << "void ratio: box volume " << box_volume_m3 << " m^3 and solids volume "
      << solids_volume_m3 << " m^3 must both be > 0";
    throw Error(s.str());
  }
  return box_volume_m3 / solids_volume_m3 - 1.0;
}

double void_ratio(const WallBox& box, std::span<const double> radii_m) {
  return void_ratio(box.volume_m3(), solids_volume_m3(radii_m));
}

bool void_ratio_off_target(double e_reached, double e_target) {
  return std::isfinite(e_reached) && std::isfinite(e_target) &&
         std::abs(e_reached - e_target) > kVoidRatioTolerance;
}

}  // namespace granlab::measurements
