// Multi-layer under-compaction (docs/lab.md, "Under-compaction layers"; Jiang et al. 2003).
#include <cmath>
#include <fmt/format.h>
#include <numbers>
#include <vector>

#include "core/error.hpp"
#include "io/stage_names.hpp"
#include "lab/compaction_progress.hpp"
#include "lab/placement.hpp"
#include "lab/psd.hpp"
#include "lab/stages.hpp"

namespace granlab::lab {

using walls::WallId;

namespace {

double sphere_volume(double r) { return 4.0 / 3.0 * std::numbers::pi * r * r * r; }

// Move the top wall down to `target` [m] at the strain rate `rate` of the current height, but
// never pressing harder than `max_stress` [Pa]: the wall is servo-controlled to max_stress with
// its speed capped at rate × height, its gain from the assembly's measured response (a loose
// assembly is soft: the wall runs at the cap). The particles follow the wall affinely
// (Simulation::set_affine_axis), so the whole assembly is compressed homogeneously and the
// heavy (density-scaled) particles put up no dynamic resistance of their own. The last step
// lands on the target. When the wall, pressing at nearly max_stress, advances less than 1 % of
// its free path (rate × height × time) in `window` steps, the assembly holds the stress and
// only creeps: it has jammed looser than the target (returns false).
bool compact_to(LabSession& s, const std::string& stage, double target, double rate,
                double max_stress, double relaxation, std::int64_t window) {
  engine::Simulation& sim = s.sim();
  StageCursor& c = s.cursor;  // the loop state (stage_cursor.hpp): kept there for checkpoints
  const double dt = sim.config().dt;
  const double bottom = sim.wall(WallId::z_lo).position;
  const std::int64_t chunk = 20;
  if (c.compaction_steps == 0) {
    c.window_start_m = sim.wall(WallId::z_hi).position;
    c.window_steps = 0;
    c.advance_per_step = NAN;
  }
  sim.set_affine_axis(2);  // the whole assembly compressed with the wall (quasi-static)
  while (true) {
    s.checkpoint_point(c.compaction_steps == 0);
    const double top = sim.wall(WallId::z_hi).position;
    const double v_cap = rate * (top - bottom);  // [m/s]
    if (top - target <= v_cap * dt) {  // the last step: land on the target
      sim.set_wall_velocity(WallId::z_hi, -(top - target) / dt);
      s.advance(stage, 1);
      break;
    }
    sim.set_wall_servo(WallId::z_hi, max_stress, walls::ServoSettings{relaxation, v_cap, true});
    s.advance(stage, chunk);
    c.window_steps += chunk;
    c.compaction_steps += chunk;
    // moving average over about ten chunks of the wall's advance per step
    const double advance = (top - sim.wall(WallId::z_hi).position) / static_cast<double>(chunk);
    c.advance_per_step =
        std::isnan(c.advance_per_step) ? advance : 0.9 * c.advance_per_step + 0.1 * advance;
    if (c.window_steps >= window) {
      const double moved = c.window_start_m - sim.wall(WallId::z_hi).position;
      // Jammed: pressing at nearly the cap, the wall advances at less than 1 % of its free
      // speed (the assembly holds the stress and only creeps).
      const double free_path = v_cap * dt * static_cast<double>(c.window_steps);
      if (moved < 0.01 * free_path && sim.wall_stress(WallId::z_hi) > 0.9 * max_stress) {
        sim.set_wall_fixed(WallId::z_hi);
        sim.set_affine_axis(-1);
        return false;
      }
      c.window_start_m = sim.wall(WallId::z_hi).position;
      c.window_steps = 0;
    }
    if (s.on_progress)
      s.on_progress(stage,
                    compaction_fraction(c.compaction_steps,
                                        sim.wall(WallId::z_hi).position - target,
                                        c.advance_per_step),
                    fmt::format("compacting: top wall at {:.4f} mm, target {:.4f} mm, "
                                "{:.1f} kPa",
                                sim.wall(WallId::z_hi).position * 1e3, target * 1e3,
                                sim.wall_stress(WallId::z_hi) / 1e3));
  }
  sim.set_wall_fixed(WallId::z_hi);
  sim.set_affine_axis(-1);
  return true;
}

}  // namespace

namespace {

// Layer k (1-based k + 1): its spheres at random non-overlapping positions above the assembly,
// added to the session (the first layer creates the simulation).
void add_layer(LabSession& s, const PreparationInputs& in, std::size_t k,
               const std::vector<double>& layer_r, double layer_solids, double r_max) {
  const AssemblyConfig& A = in.assembly;
  const PreparationConfig& P = in.preparation;
  const double Lx = A.box_x, Ly = A.box_y;
  const std::size_t count = layer_r.size();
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
  opt.seed = in.seed * 1000003ULL + k + 1;
  const std::vector<Vec3> pos = place_spheres(layer_r, region, old_x, old_r, opt);

  if (!s.has_simulation()) {
    engine::ParticleSet ps;
    for (std::size_t q = 0; q < count; ++q)
      ps.add_particle(pos[q], layer_r[q], A.density, static_cast<int>(k + 1));
    Box box{Vec3{0, 0, 0}, Vec3{Lx, Ly, base + height}, {false, false, false}};
    s.set_simulation(engine::Simulation(std::move(ps), box, preparation_engine_config(in)));
  } else {
    engine::Simulation& sim = s.sim();
    sim.set_wall_position(WallId::z_hi, base + height);
    std::vector<engine::Simulation::NewParticle> add;
    for (std::size_t q = 0; q < count; ++q)
      add.push_back({pos[q], layer_r[q], A.density, static_cast<int>(k + 1), {}, {}});
    sim.add_particles(add);
    sim.reset_ledger();  // the preparation's ledger restarts with each layer
  }
}

// The whole assembly compressed to layer k's target void ratio, then brought to equilibrium;
// the layer's report. `solids`: V_solids of the layers so far [m³]. The cursor's phase says
// where the layer is: "compaction" (from its start, or from a checkpoint) or "equilibrium".
void compact_layer(LabSession& s, const PreparationInputs& in, std::size_t k, double solids) {
  const PreparationConfig& P = in.preparation;
  const double Lx = in.assembly.box_x, Ly = in.assembly.box_y;
  const std::string stage = io::stage_names::layer(k + 1);
  StageCursor& c = s.cursor;
  if (c.phase == "compaction") {
    // Compress the whole assembly to the layer's target void ratio, then equilibrium.
    const double target_top = (1.0 + P.void_ratios[k]) * solids / (Lx * Ly);
    const double top = s.sim().wall(WallId::z_hi).position;
    c.compaction_ended = "target";
    if (c.compaction_steps > 0 || target_top < top) {
      if (!compact_to(s, stage, target_top, P.compaction_strain_rate, P.vertical_stress,
                      in.engine.servo_relaxation, 2000)) {
        c.compaction_ended = "jammed";
        s.warn(fmt::format("{}: the assembly jammed at e = {:.4f}, looser than the target {:.4f} "
                           "(the top wall, pressing at up to preparation.vertical_stress = {:g} "
                           "Pa, stopped moving); compaction stopped there",
                           stage, s.sim().wall(WallId::z_hi).position * Lx * Ly / solids - 1.0,
                           P.void_ratios[k], P.vertical_stress));
      }
    } else {
      c.compaction_ended = "generated below the target";
      s.warn(fmt::format("{}: generated at e = {:.3f}, already below the target {:.3f}; not "
                         "compacted",
                         stage, top * Lx * Ly / solids - 1.0, P.void_ratios[k]));
    }
    c.compaction_steps = s.sim().step_count() - c.step0;
    c.phase = "equilibrium";
    c.equilibrium_steps = 0;
  }
  EquilibriumCriteria eq;
  eq.ratio = P.equilibrium_ratio;
  eq.stress_scale = P.vertical_stress;
  eq.motion = P.equilibrium_motion;
  eq.max_steps = P.equilibrium_max_steps;
  StageReport r = equilibrate(s, stage, eq);
  r.steps = s.sim().step_count() - c.step0;
  r.compaction_steps = c.compaction_steps;
  r.compaction_ended = c.compaction_ended;
  r.wall_seconds = s.stage_seconds();
  r.detail = fmt::format("e = {:.4f} (target {:.4f}); {}",
                         s.sim().wall(WallId::z_hi).position * Lx * Ly / solids - 1.0,
                         P.void_ratios[k], r.detail);
  s.reports.push_back(r);
  s.emit_row(stage);
}

}  // namespace

void prepare_ucm(LabSession& s, const PreparationInputs& in) {
  const AssemblyConfig& A = in.assembly;
  const PreparationConfig& P = in.preparation;
  const auto N = static_cast<std::size_t>(A.n_particles);
  const std::size_t layers = P.void_ratios.size();
  const double Lx = A.box_x, Ly = A.box_y;

  std::vector<double> radii = generate_diameters(A.psd, N, in.seed);
  for (double& r : radii) r *= 0.5;
  const double r_max = *std::max_element(radii.begin(), radii.end());
  if (2.0 * r_max >= std::min(Lx, Ly))
    throw Error(fmt::format("assembly: the largest sphere (d = {:g} m) does not fit between the "
                            "lateral walls ({:g} x {:g} m)",
                            2 * r_max, Lx, Ly));

  // A run resumed within layer m (1-based) has layers 1 … m − 1 and layer m's spheres already.
  const std::size_t resumed_layer = s.cursor.resume ? static_cast<std::size_t>(s.cursor.layer) : 0;
  double solids = 0.0;  // V_solids of the layers so far [m³]
  std::size_t first = 0;
  for (std::size_t k = 0; k < layers; ++k) {
    // Layer k: N/layers spheres; the first layers take the remainder.
    const std::size_t count = N / layers + (k < N % layers ? 1 : 0);
    const std::vector<double> layer_r(radii.begin() + static_cast<std::ptrdiff_t>(first),
                                      radii.begin() + static_cast<std::ptrdiff_t>(first + count));
    first += count;
    double layer_solids = 0.0;
    for (double r : layer_r) layer_solids += sphere_volume(r);

    solids += layer_solids;
    if (k + 1 < resumed_layer) continue;
    if (!s.enter_stage(io::stage_names::layer(k + 1))) {  // a new layer: its spheres first
      s.cursor.layer = static_cast<int>(k + 1);
      s.cursor.phase = "compaction";
      add_layer(s, in, k, layer_r, layer_solids, r_max);
    }
    compact_layer(s, in, k, solids);
  }
}

}  // namespace granlab::lab
