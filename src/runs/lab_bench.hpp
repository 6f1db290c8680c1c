#pragma once
// The lab benchmark (`granlab bench --lab STATE`): a stretch of the shear stage timed exactly
// as a test runs it — ledger, walls, servo, history measurements and neighbour rebuilds on —
// from a saved isotropic state (docs/benchmark.md).

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "engine/phase_times.hpp"
#include "engine/thread_governor.hpp"
#include "lab/lab_config.hpp"

namespace granlab::runs {

struct LabBenchResult {
  std::size_t particles = 0;
  std::int64_t steps = 0;
  double loop_s = 0.0;              // wall time of the shear stretch [s]
  double mean_contacts = 0.0;       // sphere–sphere contacts, mean over the history rows (the
                                    // first at the start, the last at the end)
  double candidate_pairs = 0.0;     // pairs in the neighbour table (within the skin) at the end
  std::int64_t neighbour_builds = 0;
  engine::PhaseTimes phases;        // [s] per phase of the step
  int threads = 1;                  // the most threads
  std::int64_t steps_with_one = 0;  // of the stretch's steps, run with one thread by the
                                    // thread governor (engine/thread_governor.hpp)
  // With compare_steps: the stretches alternately at all threads and at one, in order.
  std::vector<engine::ThreadGovernor::Stretch> stretches;
};

// Shears `state` (an isotropic.state) for `steps` steps with the test of `cfg` (its shear
// settings; its final strain is replaced by that of `steps` steps). compare_steps > 0 (with
// more than one OpenMP thread; with one there are no stretches): instead of the thread
// governor's policy, stretches of this many steps alternately at all threads and at one
// (ThreadGovernor::Settings::compare_steps).
LabBenchResult lab_benchmark(const lab::LabConfig& cfg, const std::string& state, std::int64_t steps,
                             int compare_steps = 0);

// What the threads gave in such a comparison. Only whole stretches count. Each one-thread
// stretch is set against the mean of the all-thread stretches on either side of it, so that
// the host's drift over the run (and the sample's own change along a shear) cancels to first
// order.
struct ThreadComparison {
  int threads = 0;               // the all-thread stretches' count
  int pairs = 0;                 // one-thread stretches with a whole all-thread one each side
  double one_s_per_step = 0.0;   // mean over the whole one-thread stretches [s]
  double all_s_per_step = 0.0;   // mean over the whole all-thread stretches [s]
  std::vector<double> gains;     // per such one-thread stretch: its time / its neighbours' mean
  double gain_median = 0.0, gain_min = 0.0, gain_max = 0.0;  // of `gains` (0 when none)
  std::vector<double> tenth_medians;  // the median of each tenth of `gains`, in order (when
                                      // there are 10 or more)
};
ThreadComparison compare_threads(std::span<const engine::ThreadGovernor::Stretch> stretches);

}  // namespace granlab::runs
