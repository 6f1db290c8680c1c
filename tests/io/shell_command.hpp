#pragma once
// Test support for tests/io: run a shell command with its output captured, and find out
// whether /usr/bin/python3 has the modules a test needs.

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "support/run_granlab.hpp"

namespace granlab::testing {

// Runs `cmd` with stdout and stderr captured to files in `dir`.
inline CommandResult run_command(const std::string& cmd, const std::filesystem::path& dir) {
  const std::string full =
      cmd + " > " + (dir / "cmd_stdout.txt").string() + " 2> " + (dir / "cmd_stderr.txt").string();
  const int rc = std::system(full.c_str());
  return CommandResult{WIFEXITED(rc) ? WEXITSTATUS(rc) : -1, read_file(dir / "cmd_stdout.txt"),
                       read_file(dir / "cmd_stderr.txt")};
}

// True if /usr/bin/python3 exists and can import `modules` (e.g. "matplotlib, numpy").
inline bool python_has(const std::string& modules) {
  if (!std::filesystem::exists("/usr/bin/python3")) return false;
  const std::string cmd = "/usr/bin/python3 -c 'import " + modules + "' > /dev/null 2>&1";
  return std::system(cmd.c_str()) == 0;
}

}  // namespace granlab::testing
