#pragma once
// The CSV behind each run-based figure of the paper (Figs. 9–20, docs/figures.md), written by
// the analyses of this module into the output folder; the PNGs are drawn from these CSVs by
// python/paper_figures.py.

#include <string>
#include <vector>

#include "analysis/run_folder.hpp"

namespace granlab::analysis {

struct FigureOptions {
  std::string fabric_run;         // Fig. 15/20 run name ("" = the representative run)
  double fabric_strain = -1.0;    // Fig. 15 axial strain (< 0 = the run's peak of φ_m)
};

struct FigureData {
  bool available = false;          // false: the runs the figure needs are missing
  std::string message;             // why not, or what was used
  std::vector<std::string> files;  // CSVs written
};

// Figures 9, 10, 11, 12, 13, 14, 15, 16, 17, 19, 20. Throws granlab::Error for another number.
FigureData write_figure_data(int figure, const std::vector<RunInfo>& runs, const std::string& out_dir,
                             const FigureOptions& options = {});

// The figure numbers handled here, in order.
std::vector<int> run_figures();

}  // namespace granlab::analysis
