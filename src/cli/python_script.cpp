#include "cli/python_script.hpp"

#include <cstdlib>
#include <filesystem>
#include <fmt/format.h>
#include <sys/wait.h>

#include "core/error.hpp"

namespace granlab::cli {

namespace {
std::string quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += (c == '\'') ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}
}  // namespace

std::string python_dir() {
  if (const char* env = std::getenv("GRANLAB_PYTHON_DIR"); env && *env) return env;
  return GRANLAB_PYTHON_DIR;
}

void run_python_script(const std::string& script, const std::vector<std::string>& args) {
  const std::string interpreter = "/usr/bin/python3";
  const std::string path = (std::filesystem::path(python_dir()) / script).string();
  if (!std::filesystem::exists(interpreter))
    throw Error(fmt::format("cannot draw figures: {} is missing (install python3-matplotlib)",
                            interpreter));
  if (!std::filesystem::exists(path))
    throw Error(fmt::format("cannot draw figures: script {} not found (set GRANLAB_PYTHON_DIR)",
                            path));
  std::string cmd = quote(interpreter) + " " + quote(path);
  for (const auto& a : args) cmd.append(" ").append(quote(a));  // (GCC 12 -Wrestrict: no "s" + str)
  const int rc = std::system(cmd.c_str());
  if (rc != 0) {
    const int status = WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
    throw Error(fmt::format("figure script {} failed (exit status {}); is python3-matplotlib "
                            "installed?",
                            script, status));
  }
}

}  // namespace granlab::cli
