#pragma once
// Worker processes (of a campaign): a child process of a binary, its stdout and stderr into a
// log file and its stdin from /dev/null, started with posix_spawn and polled without blocking.

#include <optional>
#include <string>
#include <sys/types.h>
#include <vector>

namespace granlab::runs {

// How a worker process ended.
struct WorkerExit {
  bool lost = false;      // waitpid failed: no such child (any more)
  bool signaled = false;  // killed by `signal`
  int signal = 0;
  int status = 0;         // the exit status (when neither lost nor signaled)
  bool ok() const { return !lost && !signaled && status == 0; }
};

// Start `binary args...` with the environment of this process, stdout and stderr to `log`
// (created or truncated). Throws granlab::Error naming the binary if it cannot start.
pid_t spawn_worker(const std::string& binary, const std::vector<std::string>& args,
                   const std::string& log);

// Whether the worker `pid` has ended (nothing while it runs); does not block.
std::optional<WorkerExit> poll_worker(pid_t pid);

}  // namespace granlab::runs
