// The vertical stage, the alternation and isotropic compression (docs/lab.md, "Vertical stage,
// alternation and isotropic compression").
#include <fmt/format.h>

#include "io/stage_names.hpp"
#include "lab/stages.hpp"

namespace granlab::lab {

using walls::WallId;

void vertical_stage(LabSession& s, const PreparationInputs& in) {
  engine::Simulation& sim = s.sim();
  if (!s.enter_stage(io::stage_names::vertical)) {
    // The top wall servo-controlled to the vertical stress like a compacting wall (ucm.cpp):
    // the gain from the measured response, the speed capped at the compaction rate, the
    // particles following it affinely; an unjammed assembly is compacted to its jamming point
    // this way. (A resumed stage has these in its restored walls.)
    const double height = sim.wall(WallId::z_hi).position - sim.wall(WallId::z_lo).position;
    sim.set_wall_servo(WallId::z_hi, in.preparation.vertical_stress,
                       walls::ServoSettings{in.engine.servo_relaxation,
                                            in.preparation.compaction_strain_rate * height, true});
    sim.set_affine_axis(2);
  }
  EquilibriumCriteria eq;
  eq.ratio = in.preparation.equilibrium_ratio;
  eq.stress_scale = in.preparation.vertical_stress;
  eq.motion = in.preparation.equilibrium_motion;
  eq.stress_tolerance = in.vertical_stress_tolerance;
  eq.max_steps = in.preparation.equilibrium_max_steps;
  StageReport r = equilibrate(s, io::stage_names::vertical, eq);
  sim.set_affine_axis(-1);
  r.steps = s.sim().step_count() - s.cursor.step0;
  r.detail = fmt::format("sigma_zz = {:.1f} Pa (target {:.1f}); {}",
                         s.sim().wall_stress(WallId::z_hi), in.preparation.vertical_stress,
                         r.detail);
  s.reports.push_back(r);
  s.sim().set_wall_fixed(WallId::z_hi);
  s.emit_row(io::stage_names::vertical);
}

void assign_test_model(LabSession& s) {
  s.sim().set_model(s.config().model);
  // From here on the test's own dynamics: local damping α, no FIRE.
  s.sim().set_local_damping(s.config().engine.local_damping);
  s.sim().set_fire(engine::FireSettings{});
  StageReport r;
  r.name = io::stage_names::alternation;
  r.ended = "at once";
  r.detail = fmt::format("beta = {:g}, mu = {:g} assigned to all contacts", s.config().model.beta,
                         s.config().model.mu);
  s.reports.push_back(r);
}

void isotropic_stage(LabSession& s) {
  const LabConfig& c = s.config();
  if (!s.enter_stage(io::stage_names::isotropic))  // (a resumed stage has its servos restored)
    for (int w = 0; w < walls::kWallCount; ++w)
      s.sim().set_wall_servo(static_cast<WallId>(w), c.isotropic.sigma3);
  EquilibriumCriteria eq;
  eq.ratio = c.isotropic.equilibrium_ratio;
  eq.stress_scale = c.isotropic.sigma3;
  eq.motion = c.isotropic.equilibrium_motion;
  eq.stress_tolerance = c.isotropic.stress_tolerance;
  eq.max_steps = c.isotropic.max_steps;
  StageReport r = equilibrate(s, io::stage_names::isotropic, eq);
  r.steps = s.sim().step_count() - s.cursor.step0;
  s.reports.push_back(r);
  s.emit_row(io::stage_names::isotropic);
}

}  // namespace granlab::lab
