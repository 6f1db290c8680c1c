#pragma once
// A lab run's checkpoint (docs/outputs.md, "Checkpoints"): one engine checkpoint file
// (engine::Simulation::save: versioned, checksummed, written atomically) whose data is the
// run's record — where its stages are (the cursor, with the running stage's loop state), the
// stage reports and warnings so far, what shearing is measured against, the shear curve kept
// for the summary, the snapshots written, and the lengths of history.csv and fabric.csv at
// that moment. With it a killed run continues (granlab run --resume DIR) to the same bytes as a
// run that never stopped.
//
// A run keeps two: DIR/checkpoint.state, the newest, and DIR/checkpoint.prev.state, the one
// before (the newest is moved there before a new one is written). The newest valid one is used;
// one that is corrupt, truncated or foreign is refused by name and the previous one is tried.

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "engine/simulation.hpp"
#include "lab/lab_session.hpp"
#include "lab/sample_state.hpp"
#include "lab/stage_cursor.hpp"
#include "measurements/measurement_sphere.hpp"

namespace granlab::runs {

// The shearing curve, kept for the summary.
struct ShearSeries {
  std::vector<double> eps_1, phi, q, p, e, cn, balance, servo, inertial;
  lab::SampleState last;

  void add(const lab::SampleState& st);
};

struct RunRecord {
  std::string config_toml;  // config.resolved.toml of the run (a resume must read the same)
  std::string stop_after;   // RunOptions::stop_after of the run
  std::string from_state;   // RunOptions::from_state of the run
  double wall_clock_s = 0.0;  // of the run so far [s]
  lab::StageCursor cursor;
  std::vector<lab::StageReport> reports;
  std::vector<std::string> warnings;
  lab::ShearReference reference;
  std::uint64_t history_bytes = 0, fabric_bytes = 0;  // file lengths then
  long history_rows = 0, fabric_rows = 0;
  std::optional<lab::SampleState> before_shear;  // measured just before shearing
  ShearSeries shear;
  std::map<engine::ParticleId, Vec3> shear_start;  // positions at the start of shearing
  std::vector<double> snapshot_strains;            // of the snapshots written, in order
  std::optional<measurements::UniformityCheck> uniformity;
};

// The record as bytes, and back (throws granlab::Error naming `file` when they do not parse).
std::string encode_run_record(const RunRecord& r);
RunRecord decode_run_record(const std::string& bytes, const std::string& file);

inline constexpr const char* kCheckpointFile = "checkpoint.state";
inline constexpr const char* kPreviousCheckpointFile = "checkpoint.prev.state";

// Write the run's checkpoint into `dir` (the newest moved to checkpoint.prev.state first);
// returns the file written.
std::string write_run_checkpoint(const std::string& dir, const engine::Simulation& sim,
                                 const RunRecord& record);

struct RunCheckpoint {
  engine::Simulation sim;
  RunRecord record;
  std::string file;                  // the checkpoint used
  std::vector<std::string> refused;  // why newer ones were not used (each names its file)
};
// The newest valid checkpoint of `dir`. Throws granlab::Error when there is none, naming each
// file and why it was refused.
RunCheckpoint read_run_checkpoint(const std::string& dir);

// Whether `dir` holds a checkpoint file (valid or not).
bool has_run_checkpoint(const std::string& dir);

// The label of a run checkpoint (its first line: stage = "checkpoint").
inline constexpr const char* kCheckpointStage = "checkpoint";

}  // namespace granlab::runs
