#pragma once
// Test support for tests/io: run_command (support/run_granlab.hpp), and whether
// /usr/bin/python3 has the modules a test needs.

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "support/run_granlab.hpp"

namespace granlab::testing {

// True if /usr/bin/python3 exists and can import `modules` (e.g. "matplotlib, numpy").
inline bool python_has(const std::string& modules) {
  if (!std::filesystem::exists("/usr/bin/python3")) return false;
  const std::string cmd = "/usr/bin/python3 -c 'import " + modules + "' > /dev/null 2>&1";
  return std::system(cmd.c_str()) == 0;
}

}  // namespace granlab::testing
