#pragma once
// Test support: run the built `granlab` binary in a scratch folder and capture its output.

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>

namespace granlab::testing {

struct CommandResult {
  int status = -1;  // exit status
  std::string out, err;
};

// A fresh, empty scratch folder under the system temp dir.
inline std::filesystem::path scratch_dir(const std::string& name) {
  auto d = std::filesystem::temp_directory_path() / ("granlab_test_" + name);
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

inline void write_file(const std::filesystem::path& p, const std::string& text) {
  std::ofstream(p) << text;
}

inline std::string read_file(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Runs the shell command `command` with stdout and stderr captured to files in `dir`.
inline CommandResult run_command(const std::string& command, const std::filesystem::path& dir) {
  const std::string cmd = command + " > " + (dir / "stdout.txt").string() + " 2> " +
                          (dir / "stderr.txt").string();
  const int rc = std::system(cmd.c_str());
  return CommandResult{WIFEXITED(rc) ? WEXITSTATUS(rc) : -1, read_file(dir / "stdout.txt"),
                       read_file(dir / "stderr.txt")};
}

// Runs `granlab ARGS` with stdout and stderr captured to files in `dir`.
inline CommandResult run_granlab(const std::string& args, const std::filesystem::path& dir) {
  return run_command(std::string(GRANLAB_BINARY) + " " + args, dir);
}

}  // namespace granlab::testing
