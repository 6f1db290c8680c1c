#include <cmath>
#include <fmt/format.h>

#include "core/error.hpp"
#include "lab/stages.hpp"

namespace granlab::lab {

StageReport equilibrate(LabSession& s, const std::string& stage, const EquilibriumCriteria& c) {
  std::int64_t& steps = s.cursor.equilibrium_steps;  // 0, or where a checkpoint stopped
  StageReport r;
  r.name = stage;
  if (!(c.stress_scale > 0.0)) throw Error("internal: equilibrium needs a stress scale > 0");
  double ratio = equilibrium_ratio(s.sim(), c.stress_scale);
  double motion = motion_per_step(s.sim());
  double stress_err = servo_error(s.sim());
  auto done = [&] {
    return ratio < c.ratio && motion < c.motion &&
           (c.stress_tolerance <= 0.0 || stress_err < c.stress_tolerance);
  };
  while (!done() && steps < c.max_steps) {
    s.checkpoint_point(steps == 0);
    const std::int64_t n = std::min(c.check_every, c.max_steps - steps);
    s.advance(stage, n);
    steps += n;
    ratio = equilibrium_ratio(s.sim(), c.stress_scale);
    motion = motion_per_step(s.sim());
    stress_err = servo_error(s.sim());
    if (s.on_progress) {
      // Progress towards the criteria on a log scale of the ratio and the motion.
      auto towards = [](double value, double goal) {
        const double f = std::log(1.0 / std::max(value, 1e-300)) / std::log(1.0 / goal);
        return std::isfinite(f) ? std::clamp(f, 0.0, 1.0) : 0.0;
      };
      s.on_progress(stage, std::min(towards(ratio, c.ratio), towards(motion, c.motion)),
                    fmt::format("unbalanced {:.2e} (< {:.0e}), motion {:.2e} (< {:.0e}), "
                                "stress error {:.2e}",
                                ratio, c.ratio, motion, c.motion, stress_err));
    }
  }
  r.steps = steps;
  r.converged = done();
  r.ended = r.converged ? "criteria" : "step limit";
  r.criteria = fmt::format("unbalanced-force ratio < {:g} (force scale at least {:g} Pa x d^2), "
                           "motion per step < {:g}{}, at most {} steps",
                           c.ratio, c.stress_scale, c.motion,
                           c.stress_tolerance > 0.0
                               ? fmt::format(", servo stress error < {:g}", c.stress_tolerance)
                               : std::string(),
                           c.max_steps);
  r.detail = fmt::format("unbalanced-force ratio {:.3e}, motion per step {:.3e}, servo stress "
                         "error {:.3e}",
                         ratio, motion, stress_err);
  r.wall_seconds = s.stage_seconds();
  if (!r.converged)
    s.warn(fmt::format("{}: no equilibrium after {} steps ({}); going on", stage, r.steps,
                       r.detail));
  return r;
}

}  // namespace granlab::lab
