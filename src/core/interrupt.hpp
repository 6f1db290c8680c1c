#pragma once
// Interruption by SIGINT or SIGTERM: the commands whose long loops poll for it (`run`,
// `campaign`) install a handler that records the signal; the loops poll it between chunks of
// steps and stop with an Error of kind `interrupted`, so that every file written so far stays
// complete. The same signal again a second or more later acts at once (its default action):
// Ctrl-C twice quits.

#include <csignal>
#include <ctime>
#include <string>

#include "core/error.hpp"

namespace granlab {

inline volatile std::sig_atomic_t g_interrupt_signal = 0;  // 0, or the signal received

inline int interrupt_signal() { return g_interrupt_signal; }

inline volatile std::sig_atomic_t g_interrupt_second = 0;  // monotonic second of the first signal

// The same signal again at least a second later (Ctrl-C twice) acts at once; a copy that comes
// with the first (a tool that signals the process and then its group) is the same request.
extern "C" inline void granlab_on_interrupt(int signal) {
  timespec now{};
  clock_gettime(CLOCK_MONOTONIC, &now);  // async-signal-safe
  if (g_interrupt_signal == signal && now.tv_sec - g_interrupt_second >= 1) {
    std::signal(signal, SIG_DFL);
    std::raise(signal);
    return;
  }
  if (g_interrupt_signal == 0) g_interrupt_second = static_cast<std::sig_atomic_t>(now.tv_sec);
  g_interrupt_signal = signal;
}

// SIGINT and SIGTERM recorded from now on (for a process whose loops poll them).
inline void install_interrupt_handlers() {
  std::signal(SIGINT, granlab_on_interrupt);
  std::signal(SIGTERM, granlab_on_interrupt);
}

// The Error (kind interrupted) naming the signal received and `where`. A loop polls
// interrupt_signal() and builds this only once it is set:
//   if (interrupt_signal() != 0) throw interrupted_error(fmt::format("at step {}", n));
inline Error interrupted_error(const std::string& where) {
  const int s = g_interrupt_signal;
  return Error(std::string("interrupted by ") +
                   (s == SIGINT ? "SIGINT" : s == SIGTERM ? "SIGTERM" : "a signal") + " " + where,
               ErrorKind::interrupted);
}

}  // namespace granlab
