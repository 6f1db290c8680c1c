#pragma once
// Running the figure scripts of python/ under /usr/bin/python3 (Debian's matplotlib).

#include <string>
#include <vector>

namespace granlab::cli {

// The folder holding the figure scripts: $GRANLAB_PYTHON_DIR, else the source tree's python/.
std::string python_dir();

// Run python/<script> with the arguments; throws granlab::Error when the interpreter or
// matplotlib is missing or the script fails.
void run_python_script(const std::string& script, const std::vector<std::string>& args);

}  // namespace granlab::cli
