#pragma once
// Which runs each figure uses (docs/figures.md), chosen from what identifies the runs
// (summary.json fields), never from their results.

#include <optional>
#include <string>
#include <vector>

#include "analysis/run_folder.hpp"

namespace granlab::analysis {

using RunList = std::vector<const RunInfo*>;

// The most common ζ_c among the runs with the standard model (ties: the smallest); NaN if none.
double common_zeta_c(const std::vector<RunInfo>& runs);

// The runs of the main test matrix (docs/figures.md, "Which runs a figure uses"): standard
// model, ζ_c = common_zeta_c, test kind `test` ("" = any).
RunList matrix_runs(const std::vector<RunInfo>& runs, const std::string& test);

// For each target, the nearest value present (each value at most once, in target order).
std::vector<double> nearest_values(const std::vector<double>& present, const std::vector<double>& targets);

// Distinct values (within 1e-9), sorted.
std::vector<double> distinct(std::vector<double> values);

// The representative run among `candidates` (Figs. 10, 13, 15, 20): the standard model first,
// then dense, then σ3 nearest 100 kPa, then β nearest 0.3 (the lab's default test,
// docs/lab.md), then by name. nullptr if none.
const RunInfo* representative(const RunList& candidates);

// "rolling+twisting", "Kr=Kt", "rolling only", "twisting only" or "none".
std::string variant_name(const RunInfo& run);

bool same_value(double a, double b);  // |a − b| <= 1e-9 (1 + |a|)

}  // namespace granlab::analysis
