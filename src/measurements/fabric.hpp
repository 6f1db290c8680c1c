#pragma once
// Contact-normal fabric (docs/measurements.md, "Fabric"): rose diagrams of the contact normals
// projected on the x–z and x–y planes, in 5° bins over 0–360°, for all contacts and for those
// at the sliding, rolling and twisting limits, counting only contacts farther than a given
// distance (the lab: 2 d_max) from every wall, as fractions of all counted contacts.

#include <array>
#include <cstddef>
#include <span>

#include "measurements/box.hpp"
#include "measurements/measured_contact.hpp"

namespace granlab::measurements {

inline constexpr double kFabricBinDeg = 5.0;
inline constexpr std::size_t kFabricBins = 72;  // 360° / 5°

// One plane's rose. Bin k covers angles [5k°, 5k° + 5°). In the x–z plane the angle is
// atan2(n_z, n_x) (0° = +x, 90° = +z); in the x–y plane atan2(n_y, n_x) (0° = +x, 90° = +y).
// Each contact is counted twice, at the angle of n and of −n (a symmetric rose), and every bin
// is divided by 2 × `contacts`, so the `all` rose sums to 1 and each subset sums to its share.
struct Rose {
  std::array<double, kFabricBins> all{};
  std::array<double, kFabricBins> sliding{};
  std::array<double, kFabricBins> rolling{};
  std::array<double, kFabricBins> twisting{};
  std::size_t contacts = 0;  // contacts counted in this plane (the denominator)
};

struct Fabric {
  Rose xz;
  Rose xy;
  std::size_t excluded_near_wall = 0;  // contacts whose point is within the wall distance
};

struct FabricOptions {
  double wall_exclusion_m = 0.0;  // the lab: 2 d_max; a contact point closer than this to any
                                  // wall plane is not counted
  // A normal whose projection on a plane is shorter than this (it is nearly perpendicular to
  // the plane, so its in-plane angle is meaningless) is left out of THAT plane's rose only.
  double min_projection = 1e-6;
};

Fabric contact_fabric(std::span<const MeasuredContact> contacts, const WallBox& box,
                      const FabricOptions& options);

// The bin [0, 72) of an angle in degrees (any real value, wrapped into [0°, 360°)).
std::size_t fabric_bin(double angle_deg);

}  // namespace granlab::measurements
