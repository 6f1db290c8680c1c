// `granlab run [CONFIG.toml] [--out DIR] [--from STATE] [--force] [--threads N]` — one
// virtual-laboratory test (UCM preparation, isotropic compression, CTC or PSC) into a run
// folder; with no CONFIG, the embedded default test. `granlab run --resume DIR` continues a
// stopped run from its checkpoint. `granlab config` prints and checks configs.

#include <cstdio>
#include <filesystem>
#include <fmt/format.h>
#include <iostream>
#include <omp.h>

#include "cli/commands.hpp"
#include "cli/omp_wait.hpp"
#include "cli/python_script.hpp"
#include "core/error.hpp"
#include "core/interrupt.hpp"
#include "io/run_summary.hpp"
#include "io/stage_names.hpp"
#include "lab/lab_config.hpp"
#include "runs/lab_run.hpp"

namespace granlab::cli {

void add_run_command(CLI::App& app, int& status) {
  auto* cmd = app.add_subcommand("run", "Run a virtual-laboratory test (preparation, isotropic "
                                        "compression, CTC or PSC shearing)");
  struct Args {
    std::string config, out, from, stop_after, resume;
    bool force = false, no_figures = false, quiet = false;
    int threads = 0;
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("config", a->config, "the test's CONFIG.toml (none: the embedded default test)");
  cmd->add_option("--out", a->out, "run folder (default: runs/<config name>, runs/default)");
  cmd->add_option("--from", a->from,
                  "start from a saved DIR/prepared.state or DIR/isotropic.state");
  cmd->add_flag("--force", a->force, "write into a folder that already holds a run");
  auto* resume = cmd->add_option("--resume", a->resume,
                                 "continue the stopped run in DIR from its newest valid "
                                 "checkpoint (its own config.resolved.toml; no CONFIG)")
                   ->type_name("DIR");
  cmd->add_option("--stop-after", a->stop_after,
                  "stop once the prepared or isotropic state is saved")
      ->check(CLI::IsMember({io::stage_names::prepared, io::stage_names::isotropic}));
  for (const char* other : {"config", "--out", "--from", "--force", "--stop-after"})
    resume->excludes(other);
  cmd->add_flag("--no-figures", a->no_figures, "do not draw the PNG plots");
  cmd->add_flag("--quiet", a->quiet, "no progress line");
  cmd->add_option("--threads", a->threads, "OpenMP threads (0: engine.threads of the config)")
      ->check(CLI::Range(0, 1024));
  cmd->callback([a, &status] {
    install_interrupt_handlers();  // the stages poll it: Ctrl-C and SIGTERM stop cleanly
    // Everything is checked before any work starts.
    const std::string resumed_config =
        (std::filesystem::path(a->resume) / "config.resolved.toml").string();
    if (!a->resume.empty() && !std::filesystem::exists(resumed_config))
      throw Error(fmt::format("--resume {}: not a run folder (it has no config.resolved.toml)",
                              a->resume));
    const lab::LabConfig cfg =
        !a->resume.empty() ? lab::read_lab_config_file(resumed_config)
        : a->config.empty()
            ? lab::read_lab_config_text(lab::embedded_default_test(), "(embedded default test)")
            : lab::read_lab_config_file(a->config);
    runs::RunOptions opt;
    opt.resume = !a->resume.empty();
    opt.out_dir = opt.resume ? a->resume
                  : !a->out.empty() ? a->out
                  : a->config.empty()
                      ? std::string("runs/default")
                      : "runs/" + std::filesystem::path(a->config).stem().string();
    opt.from_state = a->from;
    opt.force = a->force;
    opt.stop_after = a->stop_after;
    opt.progress = !a->quiet;
    const long threads = a->threads > 0 ? a->threads : cfg.engine.threads;
    if (threads > 0) omp_set_num_threads(static_cast<int>(threads));
    prefer_short_spin(omp_get_max_threads());
    std::fprintf(stderr, "granlab run: %s -> %s (%d threads)\n", cfg.title.c_str(),
                 opt.out_dir.c_str(), omp_get_max_threads());
    runs::run_lab(cfg, opt);
    // The plots of a sheared run (not of one stopped after its preparation or isotropic stage).
    if (cfg.output.figures && !a->no_figures &&
        io::read_run_summary(opt.out_dir + "/summary.json").sheared()) {
      try {
        run_python_script("run_figures.py", {opt.out_dir});
      } catch (const Error& e) {
        std::fprintf(stderr, "granlab: warning: the run is complete but its plots are not: %s\n",
                     e.what());
      }
    }
    std::fprintf(stderr, "granlab run: done; results in %s/\n", opt.out_dir.c_str());
    status = 0;
  });
}

void add_config_command(CLI::App& app, int& status) {
  auto* cmd = app.add_subcommand("config", "Print the documented default config, or check one");
  auto print = std::make_shared<bool>(false);
  auto markdown = std::make_shared<bool>(false);
  auto embedded = std::make_shared<bool>(false);
  auto check = std::make_shared<std::string>();
  cmd->add_flag("--print-defaults", *print, "print the full default config (the paper's values)");
  cmd->add_flag("--markdown", *markdown, "print the keys as Markdown tables (docs/config.md)");
  cmd->add_flag("--print-embedded", *embedded, "print the embedded default test of `granlab run`");
  cmd->add_option("--check", *check, "read CONFIG.toml and print it resolved, or its error");
  cmd->callback([=, &status] {
    if (!check->empty()) {
      const auto cfg = lab::read_lab_config_file(*check);
      std::cout << cfg.resolved.to_toml("resolved from " + *check);
    } else if (*embedded) {
      std::cout << lab::embedded_default_test();
    } else if (*markdown) {
      std::cout << lab::default_lab_config().resolved.to_markdown();
    } else if (*print) {
      std::cout << lab::default_lab_config().resolved.to_toml(
          "granlab test configuration: every key with its default (the paper's values).\n"
          "Units are SI; each comment gives [unit] meaning (allowed values).");
    } else {
      throw Error("config: give --print-defaults, --markdown, --print-embedded or --check FILE");
    }
    status = 0;
  });
}

}  // namespace granlab::cli
