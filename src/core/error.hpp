#pragma once
// granlab::Error: a user-facing error (bad input, unreadable file, unstable run). Its message
// is one line that names the key, file or line at fault, the value and what is allowed.

#include <stdexcept>
#include <string>

namespace granlab {

class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace granlab
