// fuzz_seeds DIR: writes the seeds made at run time — a real small checkpoint — into
// DIR/checkpoint/ and (its payload) DIR/checkpoint_payload/, for scripts/fuzz.sh.

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "targets.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: fuzz_seeds DIR\n");
    return 2;
  }
  namespace fs = std::filesystem;
  const fs::path dir = argv[1];
  const auto put = [&](const char* target, const char* name, const std::string& bytes) {
    fs::create_directories(dir / target);
    std::ofstream(dir / target / name, std::ios::binary) << bytes;
  };
  put("checkpoint", "seed.state", granlab::fuzz::seed_checkpoint());
  put("checkpoint_payload", "seed.payload", granlab::fuzz::seed_checkpoint_payload());
  return 0;
}
