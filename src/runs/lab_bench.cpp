#include "runs/lab_bench.hpp"

#include <algorithm>
#include <chrono>
#include <omp.h>

#include "core/error.hpp"
#include "io/stage_names.hpp"
#include "runs/lab_run.hpp"
#include "runs/saved_state.hpp"
#include "lab/stages.hpp"

namespace granlab::runs {

using namespace granlab::lab;  // the lab's configs, sessions and stages

LabBenchResult lab_benchmark(const LabConfig& cfg, const std::string& state, std::int64_t steps,
                             const int compare_steps) {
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
  if (compare_steps > 0) {  // (with one OpenMP thread there is no governor: no stretches)
    engine::ThreadGovernor::Settings compare;
    compare.compare_steps = compare_steps;
    sim.set_thread_governor(omp_get_max_threads(), compare);
  }
  LabBenchResult r;
  r.particles = sim.particles().size();
  r.threads = omp_get_max_threads();
  // The contacts: their mean over the stretch's history rows (the shear stage writes one at
  // its start, one every output.history_strain_interval and one at its end).
  double contact_sum = 0.0;
  std::int64_t rows = 0;
  run.on_row = [&](const std::string&, const SampleState&) {
    contact_sum += static_cast<double>(sim.contact_count());
    ++rows;
  };
  const std::int64_t builds0 = sim.neighbour_builds(), step0 = sim.step_count();
  const engine::ThreadGovernor* governor = sim.thread_governor();
  const std::int64_t one0 = governor ? governor->steps_with_one() : 0;
  sim.set_phase_timing(true);
  const auto t0 = std::chrono::steady_clock::now();
  shear_stage(run);
  r.loop_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.steps = sim.step_count() - step0;
  r.steps_with_one = governor ? governor->steps_with_one() - one0 : r.steps;
  r.mean_contacts = rows > 0 ? contact_sum / static_cast<double>(rows)
                             : static_cast<double>(sim.contact_count());
  r.neighbour_builds = sim.neighbour_builds() - builds0;
  r.candidate_pairs = static_cast<double>(sim.candidate_pairs());
  r.phases = sim.phase_times();
  if (compare_steps > 0 && governor != nullptr) r.stretches = governor->stretches();
  return r;
}

namespace {
// The median of `v` (the mean of the middle two for an even count).
double median_of(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t h = v.size() / 2;
  return v.size() % 2 == 1 ? v[h] : 0.5 * (v[h - 1] + v[h]);
}
}  // namespace

ThreadComparison compare_threads(std::span<const engine::ThreadGovernor::Stretch> stretches) {
  ThreadComparison c;
  if (stretches.empty()) return c;
  const std::int64_t whole = stretches.front().steps;  // every stretch but perhaps the last
  auto complete = [&](std::size_t k) { return k < stretches.size() && stretches[k].steps == whole; };
  auto per_step = [&](std::size_t k) { return stretches[k].seconds / static_cast<double>(whole); };
  double one = 0.0, all = 0.0;
  int n_one = 0, n_all = 0;
  for (std::size_t k = 0; k < stretches.size(); ++k) {
    if (!complete(k)) continue;
    if (stretches[k].threads == 1) {
      one += per_step(k);
      ++n_one;
      if (k > 0 && complete(k + 1) && stretches[k - 1].threads > 1 && stretches[k + 1].threads > 1)
        c.gains.push_back(per_step(k) / (0.5 * (per_step(k - 1) + per_step(k + 1))));
    } else {
      all += per_step(k);
      ++n_all;
      c.threads = stretches[k].threads;
    }
  }
  c.one_s_per_step = n_one > 0 ? one / n_one : 0.0;
  c.all_s_per_step = n_all > 0 ? all / n_all : 0.0;
  c.pairs = static_cast<int>(c.gains.size());
  if (c.gains.empty()) return c;
  c.gain_median = median_of(c.gains);
  c.gain_min = *std::min_element(c.gains.begin(), c.gains.end());
  c.gain_max = *std::max_element(c.gains.begin(), c.gains.end());
  if (c.gains.size() >= 10)
    for (std::size_t t = 0; t < 10; ++t)
      c.tenth_medians.push_back(median_of({c.gains.begin() + static_cast<std::ptrdiff_t>(c.gains.size() * t / 10),
                                           c.gains.begin() + static_cast<std::ptrdiff_t>(c.gains.size() * (t + 1) / 10)}));
  return c;
}

}  // namespace granlab::runs
