#include "core/parallel.hpp"
#include "neighbour/displacement.hpp"

#include <algorithm>
#include <cmath>

namespace granlab::neighbour {

void DisplacementTracker::reset(std::span<const Vec3> x) { ref_.assign(x.begin(), x.end()); }

double DisplacementTracker::max_displacement(std::span<const Vec3> x, const Box& box) const {
  double m2 = 0.0;
  const std::size_t n = std::min(x.size(), ref_.size());
#pragma omp parallel for reduction(max : m2) schedule(static) if (n >= parallel_min_items())
  for (std::size_t i = 0; i < n; ++i) m2 = std::max(m2, norm2(box.minimum_image(x[i] - ref_[i])));
  return std::sqrt(m2);
}

}  // namespace granlab::neighbour
