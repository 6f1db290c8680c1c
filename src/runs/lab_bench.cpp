#include "runs/lab_bench.hpp"

#include <chrono>
#include <omp.h>

#include "core/error.hpp"
#include "io/stage_names.hpp"
#include "runs/lab_run.hpp"
#include "runs/saved_state.hpp"
#include "lab/stages.hpp"

namespace granlab::runs {

using namespace granlab::lab;  // the lab's configs, sessions and stages

LabBenchResult lab_benchmark(const LabConfig& cfg, const std::string& state, std::int64_t steps) {
  if (saved_state_stage(state) != io::stage_names::isotropic)
    throw Error("bench --lab: " + state + " is not an isotropic.state (the benchmark shears a "
                "sample ready to shear)");
  if (steps < 1) throw Error("bench --lab: --steps must be at least 1");
  engine::Simulation restored = engine::Simulation::restore(state);
  // The stretch: `steps` steps of the test's strain rate (the shear stage ends on the whole
  // step nearest to its final strain, so this gives exactly `steps`).
  LabConfig c = cfg;
  c.shear.final_strain = static_cast<double>(steps) * c.shear.strain_rate * restored.config().dt;
  c.output.snapshot_strains.clear();
  LabSession run(c);
  run.set_simulation(std::move(restored));
  engine::Simulation& sim = run.sim();
  LabBenchResult r;
  r.particles = sim.particles().size();
  r.threads = omp_get_max_threads();
  const double contacts0 = static_cast<double>(sim.contact_count());
  const std::int64_t builds0 = sim.neighbour_builds(), step0 = sim.step_count();
  const engine::ThreadGovernor* governor = sim.thread_governor();
  const std::int64_t one0 = governor ? governor->steps_with_one() : 0;
  sim.set_phase_timing(true);
  const auto t0 = std::chrono::steady_clock::now();
  shear_stage(run);
  r.loop_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.steps = sim.step_count() - step0;
  r.steps_with_one = governor ? governor->steps_with_one() - one0 : r.steps;
  r.mean_contacts = 0.5 * (contacts0 + static_cast<double>(sim.contact_count()));
  r.neighbour_builds = sim.neighbour_builds() - builds0;
  r.candidate_pairs = static_cast<double>(sim.candidate_pairs());
  r.phases = sim.phase_times();
  return r;
}

}  // namespace granlab::runs
