#include "cli/app.hpp"
#include "core/memory_policy.hpp"

int main(int argc, char** argv) {
  granlab::keep_freed_memory();  // before any allocation of the run (core/memory_policy.hpp)
  return granlab::cli::run_app(argc, argv);
}
