#pragma once
// Writing a whole text file so that a crash never leaves a torn one.

#include <string>

namespace granlab::io {

// Write `text` to `path` atomically: write path + ".tmp", then rename it onto `path`, so that
// a crash leaves either the old file or the complete new one, never a torn one. The bytes are
// written as they are (binary mode). Errors throw granlab::Error naming the path; the .tmp
// file is removed on failure.
void write_text_file_atomic(const std::string& path, const std::string& text);

}  // namespace granlab::io
