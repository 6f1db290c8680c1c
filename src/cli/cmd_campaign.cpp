// `granlab campaign CAMPAIGN.toml [--out DIR] [--jobs N] [--dry-run] [--force] [--only NAME...]`
// — many virtual-laboratory tests from one campaign file (docs/campaigns.md): shared
// preparations, parallel worker processes, resume, campaign.csv.

#include <cstdio>
#include <filesystem>
#include <memory>

#include "cli/commands.hpp"
#include "cli/python_script.hpp"
#include "core/error.hpp"
#include "core/interrupt.hpp"
#include "runs/campaign.hpp"
#include "runs/campaign_runner.hpp"

namespace granlab::cli {

void add_campaign_command(CLI::App& app, int& status) {
  auto* cmd = app.add_subcommand("campaign", "Run a campaign of tests (a matrix of configs and "
                                             "variants) with shared preparations, in parallel");
  struct Args {
    std::string file, out;
    long jobs = 0;
    bool dry_run = false, force = false, no_figures = false, quiet = false;
    std::vector<std::string> only;
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("campaign", a->file, "the CAMPAIGN.toml")->required();
  cmd->add_option("--out", a->out, "campaign folder (default: campaigns/<campaign name>)");
  cmd->add_option("--jobs", a->jobs, "worker processes at once (default: [campaign] jobs)")
      ->check(CLI::Range(1, 256));
  cmd->add_flag("--dry-run", a->dry_run, "check every run's config and print the plan only");
  cmd->add_flag("--force", a->force, "re-run finished runs whose config changed");
  cmd->add_option("--only", a->only, "run only these runs (by name)");
  cmd->add_flag("--no-figures", a->no_figures, "do not draw the runs' PNG plots at the end");
  cmd->add_flag("--quiet", a->quiet, "no progress lines");
  cmd->callback([a, &status] {
    install_interrupt_handlers();  // the stages poll it: Ctrl-C and SIGTERM stop cleanly
    // Every run's config is resolved (and refused with its name) before any work starts.
    const runs::CampaignSpec spec = runs::read_campaign_file(a->file);
    runs::CampaignOptions opt;
    opt.out_dir = a->out.empty() ? "campaigns/" + spec.name : a->out;
    opt.binary = std::filesystem::read_symlink("/proc/self/exe").string();
    opt.jobs = a->jobs;
    opt.dry_run = a->dry_run;
    opt.force = a->force;
    opt.only = a->only;
    opt.progress = a->quiet ? nullptr : stderr;
    if (!a->no_figures)
      opt.figures = [](const std::string& dir) { run_python_script("run_figures.py", {dir}); };
    const auto r = runs::run_campaign(spec, opt);
    if (!a->dry_run)
      std::fprintf(stderr,
                   "granlab campaign: %ld runs: %ld done now, %ld finished earlier, %ld failed; "
                   "%ld preparations made, %ld reused; results in %s/campaign.csv\n",
                   r.total, r.done, r.skipped, r.failed, r.preparations_run, r.preparations_reused,
                   opt.out_dir.c_str());
    status = r.failed > 0 ? 1 : 0;
  });
}

}  // namespace granlab::cli
