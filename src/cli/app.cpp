#include "cli/app.hpp"

#include <CLI/CLI.hpp>
#include <csignal>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <string>

#include "cli/commands.hpp"
#include "core/error.hpp"
#include "core/interrupt.hpp"
#include "runs/worker_pool.hpp"

namespace granlab::cli {

namespace {

// "filesystem error: cannot create directories: Permission denied [/x]" → the cause only.
std::string filesystem_cause(const std::filesystem::filesystem_error& e) {
  std::string what = e.what();
  const std::string prefix = "filesystem error: ";
  if (what.starts_with(prefix)) what = what.substr(prefix.size());
  const auto bracket = what.find(" [");
  if (bracket != std::string::npos) what = what.substr(0, bracket);
  return what;
}

}  // namespace

int exit_status(ErrorKind kind) {
  switch (kind) {
    case ErrorKind::input: return kExitInput;
    case ErrorKind::physics: return kExitPhysics;
    case ErrorKind::io: return kExitIo;
    case ErrorKind::interrupted: return 128 + (interrupt_signal() != 0 ? interrupt_signal() : SIGINT);
  }
  return kExitInternal;
}

int run_app(int argc, char** argv) {
  CLI::App app{"granlab — a DEM virtual soil laboratory (Jiang, Shen & Wang 2015 contact model)"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "granlab 0.1.0");
  int status = 0;
  add_contact_command(app, status);
  add_run_command(app, status);
  add_config_command(app, status);
  add_campaign_command(app, status);
  add_theory_command(app, status);
  add_bench_command(app, status);
  add_figure_command(app, status);
  runs::die_with_campaign_parent();  // a campaign's worker ends with its campaign
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);  // prints CLI11's message (or the help: code 0)
    return code == 0 ? 0 : kExitInput;
  } catch (const granlab::Error& e) {
    if (e.kind() == ErrorKind::interrupted)
      std::fprintf(stderr, "granlab: %s; the files written so far are complete\n", e.what());
    else
      std::fprintf(stderr, "granlab: error: %s\n", e.what());
    return exit_status(e.kind());
  } catch (const std::filesystem::filesystem_error& e) {
    std::fprintf(stderr, "granlab: error: %s: %s\n",
                 e.path1().empty() ? "(file system)" : e.path1().c_str(), filesystem_cause(e).c_str());
    return kExitIo;
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "granlab: error: out of memory (the run is too large for this machine)\n");
    return kExitIo;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "granlab: internal error: %s\n", e.what());
    return kExitInternal;
  }
  return status;
}

}  // namespace granlab::cli
