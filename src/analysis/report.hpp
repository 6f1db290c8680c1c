#pragma once
// report.md of `granlab figure report`: the figures, the fitted numbers (CSL Γ, λ per β; the
// friction angles per run) and the computed trend checks (trends.hpp).

#include <string>
#include <vector>

#include "analysis/run_folder.hpp"

namespace granlab::analysis {

struct FigureNote {
  int figure = 0;
  std::vector<std::string> pngs;  // file names in the output folder
  std::string note;               // what was used, or why skipped
  bool drawn = false;
};

// The marker of a run whose void ratio before shearing is off its target (RunInfo::
// void_ratio_off_target) in report.md.
inline constexpr const char* kOffTargetMarker = "⚠";

// The friction-angle section of report.md: one row per run with shear rows (identity, the
// target and the reached void ratio before shearing side by side, the off-target marker, peak
// and residual φ), then a note defining the two void ratios and counting the marked runs.
std::string friction_table(const std::vector<RunInfo>& runs);

// Writes out_dir/report.md; returns its path.
std::string write_report(const std::vector<RunInfo>& runs, const std::string& runs_dir,
                         const std::string& out_dir, const std::vector<FigureNote>& figures);

}  // namespace granlab::analysis
