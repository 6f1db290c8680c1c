// Fuzz target `packing`: a benchmark packing file.

#include "core/error.hpp"
#include "io/packing.hpp"
#include "targets.hpp"

namespace granlab::fuzz {

int fuzz_packing(const std::uint8_t* data, std::size_t size) {
  const std::string path = scratch_file("packing.txt", data, size);
  try {
    (void)io::read_packing(path);
  } catch (const Error&) {
  }
  return 0;
}

}  // namespace granlab::fuzz
