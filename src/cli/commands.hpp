#pragma once
// Registration of the subcommands. Each add_*_command adds one subcommand whose callback does
// the work and sets `status` to the process exit code; errors are thrown as granlab::Error.

#include <CLI/CLI.hpp>

namespace granlab::cli {

void add_contact_command(CLI::App& app, int& status);  // cmd_contact.cpp
void add_theory_command(CLI::App& app, int& status);   // cmd_theory.cpp
void add_bench_command(CLI::App& app, int& status);    // cmd_bench.cpp
void add_figure_command(CLI::App& app, int& status);   // cmd_figure.cpp

void add_run_command(CLI::App& app, int& status);     // cmd_run.cpp
void add_config_command(CLI::App& app, int& status);  // cmd_run.cpp
void add_campaign_command(CLI::App& app, int& status);  // cmd_campaign.cpp

}  // namespace granlab::cli
