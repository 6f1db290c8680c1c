#pragma once
// Verlet-list rebuild criterion: the largest displacement of any point since the last build.

#include <span>
#include <vector>

#include "core/box.hpp"
#include "core/vec3.hpp"

namespace granlab::neighbour {

class DisplacementTracker {
 public:
  // Remember the current positions as the reference (call at every build).
  void reset(std::span<const Vec3> x);
  // max_i |min_image(x_i − x_ref,i)| [m]; exact (a max), hence thread-count independent.
  double max_displacement(std::span<const Vec3> x, const Box& box) const;
  std::size_t size() const { return ref_.size(); }
  const std::vector<Vec3>& reference() const { return ref_; }  // the positions at the last build

 private:
  std::vector<Vec3> ref_;
};

}  // namespace granlab::neighbour
