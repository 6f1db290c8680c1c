#pragma once
// granlab::Error: a user-facing error (bad input, unreadable file, unstable run). Its message
// is one line that names the key, file or line at fault, the value and what is allowed. Its
// kind decides the exit status of the command (docs/cli.md, "Exit status").

#include <stdexcept>
#include <string>

namespace granlab {

enum class ErrorKind {
  input,        // a config, state, packing, path or flag that cannot be used (exit 2)
  physics,      // a run that became unstable or blew up (exit 4)
  io,           // a file or folder that could not be read or written (exit 5)
  interrupted,  // stopped by SIGINT or SIGTERM (exit 130 or 143)
};

class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message, ErrorKind kind = ErrorKind::input)
      : std::runtime_error(message), kind_(kind) {}
  ErrorKind kind() const { return kind_; }

 private:
  ErrorKind kind_;
};

// A run that became unstable or blew up.
inline Error physics_error(const std::string& message) { return Error(message, ErrorKind::physics); }
// A file or folder that could not be read or written.
inline Error io_error(const std::string& message) { return Error(message, ErrorKind::io); }

}  // namespace granlab
