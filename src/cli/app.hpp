#pragma once
// The granlab command line: one subcommand per file (cmd_*.cpp), registered in app.cpp.

#include "core/error.hpp"

namespace granlab::cli {

// Exit statuses (docs/cli.md, "Exit status").
inline constexpr int kExitOk = 0;
inline constexpr int kExitRunsFailed = 1;  // a campaign finished, some of its runs failed
inline constexpr int kExitInput = 2;       // bad config, state, packing, path or flag
inline constexpr int kExitInternal = 3;    // a bug: please report it
inline constexpr int kExitPhysics = 4;     // the run became unstable or blew up
inline constexpr int kExitIo = 5;          // a file could not be read or written; out of memory
// Interrupted: 128 + the signal (130 for SIGINT, 143 for SIGTERM).

int exit_status(ErrorKind kind);

int run_app(int argc, char** argv);

}  // namespace granlab::cli
