// `granlab contact CASE.toml` — the single-contact probe (paper Fig. 7), CSV on stdout.
// `granlab contact --figure DIR [CASE.toml]` — the built-in Fig. 7 loading paths, as CSV and PNG.

#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <iostream>

#include "cli/commands.hpp"
#include "cli/contact_figure.hpp"
#include "cli/python_script.hpp"
#include "core/error.hpp"
#include "probe/builtin_paths.hpp"
#include "probe/contact_probe.hpp"

namespace granlab::cli {

namespace {

void write_path_csv(const std::string& file, const std::vector<probe::FrameIncrement>& path) {
  std::ofstream out(file);
  if (!out) throw Error(fmt::format("{}: cannot write the file", file));
  out << "du_n,du_sx,du_sy,dtheta_rx,dtheta_ry,dtheta_t\n";
  for (const auto& s : path)
    out << fmt::format("{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g}\n", s.du_n, s.du_s.x,
                       s.du_s.y, s.dtheta_r.x, s.dtheta_r.y, s.dtheta_t);
}

}  // namespace

void write_fig7(const std::string& dir, const probe::ProbeSetup& setup) {
  std::filesystem::create_directories(dir);
  for (const auto& np : probe::fig7_paths(setup)) {
    const std::string stem = (std::filesystem::path(dir) / ("fig07_" + np.name)).string();
    write_path_csv(stem + "_path.csv", np.steps);
    std::ofstream out(stem + ".csv");
    if (!out) throw Error(fmt::format("{}.csv: cannot write the file", stem));
    probe::write_frame_csv(out, probe::run_frame(setup, np.steps));
  }
  run_python_script("contact_figures.py", {dir});
}

void add_contact_command(CLI::App& app, int& status) {
  auto* cmd = app.add_subcommand(
      "contact", "Single-contact probe: drive the contact law along a loading path (CSV out)");
  auto case_file = std::make_shared<std::string>();
  auto figure_dir = std::make_shared<std::string>();
  cmd->add_option("case", *case_file, "CASE.toml (mode, dt, path, [model], [pair], [wall])");
  cmd->add_option("--figure", *figure_dir,
                  "write the built-in Fig. 7 paths (CSV) and fig07_contact_responses.png to DIR; "
                  "the model and pair come from CASE.toml if given, else the paper's defaults "
                  "with beta = 0.3");
  cmd->callback([case_file, figure_dir, &status] {
    if (!figure_dir->empty()) {
      probe::ProbeSetup setup;
      if (case_file->empty()) {
        setup.model.beta = 0.3;
        setup.r_j = 1.2e-4;
      } else {
        setup = probe::read_probe_case(*case_file).setup;
      }
      write_fig7(*figure_dir, setup);
      std::cout << fmt::format("wrote Fig. 7 data and picture to {}\n", *figure_dir);
      status = 0;
      return;
    }
    if (case_file->empty()) throw Error("contact: give CASE.toml (or --figure DIR)");
    const probe::ProbeCase c = probe::read_probe_case(*case_file);
    if (c.mode == probe::ProbeMode::frame) {
      const auto path = probe::read_frame_path(c.path_file);
      probe::write_frame_csv(std::cout, probe::run_frame(c.setup, path));
    } else {
      const auto path = probe::read_kinematic_path(c.path_file);
      probe::write_kinematic_csv(std::cout, probe::run_kinematic(c.setup, path));
    }
    status = 0;
  });
}

}  // namespace granlab::cli
