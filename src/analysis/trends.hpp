#pragma once
// Computed checks of the paper's qualitative trends (docs/figures.md, "The paper's qualitative
// trends") on a set of runs. Each check states its definition, its verdict ("yes", "no"
// or "n/a" when the runs needed are missing) and the evidence (counts, numbers). Nothing here
// compares with the paper's numbers.

#include <string>
#include <vector>

#include "analysis/run_folder.hpp"

namespace granlab::analysis {

struct TrendCheck {
  std::string claim;       // the trend, as docs/figures.md lists it
  std::string definition;  // how it is computed
  std::string verdict;     // "yes", "no", "partly", "n/a"
  std::string evidence;    // e.g. "5 of 6 groups increase"
};

// Monotone-increase check used by several trends: over groups of (x, y) pairs, a group
// "increases" when y is strictly increasing in x. Returns the verdict "yes" (all groups),
// "no" (none), "partly", or "n/a" (no group with >= 2 distinct x) and the count text.
struct GroupSeries {
  std::string group;
  std::vector<double> x, y;
};
TrendCheck monotone_check(const std::string& claim, const std::string& definition,
                          const std::vector<GroupSeries>& groups, bool increasing);

std::vector<TrendCheck> trend_checks(const std::vector<RunInfo>& runs);

}  // namespace granlab::analysis
