#pragma once
// Run folders (docs/outputs.md): find them under a directory (any folder holding a
// summary.json), read what identifies each run (summary.json, else config.resolved.toml) and its
// shear rows of history.csv.

#include <optional>
#include <limits>
#include <string>
#include <vector>

#include "analysis/table.hpp"
#include "io/run_summary.hpp"

namespace granlab::analysis {

struct RunInfo {
  std::string dir;     // the run folder
  std::string name;    // its path relative to the searched root ("." for the root itself)
  std::string test;    // "ctc" or "psc"
  std::string sample;  // "dense", "loose" or "custom"
  double e_ini_target = 0.0;  // target void ratio after the last layer [-]
  double e_before_shear = std::numeric_limits<double>::quiet_NaN();  // reached before shearing [-] (NaN: unknown)
  double beta = 0.0;          // shape parameter [-]
  double zeta_c = 0.0;        // local crushing parameter [-]
  double mu = 0.0;            // inter-particle friction [-]
  bool rolling = true;
  bool twisting = true;
  bool equal_stiffness = false;
  double sigma3_Pa = 0.0;     // confining stress [Pa]
  io::RunSummary summary;     // everything in summary.json
  TextTable shear;            // history.csv rows with stage == shear (may be empty)

  // True for the paper's standard model: both resistances on, K_r and K_t of Table 1.
  bool standard_variant() const { return rolling && twisting && !equal_stiffness; }
  // A short label, e.g. "ctc dense b=0.3 s3=100kPa".
  std::string label() const;
  bool has_shear() const { return shear.rows.size() >= 2; }
  // True when e_before_shear is off e_ini_target by more than measurements::kVoidRatioTolerance.
  bool void_ratio_off_target() const;
};

// Reads one run folder; throws granlab::Error if summary.json is missing or unreadable. A
// missing history.csv leaves `shear` empty.
RunInfo load_run(const std::string& dir, const std::string& name);

// Every run folder under `root` (recursively, root included), sorted by name. Folders whose
// files cannot be read are reported on stderr and left out.
std::vector<RunInfo> find_runs(const std::string& root);

}  // namespace granlab::analysis
