// Fuzz target `probe_path`: a loading-path CSV of the contact probe (`granlab contact`), read
// as either kind of path (the header decides which one accepts it).

#include "core/error.hpp"
#include "probe/contact_probe.hpp"
#include "targets.hpp"

namespace granlab::fuzz {

int fuzz_probe_path(const std::uint8_t* data, std::size_t size) {
  const std::string path = scratch_file("path.csv", data, size);
  try {
    (void)probe::read_frame_path(path);
  } catch (const Error&) {
  }
  try {
    (void)probe::read_kinematic_path(path);
  } catch (const Error&) {
  }
  return 0;
}

}  // namespace granlab::fuzz
