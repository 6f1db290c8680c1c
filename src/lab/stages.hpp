#pragma once
// The stages of a virtual-laboratory test (docs/lab.md, "Stages and their end criteria"), in order:
//   prepare_ucm → vertical_stage → assign_test_model → isotropic_stage → shear_stage
// Each ends on a stated criterion and appends its StageReport to the session. Each keeps its
// loop state in the session's cursor (stage_cursor.hpp) and passes checkpoint points
// (LabSession::checkpoint_point); when the cursor was restored from a checkpoint taken in a
// stage, that stage continues from it (and the stages before it are skipped by the caller).

#include <cstdint>
#include <string>

#include "lab/lab_session.hpp"
#include "lab/preparation.hpp"

namespace granlab::lab {

// Equilibrium: the unbalanced-force ratio (equilibrium_ratio: relative to the mean contact
// force, or to the force scale σ d̄² of the stage's stress_scale when the contacts carry less)
// below `ratio`, the particles' motion per step
// (motion_per_step) below `motion` (an assembly with few or no contacts has no forces to
// unbalance, but is at rest only when nothing moves) and, when stress_tolerance > 0, every
// servo-controlled wall within stress_tolerance of its target; checked every check_every
// steps; at most max_steps. The steps are counted in the cursor's equilibrium_steps (reset by
// LabSession::enter_stage; a restored cursor continues its count).
struct EquilibriumCriteria {
  double ratio = 1e-2;
  double stress_scale = 0.0;  // [Pa], > 0
  double motion = 1e-6;
  double stress_tolerance = 0.0;
  std::int64_t max_steps = 200000;
  std::int64_t check_every = 100;
};
StageReport equilibrate(LabSession& s, const std::string& stage, const EquilibriumCriteria& c);

// Multi-layer under-compaction (docs/lab.md, "Under-compaction layers"): layer after layer
// generated loose above the assembly, the whole assembly compressed by the top wall to the
// layer's target void ratio, then brought to equilibrium. Creates the simulation (β = 0,
// preparation friction). Reads its settings from `in` only (preparation.hpp).
void prepare_ucm(LabSession& s, const PreparationInputs& in);

// Move the top wall until the vertical stress is preparation.vertical_stress (docs/lab.md,
// "Vertical stage, alternation and isotropic compression"). Reads its settings from `in` only.
void vertical_stage(LabSession& s, const PreparationInputs& in);

// "Alternation" (docs/lab.md, "Vertical stage, alternation and isotropic compression"): β and μ
// of the test assigned to every contact.
void assign_test_model(LabSession& s);

// All six walls servo-controlled to σ3 and the assembly brought to equilibrium (docs/lab.md,
// "Vertical stage, alternation and isotropic compression").
void isotropic_stage(LabSession& s);

// CTC or PSC to shear.final_strain (docs/lab.md, "Shearing"). Sets the session's ShearReference
// and restarts the energy ledger at the start of shearing.
void shear_stage(LabSession& s);

}  // namespace granlab::lab
