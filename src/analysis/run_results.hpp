#pragma once
// Per-run results for the figures (docs/measurements.md, "Strength window" and "Critical-state
// window"), recomputed from the shear rows of history.csv with granlab::measurements (the same
// definitions as summary.json), or taken from summary.json when the run has fewer than two shear
// rows.

#include <string>
#include <vector>

#include "analysis/run_folder.hpp"
#include "measurements/critical_state.hpp"

namespace granlab::analysis {

struct RunStrength {
  double peak_phi_deg = 0.0;      // max φ_m [°]
  double strain_at_peak = 0.0;    // ε1 at the (first) peak [-]
  double residual_phi_deg = 0.0;  // mean φ_m over the final strain window [°]
  bool from_history = false;      // false: read from summary.json
};
// Throws granlab::Error if neither the history nor the summary has the values.
RunStrength run_strength(const RunInfo& run);

struct RunCriticalState {
  double q_Pa = 0.0;  // mean deviator stress over the final window [Pa]
  double p_Pa = 0.0;  // mean stress [Pa]
  double e = 0.0;     // void ratio [-]
  double CN = 0.0;    // mechanical coordination number [-]
  double e_start = 0.0;  // void ratio at the start of shearing [-] (NaN without history)
  bool from_history = false;
};
RunCriticalState run_critical_state(const RunInfo& run);

// One critical-state point of a run, tagged with its group.
struct CsGroupPoint {
  std::string test;       // "ctc" / "psc"
  double beta = 0.0;      // [-]
  double sigma3_Pa = 0.0; // [Pa]
  double p_Pa = 0.0;      // [Pa]
  double e = 0.0;         // [-]
};
// The critical-state line of one group (one test kind and one β; both e_ini together: the
// paper's CSL is unique per β).
struct CslFit {
  std::string test;
  double beta = 0.0;
  std::size_t points = 0;   // runs in the group
  std::size_t sigma3_values = 0;  // distinct σ3 among them
  bool fitted = false;      // needs >= 2 distinct σ3
  measurements::CriticalStateLine line;  // e = Γ − λ log10(p / 1 kPa)
};
// Groups by (test, β) (β equal within 1e-9), sorted by test then β; fits every group with at
// least two distinct σ3 (relative difference > 1e-6) using measurements::fit_critical_state_line.
std::vector<CslFit> fit_csl_groups(const std::vector<CsGroupPoint>& points);

}  // namespace granlab::analysis
