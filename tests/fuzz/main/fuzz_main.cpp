// libFuzzer's entry for one target (GRANLAB_FUZZ_ENTRY, set per executable by CMakeLists.txt).

#include <cstddef>
#include <cstdint>

#include "targets.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return granlab::fuzz::GRANLAB_FUZZ_ENTRY(data, size);
}
