#pragma once
// The lab's saved states (prepared.state, isotropic.state): an engine checkpoint whose label
// (engine::Simulation::save) says which stage it ended and every input it was made from, as
// "key = value" lines. A run started from one (--from) is checked against it: what the state
// already fixed must agree with the config, what can be applied is applied.

#include <string>
#include <vector>

#include "engine/simulation.hpp"
#include "lab/lab_config.hpp"

namespace granlab::runs {

// The label of a state saved after `stage` ("prepared": the preparation's inputs,
// lab::preparation_text; "isotropic": those, then the isotropic.* and model.* keys of the
// resolved config).
std::string state_label(const std::string& stage, const lab::LabConfig& cfg);

// Save the engine state with its label (one atomic write).
void save_lab_state(const engine::Simulation& sim, const std::string& file, const std::string& stage,
                    const lab::LabConfig& cfg);

// The stage a saved state ended ("prepared" or "isotropic"), from the state file itself.
// Throws granlab::Error naming the file when it is not a complete, valid lab state.
std::string saved_state_stage(const std::string& state_file);

// What a restart from `state_file` with `cfg` does. Every input the state was made from must
// equal the config's, except the model of an isotropic state: a different model is applied
// (assigned to every contact before the shear, as the paper's alternation step does). Throws
// granlab::Error naming the first key that disagrees, with the state's and the config's values.
struct Restart {
  std::string stage;                   // "prepared" or "isotropic"
  std::vector<std::string> applied;    // "model.beta: 0.3 -> 0" for each model key applied
};
Restart check_restart(const std::string& state_file, const lab::LabConfig& cfg);

}  // namespace granlab::runs
