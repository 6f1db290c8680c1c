#include "runs/worker_pool.hpp"

#include <cstring>
#include <fcntl.h>
#include <fmt/format.h>
#include <spawn.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>
#if defined(__linux__)
#include <sys/prctl.h>
#endif

#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <string_view>

#include "core/error.hpp"

extern char** environ;

namespace granlab::runs {

namespace {
constexpr char kParentVariable[] = "GRANLAB_CAMPAIGN_PID";
}  // namespace

pid_t spawn_worker(const std::string& binary, const std::vector<std::string>& args,
                   const std::string& log, bool append) {
  std::vector<std::string> argv{binary};
  argv.insert(argv.end(), args.begin(), args.end());
  std::vector<char*> cargv;
  for (auto& a : argv) cargv.push_back(a.data());
  cargv.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, log.c_str(),
                                   O_WRONLY | O_CREAT | (append ? O_APPEND : O_TRUNC), 0644);
  posix_spawn_file_actions_adddup2(&fa, 1, 2);
  posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
  // This process's environment, and its pid for die_with_campaign_parent.
  std::vector<std::string> env{fmt::format("{}={}", kParentVariable, ::getpid())};
  for (char** e = environ; *e; ++e)
    if (!std::string_view(*e).starts_with(std::string(kParentVariable) + "=")) env.emplace_back(*e);
  std::vector<char*> cenv;
  for (auto& e : env) cenv.push_back(e.data());
  cenv.push_back(nullptr);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, binary.c_str(), &fa, nullptr, cargv.data(), cenv.data());
  posix_spawn_file_actions_destroy(&fa);
  if (rc != 0)
    throw Error(fmt::format("campaign: cannot start the worker {}: {}", binary, std::strerror(rc)));
  return pid;
}

std::optional<WorkerExit> poll_worker(pid_t pid) {
  int st = 0;
  const pid_t w = waitpid(pid, &st, WNOHANG);
  if (w == 0) return std::nullopt;
  WorkerExit e;
  if (w != pid) {
    e.lost = true;
  } else if (WIFSIGNALED(st)) {
    e.signaled = true;
    e.signal = WTERMSIG(st);
  } else {
    e.status = WEXITSTATUS(st);
  }
  return e;
}

void signal_worker(pid_t pid) { ::kill(pid, SIGTERM); }

void wait_worker(pid_t pid) {
  int st = 0;
  while (::waitpid(pid, &st, 0) < 0 && errno == EINTR) {
  }
}

void die_with_campaign_parent() {
  const char* parent = std::getenv(kParentVariable);
  if (!parent) return;
#if defined(__linux__)
  ::prctl(PR_SET_PDEATHSIG, SIGTERM);
  if (std::to_string(::getppid()) != parent) std::raise(SIGTERM);  // it died before the prctl
#endif
}

FolderLock& FolderLock::operator=(FolderLock&& o) noexcept {
  if (this != &o) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = o.fd_;
    o.fd_ = -1;
  }
  return *this;
}

FolderLock::~FolderLock() {
  if (fd_ >= 0) ::close(fd_);
}

FolderLock lock_campaign_folder(const std::string& folder) {
  const std::string path = folder + "/campaign.lock";
  const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0)
    throw io_error(fmt::format("{}: cannot create the lock file: {}", path, std::strerror(errno)));
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    char buf[32] = {};
    const ssize_t n = ::pread(fd, buf, sizeof buf - 1, 0);
    ::close(fd);
    const std::string holder = n > 0 ? std::string(buf, static_cast<std::size_t>(n)) : "?";
    throw Error(fmt::format("campaign folder {} is in use by another granlab campaign (pid {}); "
                            "wait for it to end or stop it first",
                            folder, holder.substr(0, holder.find('\n'))));
  }
  const std::string me = fmt::format("{}\n", ::getpid());
  if (::ftruncate(fd, 0) != 0 || ::pwrite(fd, me.data(), me.size(), 0) < 0) {
    // the lock holds without the pid; the message of a second runner then shows "?"
  }
  return FolderLock(fd);
}

}  // namespace granlab::runs
