#pragma once
// A campaign: many virtual-laboratory tests from one CAMPAIGN.toml (docs/campaigns.md). A base
// config (a file and/or an inline [base] table), a [matrix] of dotted config keys mapped to
// lists of values (their cartesian product), and [[variant]] entries (a name, key overrides
// `set`, optionally their own `matrix` or a `from_state`). Every run's full config is resolved
// through read_lab_config before any work starts, so a bad key in any run is reported with
// the run's name.

#include <string>
#include <utility>
#include <vector>

#include <toml++/toml.h>

#include "lab/lab_config.hpp"

namespace granlab::runs {

struct CampaignRun {
  std::string name;     // unique, readable, derived from the varied values (a folder name)
  std::string variant;  // the [[variant]] name, "" for the main matrix
  std::vector<std::pair<std::string, std::string>> varied;  // dotted key -> TOML literal
  lab::LabConfig lab;               // the run's resolved config
  std::string config_text;      // lab.resolved as TOML: the run folder's config.toml
  std::string prep_key;         // folder name under prepared/ ("" when from_state is given)
  std::string prep_text;        // the canonical text that prep_key hashes
  std::string from_state;       // a state file to start from instead of a shared preparation
};

struct CampaignSpec {
  std::string file;              // the campaign file (labels messages)
  std::string name;              // [campaign] name (default: the file's stem)
  long jobs = 2;                 // parallel worker processes
  long threads_per_job = 1;      // OpenMP threads of each worker
  std::vector<CampaignRun> runs; // main matrix first, then the variants, in file order
  std::vector<std::string> varied_keys;  // every key varied by some run (campaign.csv columns)
};

// Read a campaign. `base_dir` resolves `base` and `from_state` paths (the campaign file's
// folder). Throws granlab::Error naming the file, the run, the key and the value at fault.
CampaignSpec read_campaign_file(const std::string& path);
CampaignSpec read_campaign_text(const std::string& text, const std::string& name,
                                const std::string& base_dir);

// Everything the preparation stages take, one "key = value" line each: the text of
// lab::preparation_inputs (lab/preparation.hpp), the one struct those stages read their settings
// from. Runs whose texts are equal share one prepared sample.
std::string preparation_text(const lab::LabConfig& cfg);
// A readable folder name for the preparation: <sample>_n<N>_seed<S>_<hash of the text>.
std::string preparation_key(const lab::LabConfig& cfg);

// The expanded campaign as TOML (campaign.resolved.toml): one [[run]] per run with its name,
// varied values and preparation key.
std::string campaign_resolved_toml(const CampaignSpec& spec);

// The label of one varied value in a run name: "ctc", "dense", "beta0.2", "s100k", "zc2.1".
std::string run_name_label(const std::string& dotted_key, const toml::node& value);

}  // namespace granlab::runs
