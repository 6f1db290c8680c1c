#pragma once
// Built-in loading paths of the contact probe: the four simplified responses of the paper's
// Fig. 7 (normal, tangential, rolling, twisting), each loaded, unloaded and reversed.

#include <string>
#include <vector>

#include "probe/contact_probe.hpp"

namespace granlab::probe {

struct NamedPath {
  std::string name;                   // "normal", "tangential", "rolling", "twisting"
  std::vector<FrameIncrement> steps;  // frame-mode increments
};

// The paths are scaled to the setup: a preload overlap of 0.5 % of r_i, then each direction is
// driven to twice its elastic limit, reversed to twice the opposite limit and back to zero.
std::vector<NamedPath> fig7_paths(const ProbeSetup& setup, int steps_per_leg = 200);

}  // namespace granlab::probe
