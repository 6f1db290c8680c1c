#include "io/text_file.hpp"

#include "core/atomic_file.hpp"

namespace granlab::io {

void write_text_file_atomic(const std::string& path, const std::string& text) {
  write_file_atomic(path, text);
}

}  // namespace granlab::io
