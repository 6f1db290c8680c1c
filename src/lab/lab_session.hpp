#pragma once
// The state of one virtual-laboratory test while its stages run: the engine, the config, what
// shearing is measured against, and the observers that write history rows, snapshots and
// progress (the run driver binds them to files and the terminal).

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "engine/simulation.hpp"
#include "lab/lab_config.hpp"
#include "lab/sample_state.hpp"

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

  // Advance n steps in stage `stage`, emitting a history row every
  // output.history_step_interval steps (counted from the start of the run).
  void advance(const std::string& stage, std::int64_t n);
  // Measure now and emit a history row.
  SampleState emit_row(const std::string& stage);
  void warn(const std::string& message);

  std::vector<StageReport> reports;
  std::vector<std::string> warnings;

 private:
  LabConfig cfg_;
  std::unique_ptr<engine::Simulation> sim_;
};

}  // namespace granlab::lab
