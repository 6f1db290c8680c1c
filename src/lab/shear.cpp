// Conventional triaxial (CTC) and plane-strain (PSC) compression (docs/lab.md, "Shearing").
#include <cmath>
#include <fmt/format.h>

#include "io/stage_names.hpp"
#include "measurements/void_ratio.hpp"
#include "lab/stages.hpp"

namespace granlab::lab {

using walls::WallId;

void shear_stage(LabSession& s) {
  const LabConfig& c = s.config();
  const ShearConfig& S = c.shear;
  engine::Simulation& sim = s.sim();
  StageCursor& cur = s.cursor;  // the loop state (stage_cursor.hpp): kept there for checkpoints
  const double dt = sim.config().dt;
  const bool resumed = s.enter_stage(io::stage_names::shear);

  if (!resumed) {  // (a resumed shear has its reference, ledger and walls restored)
    // Reference: strains and energies are counted from here (docs/measurements.md, "The start
    // of shearing").
    s.reference.box = wall_box(sim);
    s.reference.volume_m3 = s.reference.box.volume_m3();
    s.reference.strain_rate = S.strain_rate;
    s.reference.density = c.assembly.density;
    sim.reset_ledger();

    // Axial loading: top and bottom walls approach at constant speed, ε̇ H0 / 2 each, so the
    // engineering axial strain grows at ε̇ (strain after n steps = ε̇ n Δt).
    const double H0 = s.reference.box.length_m(2);
    const double v = 0.5 * S.strain_rate * H0;
    sim.set_wall_velocity(WallId::z_lo, +v);
    sim.set_wall_velocity(WallId::z_hi, -v);
    sim.set_wall_servo(WallId::x_lo, c.isotropic.sigma3);
    sim.set_wall_servo(WallId::x_hi, c.isotropic.sigma3);
    if (S.test == "ctc") {
      sim.set_wall_servo(WallId::y_lo, c.isotropic.sigma3);
      sim.set_wall_servo(WallId::y_hi, c.isotropic.sigma3);
    } else {  // PSC: ε2 = 0
      sim.set_wall_fixed(WallId::y_lo);
      sim.set_wall_fixed(WallId::y_hi);
    }
  }

  // Rows and snapshots at fixed step counts (exact and reproducible).
  const double strain_per_step = S.strain_rate * dt;
  auto steps_for = [&](double strain) {
    return static_cast<std::int64_t>(std::llround(strain / strain_per_step));
  };
  const std::int64_t total = steps_for(S.final_strain);
  const std::int64_t row_every = std::max<std::int64_t>(1, steps_for(c.output.history_strain_interval));
  std::vector<std::int64_t> snaps;
  for (double e : c.output.snapshot_strains) snaps.push_back(steps_for(e));
  std::sort(snaps.begin(), snaps.end());

  auto at = [&](std::int64_t k) {
    const double strain = static_cast<double>(k) * strain_per_step;
    SampleState st = s.emit_row(io::stage_names::shear);
    for (std::int64_t q : snaps)
      if (q == k && s.on_snapshot) s.on_snapshot(strain, sim);
    if (s.on_progress)
      s.on_progress(io::stage_names::shear, static_cast<double>(k) / static_cast<double>(total),
                    fmt::format("eps_1 {:.2f} %, q {:.1f} kPa, e {:.4f}", 100 * st.strain.eps_1,
                                st.stress.q / 1e3, st.void_ratio));
    if (std::isfinite(st.inertial_number) && st.inertial_number > 1e-3 && !cur.warned_inertia) {
      cur.warned_inertia = true;
      s.warn(fmt::format("shear: inertial number {:.2e} > 1e-3 at eps_1 = {:.2f} %: not "
                         "quasi-static; lower shear.strain_rate",
                         st.inertial_number, 100 * st.strain.eps_1) +
             " (said once; the history has I at every row)");
    }
  };

  if (!resumed) at(0);
  std::int64_t& k = cur.shear_step;  // steps since the start of shearing
  while (k < total) {
    s.checkpoint_point(k == 0);
    // next stop: the next row or snapshot step
    std::int64_t next = std::min(total, (k / row_every + 1) * row_every);
    for (std::int64_t q : snaps)
      if (q > k && q < next) next = q;
    sim.step(next - k);
    k = next;
    const bool row = (k % row_every == 0) || k == total ||
                     std::find(snaps.begin(), snaps.end(), k) != snaps.end();
    if (row) at(k);
  }
  for (int w = 0; w < walls::kWallCount; ++w) sim.set_wall_fixed(static_cast<WallId>(w));
  StageReport r;
  r.name = io::stage_names::shear;
  r.steps = sim.step_count() - cur.step0;
  r.wall_seconds = s.stage_seconds();
  r.ended = "final strain";
  r.criteria = fmt::format("eps_1 = {:g}", S.final_strain);
  r.detail = fmt::format("{} to eps_1 = {:.3f} at {:.3e} 1/s", S.test, S.final_strain,
                         S.strain_rate);
  s.reports.push_back(r);
}

}  // namespace granlab::lab
