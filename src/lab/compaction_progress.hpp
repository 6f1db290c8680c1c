#pragma once
// How far a layer's compaction is, for the progress line: the share of its steps done, with
// the steps left estimated from the wall's recent advance. (The share of the distance covered
// is no measure: the wall covers most of its path through a loose layer in a few steps, then
// creeps for thousands while the assembly resists, and a distance fraction of 0.99 made the
// progress line promise "0s left" for minutes.)

#include <cmath>
#include <cstdint>
#include <limits>

namespace granlab::lab {

// steps_done: steps of the compaction so far; distance_left_m: from the wall to its target
// [m]; advance_per_step_m: the wall's recent mean advance per step [m] (e.g. a moving average
// over the last chunks). Returns steps_done / (steps_done + steps_left), steps_left =
// distance_left / advance; NaN (unknown) while the wall does not advance.
inline double compaction_fraction(std::int64_t steps_done, double distance_left_m,
                                  double advance_per_step_m) {
  if (distance_left_m <= 0.0) return 1.0;
  if (!(advance_per_step_m > 0.0) || steps_done <= 0)
    return std::numeric_limits<double>::quiet_NaN();
  const double done = static_cast<double>(steps_done);
  const double left = distance_left_m / advance_per_step_m;
  return done / (done + left);
}

}  // namespace granlab::lab
