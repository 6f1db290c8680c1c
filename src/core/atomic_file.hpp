#pragma once
// Writing a whole file so that a crash never leaves a torn one.

#include <string>
#include <string_view>

namespace granlab {

// Write `bytes` to `path` atomically and durably: write path + ".tmp", flush it to the disk
// (fsync), rename it onto `path` and flush the folder, so that a crash or a kill leaves either
// the old file or the complete new one, never a torn one. Errors throw granlab::Error naming
// the path and the cause; the .tmp file is removed on failure.
void write_file_atomic(const std::string& path, std::string_view bytes);

}  // namespace granlab
