#pragma once
// One complete virtual-laboratory test into a run folder (docs/outputs.md): the stages of
// stages.hpp with history.csv, snapshots, restartable states and summary.json.

#include <optional>
#include <string>

#include "lab/lab_config.hpp"

namespace granlab::runs {

struct RunOptions {
  std::string out_dir;     // the run folder (created; refused if it holds a run, unless force)
  std::string from_state;  // start from a saved prepared.state or isotropic.state ("" = fresh)
  bool force = false;      // write into a folder that already holds a run
  bool progress = true;    // progress line on stderr
  std::string stop_after;  // "" (run to the end), "prepared" or "isotropic": stop once that
                           // state is saved (a campaign prepares samples once, shears many)
  bool resume = false;     // continue the run in out_dir from its newest valid checkpoint
                           // (cfg: read from its config.resolved.toml; from_state, force and
                           // stop_after are the run's own, from the checkpoint)
};

// Runs the test, or continues it (resume). Throws granlab::Error on bad input or a failed run
// (files written so far are complete: rows are flushed, states and summaries written
// atomically). Checkpoints (run_record.hpp) are written at every stage's start, every
// output.checkpoint_steps steps or output.checkpoint_minutes minutes, and on SIGINT or SIGTERM,
// after which the run stops with an Error of kind interrupted that says how to resume it.
void run_lab(const lab::LabConfig& cfg, const RunOptions& options);

// The warning given before shearing when the void ratio measured then, e_before_shear, differs
// from the target void ratio of the last layer, e_target, by more than
// measurements::kVoidRatioTolerance (0.01); nothing when within it or when either is not finite.
std::optional<std::string> void_ratio_warning(double e_before_shear, double e_target);

}  // namespace granlab::runs
