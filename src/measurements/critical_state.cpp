#include "measurements/critical_state.hpp"

#include <cmath>
#include <sstream>
#include <string>

#include "core/error.hpp"

namespace granlab::measurements {

CriticalStateLine fit_critical_state_line(std::span<const CriticalStatePoint> points) {
  if (points.size() < 2) {
    throw Error("critical state fit: " + std::to_string(points.size()) +
                " point(s), at least 2 are needed");
  }
  double sx = 0.0, sy = 0.0;
  for (std::size_t k = 0; k < points.size(); ++k) {
    if (!(points[k].p_Pa > 0.0)) {
      std::ostringstream s;
      s << "critical state fit: point " << k + 1 << " has p = " << points[k].p_Pa
        << " Pa, must be > 0";
      throw Error(s.str());
    }
    sx += std::log10(points[k].p_Pa / 1000.0);
    sy += points[k].e;
  }
  const double n = static_cast<double>(points.size());
  const double mx = sx / n, my = sy / n;
  double sxx = 0.0, sxy = 0.0, syy = 0.0;
  for (const CriticalStatePoint& q : points) {
    const double dx = std::log10(q.p_Pa / 1000.0) - mx;
    const double dy = q.e - my;
    sxx += dx * dx;
    sxy += dx * dy;
    syy += dy * dy;
  }
  if (!(sxx > 0.0)) throw Error("critical state fit: all points have the same p, no line fits");
  // e = Γ − λ log10(p / 1 kPa): slope −λ, intercept Γ.
  CriticalStateLine line;
  const double slope = sxy / sxx;
  line.lambda = -slope;
  line.gamma = my - slope * mx;
  double ss_res = 0.0;
  for (const CriticalStatePoint& q : points) {
    const double r = q.e - (line.gamma - line.lambda * std::log10(q.p_Pa / 1000.0));
    ss_res += r * r;
  }
  line.r_squared = syy > 0.0 ? 1.0 - ss_res / syy : 1.0;
  return line;
}

}  // namespace granlab::measurements
