// Fuzz target `config`: the TOML config of one test.

#include <cstdio>
#include <cstdlib>
#include <string>

#include "core/error.hpp"
#include "lab/lab_config.hpp"
#include "targets.hpp"

namespace granlab::fuzz {

int fuzz_config(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::string resolved;
  try {
    resolved = lab::read_lab_config_text(text, "fuzz.toml").resolved.to_toml("");
  } catch (const Error&) {
    return 0;  // refused: fine
  }
  // What a run folder keeps (config.toml) must read back as the same config.
  std::string again;
  try {
    again = lab::read_lab_config_text(resolved, "fuzz.resolved.toml").resolved.to_toml("");
  } catch (const Error& e) {
    std::fprintf(stderr, "fuzz_config: the resolved config does not read back: %s\n%s\n", e.what(),
                 resolved.c_str());
    std::abort();
  }
  if (again != resolved) {
    std::fprintf(stderr, "fuzz_config: the resolved config reads back differently:\n%s\n---\n%s\n",
                 resolved.c_str(), again.c_str());
    std::abort();
  }
  return 0;
}

}  // namespace granlab::fuzz
