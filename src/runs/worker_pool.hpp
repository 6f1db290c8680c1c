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
// (created, and truncated unless `append`). Throws granlab::Error naming the binary if it
// cannot start.
pid_t spawn_worker(const std::string& binary, const std::vector<std::string>& args,
                   const std::string& log, bool append = false);

// Whether the worker `pid` has ended (nothing while it runs); does not block.
std::optional<WorkerExit> poll_worker(pid_t pid);

// Ask the worker `pid` to stop (SIGTERM: it stops at its next chunk of steps), and wait until
// it has ended.
void signal_worker(pid_t pid);
void wait_worker(pid_t pid);

// In a worker (started by spawn_worker, which passes its own pid in GRANLAB_CAMPAIGN_PID): die
// with the campaign process. On Linux the kernel sends SIGTERM when the parent dies (also by
// kill -9), so no orphan goes on writing into a folder a rerun may clear. No-op elsewhere or
// when not a worker.
void die_with_campaign_parent();

// An exclusive lock on a campaign folder (flock of <folder>/campaign.lock), held while the
// object lives and released by the kernel when the process ends, however it ends.
class FolderLock {
 public:
  FolderLock() = default;
  explicit FolderLock(int fd) : fd_(fd) {}
  FolderLock(FolderLock&& o) noexcept : fd_(o.fd_) { o.fd_ = -1; }
  FolderLock& operator=(FolderLock&& o) noexcept;
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;
  ~FolderLock();

 private:
  int fd_ = -1;
};
// Takes the lock or throws granlab::Error naming the folder and the pid that holds it.
FolderLock lock_campaign_folder(const std::string& folder);

}  // namespace granlab::runs
