#pragma once
// Running a campaign (docs/campaigns.md): shared preparations first (`granlab run CFG
// --stop-after prepared`), then every run from its group's prepared.state, up to `jobs`
// worker processes of the granlab binary at once. Finished runs (summary.json present and an
// identical config.toml) are skipped; half-finished run folders are cleared and re-run; a
// failed run is reported and does not stop the others.

#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "runs/campaign.hpp"

namespace granlab::runs {

struct CampaignOptions {
  std::string out_dir;             // OUT
  std::string binary;              // the granlab executable of the workers
  long jobs = 0;                   // 0 = the campaign's [campaign] jobs
  bool dry_run = false;            // print the plan only; write and run nothing
  bool force = false;              // re-run finished runs whose config changed
  std::vector<std::string> only;   // run only these runs (empty = all)
  std::FILE* progress = stderr;    // progress lines (nullptr = none)
  double progress_seconds = 30.0;  // a progress line at least this often [s]
  double poll_seconds = 0.2;       // how often the workers are checked [s]
  // Called once per run finished in this session whose output.figures is true (run folder).
  std::function<void(const std::string&)> figures;
};

struct CampaignResult {
  long total = 0, skipped = 0, done = 0, failed = 0;  // runs (skipped = finished earlier)
  long preparations_run = 0, preparations_reused = 0;
  double wall_clock_s = 0.0;
};

CampaignResult run_campaign(const CampaignSpec& spec, const CampaignOptions& options);

}  // namespace granlab::runs
