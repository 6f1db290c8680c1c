#pragma once
// Run settings of the engine (one struct, all SI).

#include <array>

#include "contact/model.hpp"
#include "core/vec3.hpp"
#include "walls/wall.hpp"

namespace granlab::engine {

// What to do when Δt exceeds the guaranteed-stable limit √2 Δt_crit (critical_timestep.hpp).
enum class TimeStepPolicy { refuse, warn };

struct SimulationConfig {
  double dt = 0.0;                 // time step [s] (required, > 0)
  double local_damping = 0.7;      // α of PFC local damping [-]; 0 = off
  contact::ModelParams model;      // sphere–sphere law (β = 0: plain linear model)
  contact::WallModel wall_model;   // sphere–wall law (frictionless by default)
  Vec3 gravity;                    // body acceleration [m/s²] (none in the lab)
  double skin = 0.0;               // Verlet skin [m]; 0 = 0.1 × mean diameter
  int sort_every = 20;             // Morton re-sort every this many neighbour builds (0 = never;
                                   // the first build always sorts when > 0)
  bool ledger = true;              // keep the energy ledger (does not change the trajectory)
  std::array<bool, walls::kWallCount> wall_enabled{true, true, true, true, true, true};
  walls::ServoSettings servo;      // default servo settings of every wall
  double max_overlap_fraction = 0.3;  // blow-up: overlap > this × smaller radius [-]
  double max_step_fraction = 0.5;     // blow-up: |v| Δt > this × radius per step [-]
  TimeStepPolicy dt_policy = TimeStepPolicy::refuse;
};

}  // namespace granlab::engine
