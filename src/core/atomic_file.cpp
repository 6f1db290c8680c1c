#include "core/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

#include "core/error.hpp"

namespace granlab {

namespace {
[[noreturn]] void fail(const std::string& path, const std::string& what, int err,
                       const std::string& tmp) {
  ::unlink(tmp.c_str());
  throw io_error(path + ": " + what + ": " + std::strerror(err));
}

std::string folder_of(const std::string& path) {
  const auto slash = path.find_last_of('/');
  if (slash == std::string::npos) return ".";
  return slash == 0 ? "/" : path.substr(0, slash);
}
}  // namespace

void write_file_atomic(const std::string& path, std::string_view bytes) {
  const std::string tmp = path + ".tmp";
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) fail(path, "cannot create '" + tmp + "'", errno, tmp);
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      const int err = errno;
      ::close(fd);
      fail(path, "writing '" + tmp + "' failed", err, tmp);
    }
    done += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0) {
    const int err = errno;
    ::close(fd);
    fail(path, "flushing '" + tmp + "' to the disk failed", err, tmp);
  }
  if (::close(fd) != 0) fail(path, "closing '" + tmp + "' failed", errno, tmp);
  if (std::rename(tmp.c_str(), path.c_str()) != 0)
    fail(path, "cannot rename '" + tmp + "' onto it", errno, tmp);
  // The rename itself is durable once the folder is flushed (best effort: some file systems
  // refuse fsync on a folder).
  const int dir = ::open(folder_of(path).c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dir >= 0) {
    ::fsync(dir);
    ::close(dir);
  }
}

}  // namespace granlab
