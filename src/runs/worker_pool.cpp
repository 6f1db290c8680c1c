#include "runs/worker_pool.hpp"

#include <cstring>
#include <fcntl.h>
#include <fmt/format.h>
#include <spawn.h>
#include <sys/wait.h>

#include "core/error.hpp"

extern char** environ;

namespace granlab::runs {

pid_t spawn_worker(const std::string& binary, const std::vector<std::string>& args,
                   const std::string& log) {
  std::vector<std::string> argv{binary};
  argv.insert(argv.end(), args.begin(), args.end());
  std::vector<char*> cargv;
  for (auto& a : argv) cargv.push_back(a.data());
  cargv.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&fa, 1, 2);
  posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, binary.c_str(), &fa, nullptr, cargv.data(), environ);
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

}  // namespace granlab::runs
