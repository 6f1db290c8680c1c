#include "cli/app.hpp"

#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>

#include "cli/commands.hpp"
#include "core/error.hpp"

namespace granlab::cli {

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
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const granlab::Error& e) {
    std::fprintf(stderr, "granlab: error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "granlab: internal error: %s\n", e.what());
    return 3;
  }
  return status;
}

}  // namespace granlab::cli
