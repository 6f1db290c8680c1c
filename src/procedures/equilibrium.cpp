#include <chrono>
#include <cmath>
#include <fmt/format.h>

#include "procedures/stages.hpp"

namespace granlab::procedures {

StageReport equilibrate(LabSession& s, const std::string& stage, const EquilibriumCriteria& c) {
  const auto t0 = std::chrono::steady_clock::now();
  StageReport r;
  r.name = stage;
  double ratio = unbalanced_ratio(s.sim());
  double stress_err = servo_error(s.sim());
  auto done = [&] {
    return ratio < c.ratio && (c.stress_tolerance <= 0.0 || stress_err < c.stress_tolerance);
  };
  while (!done() && r.steps < c.max_steps) {
    const std::int64_t n = std::min(c.check_every, c.max_steps - r.steps);
    s.advance(stage, n);
    r.steps += n;
    ratio = unbalanced_ratio(s.sim());
    stress_err = servo_error(s.sim());
    if (s.on_progress) {
      // Progress towards the criteria on a log scale of the ratio.
      const double f = std::clamp(std::log(1.0 / std::max(ratio, 1e-300)) /
                                      std::log(1.0 / c.ratio),
                                  0.0, 1.0);
      s.on_progress(stage, std::isfinite(f) ? f : 0.0,
                    fmt::format("unbalanced {:.2e} (< {:.0e}), stress error {:.2e}", ratio,
                                c.ratio, stress_err));
    }
  }
  r.converged = done();
  r.detail = fmt::format("unbalanced-force ratio {:.3e}, servo stress error {:.3e}", ratio,
                         stress_err);
  r.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!r.converged)
    s.warn(fmt::format("{}: no equilibrium after {} steps ({}); going on", stage, r.steps,
                       r.detail));
  return r;
}

}  // namespace granlab::procedures
