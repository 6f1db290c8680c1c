#pragma once
// Interruption by SIGINT or SIGTERM: the command line installs a handler that records the
// signal (cli/app.cpp); the loops that run for long poll it between chunks of steps and stop
// with an Error of kind `interrupted`, so that every file written so far stays complete.

#include <csignal>
#include <string>

#include "core/error.hpp"

namespace granlab {

inline volatile std::sig_atomic_t g_interrupt_signal = 0;  // 0, or the signal received

inline int interrupt_signal() { return g_interrupt_signal; }

// Throws Error(kind interrupted) naming the signal and `where`, if a signal was received.
inline void throw_if_interrupted(const std::string& where) {
  const int s = g_interrupt_signal;
  if (s == 0) return;
  throw Error(std::string("interrupted by ") + (s == SIGINT ? "SIGINT" : s == SIGTERM ? "SIGTERM" : "a signal") +
                  " " + where,
              ErrorKind::interrupted);
}

}  // namespace granlab
