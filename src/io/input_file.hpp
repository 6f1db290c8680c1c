#pragma once
// Reading an input file whole (a config, a campaign, a packing, a probe path), after checking
// that it is one: a regular file (not a folder, FIFO or device, which would run the defaults or
// hang), readable, and of bounded size.

#include <cstdint>
#include <string>

namespace granlab::io {

// The bytes of `path`; `what` names the kind of file in the messages ("config", "packing", ...).
// Throws granlab::Error naming the path, what it is instead and what is allowed.
std::string read_input_file(const std::string& path, const std::string& what,
                            std::uintmax_t max_bytes = 64u << 20);

}  // namespace granlab::io
