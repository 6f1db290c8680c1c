#pragma once
// Random non-overlapping placement of spheres in an axis-aligned box (docs/lab.md,
// "Under-compaction layers": each UCM layer is generated at random non-overlapping positions
// above the existing assembly, then compressed). Random sequential addition: each sphere is tried
// at uniformly random centres until it overlaps neither a sphere already placed nor an existing
// one; a cell grid keeps each trial O(1). Lengths in metres.

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "core/vec3.hpp"

namespace granlab::lab {

// An axis-aligned box [lo, hi] [m].
struct Region {
  Vec3 lo;
  Vec3 hi;
  double volume_m3() const { return (hi.x - lo.x) * (hi.y - lo.y) * (hi.z - lo.z); }
};

struct PlacementOptions {
  std::uint64_t seed = 1;
  // Trials per sphere before giving up with a granlab::Error.
  std::size_t max_attempts_per_sphere = 100000;
};

// Centres [m] for spheres of the given radii [m] (result[k] belongs to radii[k]), each fully
// inside `region` (lo + r <= centre <= hi − r on every axis), overlapping (centre distance
// < r_a + r_b) neither each other nor the existing spheres (existing_positions[k],
// existing_radii[k]; e.g. the layers deposited before). Spheres are placed largest first (the
// order is fixed by the radii, so the result depends only on the inputs and the seed).
// Throws granlab::Error: radius <= 0, a sphere larger than the region, span sizes that differ,
// or a sphere that found no free spot in max_attempts_per_sphere trials (the message names the
// sphere and the solid fraction the new spheres had reached in the region).
std::vector<Vec3> place_spheres(std::span<const double> radii_m, const Region& region,
                                std::span<const Vec3> existing_positions,
                                std::span<const double> existing_radii_m,
                                const PlacementOptions& options = {});

}  // namespace granlab::lab
