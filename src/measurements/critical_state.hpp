#pragma once
// Critical-state line (docs/measurements.md, "Critical-state line"): least-squares fit of
//   e_cs = Γ − λ log10(p / 1 kPa)
// through the critical-state points (p, e) of the runs of one β.

#include <span>

namespace granlab::measurements {

struct CriticalStatePoint {
  double p_Pa = 0.0;  // mean stress at the critical state [Pa]
  double e = 0.0;     // void ratio at the critical state
};

struct CriticalStateLine {
  double gamma = 0.0;      // Γ: e at p = 1 kPa
  double lambda = 0.0;     // λ: decrease of e per decade of p
  double r_squared = 0.0;  // coefficient of determination (1 when all points lie on the line)
};

// Ordinary least squares of e on x = log10(p / 1000 Pa). Throws granlab::Error if fewer than 2
// points, a p <= 0, or all p equal.
CriticalStateLine fit_critical_state_line(std::span<const CriticalStatePoint> points);

}  // namespace granlab::measurements
