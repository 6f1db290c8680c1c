// Run-time checks: blow-up detection (non-finite state, runaway speed or overlap) and the
// time-step check against the critical step (integration/critical_timestep.hpp).

#include "core/parallel.hpp"
#include <cmath>
#include <cstdio>
#include <string>

#include "core/error.hpp"
#include "engine/simulation.hpp"

namespace granlab::engine {

namespace {
std::string fmt_vec(const Vec3& v) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "(%.6g, %.6g, %.6g)", v.x, v.y, v.z);
  return buf;
}
std::string fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}
}  // namespace

void Simulation::check_blow_up_particles() const {
  const std::size_t n = P_.size();
  const double frac = cfg_.max_step_fraction;
  auto bad = [&](std::size_t i) { return particle_blown_up(i); };
  int any = 0;
#pragma omp parallel for schedule(static) reduction(| : any) if (n >= parallel_min_items())
  for (std::size_t i = 0; i < n; ++i) any |= bad(i) ? 1 : 0;
  if (!any) return;
  std::size_t worst = n;
  for (std::size_t i = 0; i < n; ++i)
    if (bad(i) && (worst == n || P_.id[i] < P_.id[worst])) worst = i;
  throw physics_error("blow-up at step " + std::to_string(step_) + ": particle id " +
              std::to_string(P_.id[worst]) + " has position " + fmt_vec(P_.x[worst]) +
              " m, velocity " + fmt_vec(P_.v[worst]) + " m/s, angular velocity " +
              fmt_vec(P_.w[worst]) + " rad/s (limit: non-finite, or moving more than " +
              fmt(frac) + " of its radius per step); reduce dt or check stiffness and density");
}

void Simulation::report_overlap_blow_up() const {
  const double frac = cfg_.max_overlap_fraction;
  for (std::size_t k = 0; k < pairs_.size(); ++k) {
    if (!pairs_.active[k]) continue;
    const std::uint32_t i = pairs_.i[k], j = pairs_.j[k];
    const double u = pair_overlap(k);
    const double r = std::min(P_.radius[i], P_.radius[j]);
    if (u > frac * r)
      throw physics_error("blow-up at step " + std::to_string(step_) + ": overlap " + fmt(u) +
                  " m between particle ids " + std::to_string(P_.id[i]) + " and " +
                  std::to_string(P_.id[j]) + " exceeds " + fmt(frac) +
                  " of the smaller radius " + fmt(r) + " m; reduce dt or wall speeds");
  }
  for (const std::uint32_t k : wall_contacts_.by_id) {  // the first by (particle id, wall)
    if (!wall_contacts_.active[k]) continue;
    const std::uint32_t i = wall_contacts_.p[k];
    const auto id = static_cast<walls::WallId>(wall_contacts_.wall[k]);
    const double u = wall_overlap(k);
    if (u > frac * P_.radius[i])
      throw physics_error("blow-up at step " + std::to_string(step_) + ": overlap " + fmt(u) +
                  " m of particle id " + std::to_string(P_.id[i]) + " with wall " +
                  std::string(walls::wall_name(id)) + " exceeds " + fmt(frac) +
                  " of its radius; reduce dt or wall speeds");
  }
  throw physics_error("blow-up at step " + std::to_string(step_) + ": runaway overlap");
}

integration::CriticalStep Simulation::critical_time_step() const {
  const std::size_t n = P_.size();
  std::vector<double> kt(n, 0.0), kr(n, 0.0);
  // Translational: Σ K_n; rotational: Σ K_s r² + K_r + K_t, r the particle radius
  // (critical_timestep.hpp).
  for (std::size_t k = 0; k < pairs_.size(); ++k) {
    if (!pairs_.active[k]) continue;
    const contact::ContactParams& p = pairs_.params[k];
    const std::uint32_t i = pairs_.i[k], j = pairs_.j[k];
    kt[i] += p.K_n;
    kt[j] += p.K_n;
    kr[i] += p.K_s * P_.radius[i] * P_.radius[i] + p.K_r + p.K_t;
    kr[j] += p.K_s * P_.radius[j] * P_.radius[j] + p.K_r + p.K_t;
  }
  for (std::size_t k = 0; k < wall_contacts_.size(); ++k) {
    if (!wall_contacts_.active[k]) continue;
    const contact::ContactParams& p = wall_contacts_.params[k];
    const std::uint32_t i = wall_contacts_.p[k];
    kt[i] += p.K_n;
    kr[i] += p.K_s * P_.radius[i] * P_.radius[i] + p.K_r + p.K_t;
  }
  return integration::critical_time_step(P_.mass, P_.inertia, kt, kr);
}

void Simulation::check_time_step() {
  const integration::CriticalStep c = critical_time_step();
  if (!std::isfinite(c.dt_crit)) return;
  const double limit = integration::kStableFactor * c.dt_crit;
  const std::string what = "time step " + fmt(cfg_.dt) + " s vs critical step " +
                           fmt(c.dt_crit) + " s (" +
                           (c.rotational ? "rotational" : "translational") +
                           " mode of particle id " + std::to_string(P_.id[c.particle]) +
                           ", from its current contacts; guaranteed-stable limit " + fmt(limit) +
                           " s)";
  if (cfg_.dt > limit) {
    if (cfg_.dt_policy == TimeStepPolicy::refuse)
      throw physics_error(what + ": unstable, refusing to run; reduce dt or scale the density up");
    if (!warned_dt_) warn_(what + ": above the stable limit");
    warned_dt_ = true;
  } else if (cfg_.dt > c.dt_crit && !warned_dt_) {
    warn_(what + ": little stability margin");
    warned_dt_ = true;
  }
}

}  // namespace granlab::engine
