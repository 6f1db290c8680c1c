#pragma once
// Fig. 7: the four simplified responses of one contact along the built-in loading paths.

#include <string>

#include "probe/contact_probe.hpp"

namespace granlab::cli {

// Writes fig07_<direction>_path.csv, fig07_<direction>.csv and fig07_contact_responses.png.
void write_fig7(const std::string& dir, const probe::ProbeSetup& setup);

}  // namespace granlab::cli
