#pragma once
// Where a virtual-laboratory test is within its stages, with the loop state of the stage that
// runs: everything a checkpoint needs, beside the engine state, to continue the stage exactly
// where it stopped (runs/run_record.hpp saves it; docs/outputs.md, "Checkpoints"). The stage
// functions (stages.hpp) keep their loop variables here rather than in locals, so that at each
// checkpoint point (LabSession::checkpoint_point) the cursor is the whole loop state.

#include <chrono>
#include <cmath>
#include <cstdint>
#include <string>

namespace granlab::lab {

struct StageCursor {
  std::string stage;            // the stage running: "layer_3", "vertical", "isotropic", "shear"
  int layer = 0;                // UCM layer (1-based) when stage is a layer, else 0
  std::int64_t step0 = 0;       // the step count when the stage began
  double seconds_before = 0.0;  // wall clock the stage ran before this process resumed it [s]

  // A UCM layer: "compaction" (the top wall moving, compact_to) or "equilibrium" (relaxing).
  std::string phase;
  double window_start_m = 0.0;    // top wall position at the start of the jamming window [m]
  std::int64_t window_steps = 0;  // steps in the jamming window so far
  double advance_per_step = NAN;  // moving average of the wall's advance [m/step] (progress)
  std::int64_t compaction_steps = 0;  // steps of the compaction so far
  std::string compaction_ended;       // once it has ended: "target", "jammed", ...

  std::int64_t equilibrium_steps = 0;  // equilibrate: steps so far

  std::int64_t shear_step = 0;  // shear: steps since its start
  bool warned_inertia = false;  // shear: the inertial-number warning was given

  // Set when restored from a checkpoint: the stage named continues from here (the stage
  // consumes it, LabSession::enter_stage). Not saved.
  bool resume = false;
  std::chrono::steady_clock::time_point started{};  // this process's start of the stage (not saved)
};

}  // namespace granlab::lab
