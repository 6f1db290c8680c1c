#pragma once
// Writing a whole text file so that a crash never leaves a torn one.

#include <string>

namespace granlab::io {

// Write `text` to `path` atomically and durably (core/atomic_file.hpp: path + ".tmp", fsync,
// rename), so that a crash leaves either the old file or the complete new one, never a torn
// one. The bytes are written as they are. Errors throw granlab::Error naming the path and the
// cause; the .tmp file is removed on failure.
void write_text_file_atomic(const std::string& path, const std::string& text);

}  // namespace granlab::io
