#pragma once
// The state of one virtual-laboratory test while its stages run: the engine, the config, what
// shearing is measured against, and the observers that write history rows, snapshots and
// progress (the run driver binds them to files and the terminal).

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "engine/simulation.hpp"
#include "lab/lab_config.hpp"
#include "lab/sample_state.hpp"
#include "lab/stage_cursor.hpp"

namespace granlab::lab {

// How a stage ended.
struct StageReport {
  std::string name;
  std::int64_t steps = 0;
  double wall_seconds = 0.0;
  bool converged = true;   // reached its criterion (false: stopped at its step limit)
  std::string detail;      // e.g. the final ratio and stress error
  std::string ended;       // why it ended: "criteria", "step limit", "at once", "strain", ...
  std::string criteria;    // the criteria it was judged by
  std::int64_t compaction_steps = 0;  // UCM layers: steps of the wall compaction (the rest relax)
  std::string compaction_ended;       // UCM layers: "target" or "jammed"
};

class LabSession {
 public:
  explicit LabSession(LabConfig cfg);

  const LabConfig& config() const { return cfg_; }
  bool has_simulation() const { return sim_ != nullptr; }
  engine::Simulation& sim();
  const engine::Simulation& sim() const;
  void set_simulation(engine::Simulation s);

  ShearReference reference;  // set when shearing starts (before: the current box, no rate)

  // Observers (any may be empty).
  std::function<void(const std::string& stage, const SampleState&)> on_row;
  std::function<void(double strain, const engine::Simulation&)> on_snapshot;
  // stage, fraction of the stage done (NaN: unknown), a short status
  std::function<void(const std::string& stage, double fraction, const std::string& status)>
      on_progress;
  std::function<void(const std::string& message)> on_warning;
  // Write a checkpoint of the whole run now (the engine, the cursor, the reports, ...); returns
  // the file written. Empty: no checkpoints.
  std::function<std::string()> on_checkpoint;

  // Advance n steps in stage `stage`, emitting a history row every
  // output.history_step_interval steps (counted from the start of the run). Signals are
  // polled at the callers' checkpoint points, not here.
  void advance(const std::string& stage, std::int64_t n);
  // Measure now and emit a history row.
  SampleState emit_row(const std::string& stage);
  void warn(const std::string& message);

  // Begin stage `name` (the cursor reset to its start), or continue it when the cursor was
  // restored from a checkpoint taken in it: then true, and the cursor holds its loop state.
  bool enter_stage(const std::string& name);
  // Whether a restored cursor waits to continue stage `name` (enter_stage not yet called).
  bool resuming(const std::string& name) const { return cursor.resume && cursor.stage == name; }
  // Wall clock of the current stage so far, a resumed stage's earlier run included [s].
  double stage_seconds() const;
  // A point in a stage's loop where its whole state is in `cursor` (and the engine). A
  // checkpoint is written here when `stage_start`, when output.checkpoint_steps or
  // output.checkpoint_minutes have passed since the last one, and when SIGINT or SIGTERM came;
  // after a signal the run then stops with an Error of kind interrupted naming the checkpoint.
  void checkpoint_point(bool stage_start = false);
  // A checkpoint of step `step` is in `file` (written, or restored from): the interval counts
  // from here.
  void checkpoint_written(std::int64_t step, std::string file);

  StageCursor cursor;
  std::vector<StageReport> reports;
  std::vector<std::string> warnings;

 private:
  LabConfig cfg_;
  std::unique_ptr<engine::Simulation> sim_;
  std::int64_t last_checkpoint_step_ = -1;
  std::string last_checkpoint_file_;
  std::chrono::steady_clock::time_point last_checkpoint_time_ = std::chrono::steady_clock::now();
};

}  // namespace granlab::lab
