#include "analysis/run_folder.hpp"

#include <fmt/format.h>
#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>

#include "core/error.hpp"
#include "io/stage_names.hpp"
#include "measurements/void_ratio.hpp"

namespace fs = std::filesystem;

namespace granlab::analysis {

namespace {

// Identity values: summary.json first (the run's own record), config.resolved.toml as the
// fallback for folders written before summary.json carried them.
// (A summary value that is absent reads as NaN, "" or nullopt: io/run_summary.hpp.)
struct Lookup {
  toml::table config;

  double number(double summary, const char* toml_path, double fallback) const {
    if (!std::isnan(summary)) return summary;
    if (auto v = config.at_path(toml_path).value<double>()) return *v;
    return fallback;
  }
  std::string text(const std::string& summary, const char* toml_path, const std::string& fallback) const {
    if (!summary.empty()) return summary;
    if (auto v = config.at_path(toml_path).value<std::string>()) return *v;
    return fallback;
  }
  bool flag(std::optional<bool> summary, const char* toml_path, bool fallback) const {
    if (summary) return *summary;
    if (auto v = config.at_path(toml_path).value<bool>()) return *v;
    return fallback;
  }
};

}  // namespace

std::string RunInfo::label() const {
  std::string s = fmt::format("{} {} b={:g} s3={:g}kPa", test, sample, beta, sigma3_Pa / 1000.0);
  if (!rolling) s += " no-rolling";
  if (!twisting) s += " no-twisting";
  if (equal_stiffness) s += " Kr=Kt";
  return s;
}

bool RunInfo::void_ratio_off_target() const {
  return measurements::void_ratio_off_target(e_before_shear, e_ini_target);
}

RunInfo load_run(const std::string& dir, const std::string& name) {
  RunInfo r;
  r.dir = dir;
  r.name = name;
  r.summary = io::read_run_summary((fs::path(dir) / "summary.json").string());
  const io::RunSummary& sum = r.summary;
  Lookup look;
  const fs::path config = fs::path(dir) / "config.resolved.toml";
  if (fs::exists(config)) {
    try {
      look.config = toml::parse_file(config.string());
    } catch (const toml::parse_error& e) {
      throw Error(fmt::format("{}: {}", config.string(), e.what()));
    }
  }
  r.test = look.text(sum.test, "shear.test", "ctc");
  r.sample = look.text(sum.sample, "preparation.sample", "custom");
  r.beta = look.number(sum.beta, "model.beta", std::nan(""));
  r.zeta_c = look.number(sum.zeta_c, "model.zeta_c", std::nan(""));
  r.mu = look.number(sum.mu, "model.mu", std::nan(""));
  r.rolling = look.flag(sum.rolling, "model.rolling", true);
  r.twisting = look.flag(sum.twisting, "model.twisting", true);
  r.equal_stiffness = look.flag(sum.equal_stiffness, "model.equal_stiffness", false);
  r.sigma3_Pa = look.number(sum.sigma3, "isotropic.sigma3", std::nan(""));
  r.e_ini_target = std::nan("");
  if (!std::isnan(sum.e_ini_target)) {
    r.e_ini_target = sum.e_ini_target;
  } else if (const auto* arr = look.config.at_path("preparation.void_ratios").as_array();
             arr && !arr->empty()) {
    r.e_ini_target = arr->back().value<double>().value_or(std::nan(""));
  }
  const fs::path history = fs::path(dir) / "history.csv";
  if (fs::exists(history))
    r.shear = select_rows(read_text_table(history.string()), "stage", io::stage_names::shear);
  // the void ratio reached before shearing: summary.json, else e of the first shear row
  if (!std::isnan(sum.e_before_shear)) {
    r.e_before_shear = sum.e_before_shear;
  } else if (!r.shear.rows.empty() && r.shear.has("e")) {
    r.e_before_shear = r.shear.numbers("e").front();
  }
  return r;
}

std::vector<RunInfo> find_runs(const std::string& root) {
  std::vector<RunInfo> runs;
  if (!fs::is_directory(root)) throw Error(fmt::format("--runs: '{}' is not a directory", root));
  std::vector<fs::path> dirs;
  for (const auto& entry : fs::recursive_directory_iterator(
           root, fs::directory_options::skip_permission_denied)) {
    if (entry.is_regular_file() && entry.path().filename() == "summary.json")
      dirs.push_back(entry.path().parent_path());
  }
  for (const auto& d : dirs) {
    const std::string rel = fs::relative(d, root).generic_string();
    const std::string name = rel.empty() ? std::string(".") : rel;
    try {
      runs.push_back(load_run(d.string(), name));
    } catch (const Error& e) {
      std::cerr << fmt::format("granlab figure: skipping run folder {}: {}\n", d.string(),
                               e.what());
    }
  }
  std::sort(runs.begin(), runs.end(),
            [](const RunInfo& a, const RunInfo& b) { return a.name < b.name; });
  return runs;
}

}  // namespace granlab::analysis
