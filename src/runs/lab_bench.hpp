#pragma once
// The lab benchmark (`granlab bench --lab STATE`): a stretch of the shear stage timed exactly
// as a test runs it — ledger, walls, servo, history measurements and neighbour rebuilds on —
// from a saved isotropic state (docs/benchmark.md).

#include <cstdint>
#include <string>

#include "engine/phase_times.hpp"
#include "lab/lab_config.hpp"

namespace granlab::runs {

struct LabBenchResult {
  std::size_t particles = 0;
  std::int64_t steps = 0;
  double loop_s = 0.0;              // wall time of the shear stretch [s]
  double mean_contacts = 0.0;       // sphere–sphere contacts, mean of the start and the end
  double candidate_pairs = 0.0;     // pairs in the neighbour table (within the skin) at the end
  std::int64_t neighbour_builds = 0;
  engine::PhaseTimes phases;        // [s] per phase of the step
  int threads = 1;                  // the most threads
  std::int64_t steps_with_one = 0;  // of the stretch's steps, run with one thread by the
                                    // thread governor (engine/thread_governor.hpp)
};

// Shears `state` (an isotropic.state) for `steps` steps with the test of `cfg` (its shear
// settings; its final strain is replaced by that of `steps` steps).
LabBenchResult lab_benchmark(const lab::LabConfig& cfg, const std::string& state, std::int64_t steps);

}  // namespace granlab::runs
