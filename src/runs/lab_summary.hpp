#pragma once
// summary.json of a lab run from what the run kept (docs/outputs.md, "summary.json"): the run's
// identification, its stages, the uniformity check and the results of shearing.

#include <vector>

#include "io/run_summary.hpp"
#include "lab/lab_config.hpp"
#include "lab/lab_session.hpp"
#include "lab/sample_state.hpp"
#include "measurements/measurement_sphere.hpp"
#include "runs/run_record.hpp"

namespace granlab::runs {

// The identification of a run (the start of summary.json), for campaigns and figures.
io::RunSummary describe(const lab::LabConfig& cfg);

std::vector<io::StageSummary> stage_summaries(const std::vector<lab::StageReport>& reports);

io::UniformitySummary uniformity_summary(const measurements::UniformityCheck& u);

// The results of shearing, from the shear rows and the state measured just before shearing;
// e_target: the target void ratio of the last layer.
void add_shear_results(io::RunSummary& sum, const ShearSeries& shear,
                       const lab::SampleState& before_shear, double e_target);

}  // namespace granlab::runs
