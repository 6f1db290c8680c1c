#pragma once
// Run settings of the engine (one struct, all SI).

#include <array>
#include <cstdint>

#include "contact/model.hpp"
#include "core/vec3.hpp"
#include "walls/wall.hpp"

namespace granlab::engine {

// What to do when Δt exceeds the guaranteed-stable limit √2 Δt_crit (critical_timestep.hpp).
enum class TimeStepPolicy { refuse, warn };

// FIRE relaxation (Bitzek, Koskinen, Gähler, Moseler & Gumbsch 2006, "Structural relaxation
// made simple", PRL 97, 170201), at the fixed time step of the run. After each step, with
// P = Σ F·v + M·ω over all particles: if P > 0 the velocities are turned towards the forces,
// v ← (1 − a) v + a |v| F/|F| (and ω with M), and after more than n_min such steps in a row
// a ← a f_alpha; if P ≤ 0 every velocity is set to zero and a ← alpha_start. The kinetic energy
// this removes is booked as damping (D_d). Used to relax the preparation stages.
struct FireSettings {
  double alpha_start = 0.1;  // initial mixing a [-]
  double f_alpha = 0.99;     // a is multiplied by this after each downhill step past n_min [-]
  int n_min = 5;             // downhill steps before a starts to decrease
  bool enabled = false;
  std::uint8_t unused[3]{};  // padding made explicit (saved raw in checkpoints: no stray bytes)
};
static_assert(sizeof(FireSettings) == 2 * 8 + 4 + 1 + 3, "FireSettings has hidden padding");

// The running state of FIRE (saved in checkpoints).
struct FireState {
  double alpha = 0.1;          // current mixing a [-]
  std::int64_t downhill = 0;   // steps in a row with P > 0
  std::int64_t freezes = 0;    // times the velocities were zeroed (information)
};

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
  std::uint8_t unused_a[5]{};      // padding made explicit (saved raw in checkpoints)
  walls::ServoSettings servo;      // default servo settings of every wall
  double max_overlap_fraction = 0.3;  // blow-up: overlap > this × smaller radius [-]
  double max_step_fraction = 0.5;     // blow-up: |v| Δt > this × radius per step [-]
  TimeStepPolicy dt_policy = TimeStepPolicy::refuse;
  std::uint8_t unused_b[4]{};      // padding made explicit
  FireSettings fire;               // FIRE relaxation after each step (off by default)
};
// 5 doubles, sort_every, ledger, wall_enabled, dt_policy and the two explicit paddings, and
// the structs (each without hidden padding itself)
static_assert(sizeof(SimulationConfig) == 5 * 8 + 4 + 1 + walls::kWallCount + 5 + 4 + 4 +
                                              sizeof(contact::ModelParams) +
                                              sizeof(contact::WallModel) + sizeof(Vec3) +
                                              sizeof(walls::ServoSettings) + sizeof(FireSettings),
              "SimulationConfig has hidden padding");

}  // namespace granlab::engine
