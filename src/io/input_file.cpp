#include "io/input_file.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <system_error>

#include "core/error.hpp"

namespace granlab::io {

namespace fs = std::filesystem;

std::string read_input_file(const std::string& path, const std::string& what,
                            std::uintmax_t max_bytes) {
  if (path.empty()) throw Error(fmt::format("no {} file given", what));
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (!fs::exists(st)) throw Error(fmt::format("{}: no such {} file", path, what));
  if (fs::is_directory(st))
    throw Error(fmt::format("{}: is a folder, not a {} file", path, what));
  if (!fs::is_regular_file(st))
    throw Error(fmt::format("{}: is not a regular file (a FIFO, socket or device); a {} must be "
                            "a regular file",
                            path, what));
  const std::uintmax_t size = fs::file_size(path, ec);
  if (ec) throw io_error(fmt::format("{}: cannot read the size of the {} file: {}", path, what, ec.message()));
  if (size > max_bytes)
    throw Error(fmt::format("{}: {} bytes, more than the {} bytes a {} file may have", path, size,
                            max_bytes, what));
  std::ifstream in(path, std::ios::binary);
  if (!in) throw io_error(fmt::format("{}: cannot open the {} file for reading", path, what));
  std::stringstream buf;
  buf << in.rdbuf();
  if (in.bad()) throw io_error(fmt::format("{}: reading the {} file failed", path, what));
  return buf.str();
}

}  // namespace granlab::io
