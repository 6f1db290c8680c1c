#pragma once
// Test support: a lab run's output files compared byte for byte (summary.json less its wall
// clock), and the built binary started in the background and killed.

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace granlab::testing {

inline std::string file_bytes(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// `text` with every `from` replaced by `to`.
inline std::string replaced(std::string text, const std::string& from, const std::string& to) {
  if (from.empty()) return text;
  for (auto at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size()))
    text.replace(at, from.size(), to);
  return text;
}

// summary.json without its wall-clock lines ("wall_clock_s" of the run and of each stage).
inline std::string summary_less_wall_clock(const std::string& text) {
  std::istringstream in(text);
  std::string out, line;
  while (std::getline(in, line))
    if (line.find("\"wall_clock_s\"") == std::string::npos) out += line + "\n";
  return out;
}

// The names of the files that differ between two run folders (every result file, the saved
// states and the snapshots; summary.json less wall clock); empty when they are the same. With
// `a_path`, `b_path`: that path in a's files is read as b's (runs whose inputs lie in other
// folders, e.g. two campaigns).
inline std::vector<std::string> differing_outputs(const std::filesystem::path& a,
                                                  const std::filesystem::path& b,
                                                  const std::string& a_path = {},
                                                  const std::string& b_path = {}) {
  namespace fs = std::filesystem;
  std::vector<std::string> names = {"history.csv",   "fabric.csv",      "psd.csv",
                                    "warnings.txt",  "snapshots.pvd",   "prepared.state",
                                    "isotropic.state", "config.resolved.toml"};
  if (fs::is_directory(a / "snapshots"))
    for (const auto& e : fs::directory_iterator(a / "snapshots"))
      names.push_back("snapshots/" + e.path().filename().string());
  std::sort(names.begin() + 8, names.end());
  std::vector<std::string> out;
  for (const auto& n : names)
    if (fs::exists(a / n) != fs::exists(b / n) ||
        replaced(file_bytes(a / n), a_path, b_path) != file_bytes(b / n))
      out.push_back(n);
  if (summary_less_wall_clock(replaced(file_bytes(a / "summary.json"), a_path, b_path)) !=
          summary_less_wall_clock(file_bytes(b / "summary.json")) ||
      !fs::exists(a / "summary.json"))
    out.push_back("summary.json");
  return out;
}

// `granlab ARGS...` started in the background, its output to files in `dir`.
inline pid_t start_granlab(const std::vector<std::string>& args, const std::filesystem::path& dir) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    const std::string out = (dir / "bg_stdout.txt").string(), err = (dir / "bg_stderr.txt").string();
    if (!std::freopen(out.c_str(), "w", stdout) || !std::freopen(err.c_str(), "w", stderr)) _exit(127);
    std::vector<char*> argv;
    std::string bin = GRANLAB_BINARY;
    argv.push_back(bin.data());
    std::vector<std::string> copy = args;
    for (auto& a : copy) argv.push_back(a.data());
    argv.push_back(nullptr);
    ::execv(bin.c_str(), argv.data());
    _exit(127);
  }
  return pid;
}

// Signal `pid` and wait for it; its exit status (128 + signal when killed by it).
inline int signal_and_wait(pid_t pid, int signal) {
  ::kill(pid, signal);
  int st = 0;
  ::waitpid(pid, &st, 0);
  return WIFEXITED(st) ? WEXITSTATUS(st) : WIFSIGNALED(st) ? 128 + WTERMSIG(st) : -1;
}

}  // namespace granlab::testing
