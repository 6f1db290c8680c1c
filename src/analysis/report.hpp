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

// Writes out_dir/report.md; returns its path.
std::string write_report(const std::vector<RunInfo>& runs, const std::string& runs_dir,
                         const std::string& out_dir, const std::vector<FigureNote>& figures);

}  // namespace granlab::analysis
