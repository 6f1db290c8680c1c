#pragma once
// summary.json of a run folder (docs/outputs.md, "summary.json"): one struct, written by the run
// driver and read back by campaigns and the analyses, through one JSON library (nlohmann-json).
//
// The keys are written in the order of the fields below. A double that could not be computed
// (NaN, ±inf) is written as null and read back as NaN; an optional field that is not set is
// not written. Reading is lenient about what is missing, so older run folders still load: a key
// that is absent (or null) leaves the field at its default (NaN, "", 0, nullopt, empty); keys
// the struct does not know are ignored. A key of the wrong type is an error naming the file and
// the key.

#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace granlab::io {

inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// How one stage ended: an entry of "stages", keyed by the stage's name, in the order the
// stages ran.
struct StageSummary {
  std::string name;                              // the key (e.g. "layer1", "shear")
  std::int64_t steps = 0;                        // time steps of the stage
  double wall_clock_s = kNaN;                    // [s]
  bool converged = true;                         // reached its criterion (false: step limit)
  std::optional<std::string> ended;              // why it ended: "criteria", "step limit", ...
  std::optional<std::string> criteria;           // the criteria it was judged by
  std::optional<std::int64_t> compaction_steps;  // UCM layers: steps of the wall compaction
  std::optional<std::string> compaction_ended;   // UCM layers: "target", "jammed", ...
  std::string detail;                            // e.g. the final ratio and stress error
};

// The uniformity check after isotropic compression (docs/measurements.md, "Uniformity check").
struct UniformitySummary {
  double radius_m = kNaN;                // radius of the measurement spheres [m]
  double particles_per_sphere = kNaN;    // particles a sphere holds at that radius [-]
  std::vector<double> void_ratios;       // void ratio in each sphere [-]
  double mean_void_ratio = kNaN;         // [-]
  double max_relative_deviation = kNaN;  // max |e_k − mean| / mean [-]
  bool pass = false;                     // every deviation within 10 %
};

struct RunSummary {
  // What identifies the run: its config.
  std::string title;
  std::string test;    // "ctc" or "psc"
  std::string sample;  // "dense", "loose" or "custom"
  double e_ini_target = kNaN;  // target void ratio of the last layer [-]
  double beta = kNaN, zeta_c = kNaN, mu = kNaN;  // [-]
  std::optional<bool> rolling, twisting, equal_stiffness;
  double sigma3 = kNaN;       // [Pa]
  double strain_rate = kNaN;  // [1/s]
  std::uint64_t seed = 0;
  // A run stopped before shearing (run --stop-after): the last stage it ran ("vertical" for
  // --stop-after prepared, "isotropic"). Not set for a sheared run.
  std::optional<std::string> stopped_after;
  std::int64_t n_particles = 0;

  // The results of shearing: written only for a sheared run (stopped_after not set).
  double e_before_shear = kNaN;            // void ratio just before shearing [-]
  double e_before_shear_deviation = kNaN;  // e_before_shear − e_ini_target [-]
  double p_before_shear = kNaN;            // mean stress just before shearing [Pa]
  double peak_phi_deg = kNaN, strain_at_peak = kNaN, residual_phi_deg = kNaN;  // [°], [-], [°]
  double q_peak = kNaN, q_cs = kNaN, p_cs = kNaN;  // [Pa]
  double e_cs = kNaN, CN_cs = kNaN;                // [-]
  double share_D_s = kNaN, share_D_r = kNaN, share_D_t = kNaN;  // of W at the end [-]
  double share_D_damp = kNaN, share_D_visc = kNaN, share_elastic = kNaN;
  double max_balance_error = kNaN, max_servo_error = kNaN;             // over the shear rows [-]
  double inertial_number_min = kNaN, inertial_number_max = kNaN;       // over the shear rows [-]
  double wall_clock_s = kNaN;                                          // of the run [s]

  std::int64_t steps = 0;                       // time steps of the run
  std::vector<StageSummary> stages;             // in the order they ran
  std::optional<UniformitySummary> uniformity;  // sheared runs that ran the isotropic stage
  std::int64_t warnings = 0;                    // warnings given (warnings.txt)

  bool sheared() const { return !stopped_after.has_value(); }
};

// The summary as JSON text (two-space indent, a trailing newline).
std::string run_summary_json(const RunSummary& summary);
// Write summary.json atomically (core/atomic_file.hpp).
void write_run_summary(const std::string& path, const RunSummary& summary);

// Parse summary.json text; `source` names it in error messages. Throws granlab::Error on
// malformed JSON, a top level that is not an object, or a key of the wrong type.
RunSummary parse_run_summary(const std::string& text, const std::string& source);
// Read and parse a file (throws granlab::Error naming the path).
RunSummary read_run_summary(const std::string& path);

}  // namespace granlab::io
