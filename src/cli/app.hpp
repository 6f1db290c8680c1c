#pragma once
// The granlab command line: one subcommand per file (cmd_*.cpp), registered in app.cpp.

namespace granlab::cli {

int run_app(int argc, char** argv);

}  // namespace granlab::cli
