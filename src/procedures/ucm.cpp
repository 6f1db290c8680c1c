// Multi-layer under-compaction (virtual-lab.md §2; Jiang et al. 2003).
#include <chrono>
#include <cmath>
#include <fmt/format.h>
#include <numbers>
#include <vector>

#include "core/error.hpp"
#include "procedures/placement.hpp"
#include "procedures/psd.hpp"
#include "procedures/stages.hpp"

namespace granlab::procedures {

using walls::WallId;

namespace {

double sphere_volume(double r) { return 4.0 / 3.0 * std::numbers::pi * r * r * r; }

// Move the top wall down at the constant strain rate `rate` of the current height until it is
// at `target` [m] (the last step lands on it). The particles are heavy (density scaling), so a
// moving wall meets a dynamic resistance of order ρ c v (c: the wave speed of the packing):
// whenever the top-wall stress stays above `max_stress` [Pa] for `window` steps, the wall
// stops and the assembly relaxes (up to `relax_steps`); if the stress is still above
// `max_stress` then, the assembly has jammed looser than the target and pushing on would
// only crush it (returns false); otherwise compaction resumes.
bool compact_to(LabSession& s, const std::string& stage, double target, double rate,
                double max_stress, std::int64_t window, std::int64_t relax_steps) {
  engine::Simulation& sim = s.sim();
  const double dt = sim.config().dt;
  const double bottom = sim.wall(WallId::z_lo).position;
  const double start = sim.wall(WallId::z_hi).position;
  const std::int64_t chunk = 50;
  std::int64_t loaded = 0;  // consecutive steps above max_stress
  auto relax = [&] {
    sim.set_wall_fixed(WallId::z_hi);
    for (std::int64_t q = 0; q < relax_steps; ++q) {
      s.advance(stage, 1);
      if (sim.wall_stress(WallId::z_hi) < 0.5 * max_stress) return true;
    }
    return sim.wall_stress(WallId::z_hi) < max_stress;
  };
  while (sim.wall(WallId::z_hi).position > target) {
    const double top = sim.wall(WallId::z_hi).position;
    double v = rate * (top - bottom);  // [m/s]
    const double steps_left = (top - target) / (v * dt);
    std::int64_t n = chunk;
    if (steps_left <= static_cast<double>(chunk)) {
      n = std::max<std::int64_t>(1, static_cast<std::int64_t>(std::ceil(steps_left)));
      v = (top - target) / (static_cast<double>(n) * dt);
    }
    sim.set_wall_velocity(WallId::z_hi, -v);
    for (std::int64_t q = 0; q < n; ++q) {
      s.advance(stage, 1);
      loaded = sim.wall_stress(WallId::z_hi) > max_stress ? loaded + 1 : 0;
      if (loaded >= window) {
        if (!relax()) return false;  // jammed: the stress stays without the wall moving
        loaded = 0;
        break;  // resume at the rate of the new height
      }
    }
    if (s.on_progress)
      s.on_progress(stage, (start - sim.wall(WallId::z_hi).position) / (start - target),
                    fmt::format("compacting: top wall at {:.4f} mm, target {:.4f} mm",
                                sim.wall(WallId::z_hi).position * 1e3, target * 1e3));
  }
  sim.set_wall_fixed(WallId::z_hi);
  return true;
}

}  // namespace

void prepare_ucm(LabSession& s) {
  const LabConfig& c = s.config();
  const AssemblyConfig& A = c.assembly;
  const PreparationConfig& P = c.preparation;
  const auto N = static_cast<std::size_t>(A.n_particles);
  const std::size_t layers = P.void_ratios.size();
  const double Lx = A.box_x, Ly = A.box_y;

  std::vector<double> radii = generate_diameters(A.psd, N, c.seed);
  for (double& r : radii) r *= 0.5;
  const double r_max = *std::max_element(radii.begin(), radii.end());
  if (2.0 * r_max >= std::min(Lx, Ly))
    throw Error(fmt::format("assembly: the largest sphere (d = {:g} m) does not fit between the "
                            "lateral walls ({:g} x {:g} m)",
                            2 * r_max, Lx, Ly));

  double solids = 0.0;  // V_solids of the layers so far [m³]
  std::size_t first = 0;
  for (std::size_t k = 0; k < layers; ++k) {
    const auto t0 = std::chrono::steady_clock::now();
    const std::int64_t step0 = s.has_simulation() ? s.sim().step_count() : 0;
    const std::string stage = fmt::format("layer{}", k + 1);
    // Layer k: N/layers spheres; the first layers take the remainder.
    const std::size_t count = N / layers + (k < N % layers ? 1 : 0);
    const std::vector<double> layer_r(radii.begin() + static_cast<std::ptrdiff_t>(first),
                                      radii.begin() + static_cast<std::ptrdiff_t>(first + count));
    first += count;
    double layer_solids = 0.0;
    for (double r : layer_r) layer_solids += sphere_volume(r);

    // Generated at random non-overlapping positions above the assembly, at the generation
    // solid fraction (at least one largest diameter high).
    const double base = s.has_simulation() ? s.sim().wall(WallId::z_hi).position : 0.0;
    const double height =
        std::max(layer_solids / (P.generation_solid_fraction * Lx * Ly), 2.05 * r_max);
    const Region region{Vec3{0, 0, base}, Vec3{Lx, Ly, base + height}};
    std::vector<Vec3> old_x;
    std::vector<double> old_r;
    if (s.has_simulation()) {
      old_x = s.sim().particles().x;
      old_r = s.sim().particles().radius;
    }
    PlacementOptions opt;
    opt.seed = c.seed * 1000003ULL + k + 1;
    const std::vector<Vec3> pos = place_spheres(layer_r, region, old_x, old_r, opt);

    if (!s.has_simulation()) {
      engine::ParticleSet ps;
      for (std::size_t q = 0; q < count; ++q)
        ps.add_particle(pos[q], layer_r[q], A.density, static_cast<int>(k + 1));
      Box box{Vec3{0, 0, 0}, Vec3{Lx, Ly, base + height}, {false, false, false}};
      s.set_simulation(engine::Simulation(std::move(ps), box,
                                          engine_config(c, preparation_model(c))));
    } else {
      engine::Simulation& sim = s.sim();
      sim.set_wall_position(WallId::z_hi, base + height);
      std::vector<engine::Simulation::NewParticle> add;
      for (std::size_t q = 0; q < count; ++q)
        add.push_back({pos[q], layer_r[q], A.density, static_cast<int>(k + 1), {}, {}});
      sim.add_particles(add);
      sim.reset_ledger();  // the preparation's ledger restarts with each layer
    }
    solids += layer_solids;

    // Compress the whole assembly to the layer's target void ratio, then equilibrium.
    const double target_top = (1.0 + P.void_ratios[k]) * solids / (Lx * Ly);
    const double top = s.sim().wall(WallId::z_hi).position;
    if (target_top < top) {
      if (!compact_to(s, stage, target_top, P.compaction_strain_rate, P.vertical_stress, 20,
                      5000))
        s.warn(fmt::format("{}: the assembly jammed at e = {:.4f}, looser than the target {:.4f} "
                           "(it still carried preparation.vertical_stress = {:g} Pa after the "
                           "wall stopped); compaction stopped there",
                           stage, s.sim().wall(WallId::z_hi).position * Lx * Ly / solids - 1.0,
                           P.void_ratios[k], P.vertical_stress));
    } else {
      s.warn(fmt::format("{}: generated at e = {:.3f}, already below the target {:.3f}; not "
                         "compacted",
                         stage, top * Lx * Ly / solids - 1.0, P.void_ratios[k]));
    }
    EquilibriumCriteria eq;
    eq.ratio = P.equilibrium_ratio;
    eq.max_steps = P.equilibrium_max_steps;
    StageReport r = equilibrate(s, stage, eq);
    r.steps = s.sim().step_count() - step0;
    r.wall_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    r.detail = fmt::format("e = {:.4f} (target {:.4f}); {}",
                           s.sim().wall(WallId::z_hi).position * Lx * Ly / solids - 1.0,
                           P.void_ratios[k], r.detail);
    s.reports.push_back(r);
    s.emit_row(stage);
  }
}

}  // namespace granlab::procedures
