// `granlab figure N [N...] --runs DIR [--out DIR]`, `granlab figure all --runs DIR --out DIR`,
// `granlab figure report --runs DIR --out DIR` — the paper's figures (docs/figures.md)
// as PNG with the CSV behind each. Figs. 4 and 6 are the theory curves (src/theory), Fig. 7 the
// single-contact responses (write_fig7); Figs. 9–20 come from run folders found under --runs
// (src/analysis writes the CSVs, python/paper_figures.py draws them). See docs/figures.md.

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "analysis/figure_data.hpp"
#include "analysis/report.hpp"
#include "cli/commands.hpp"
#include "cli/contact_figure.hpp"
#include "cli/python_script.hpp"
#include "core/error.hpp"
#include "theory/plateau.hpp"
#include "theory/rolling_curve.hpp"
#include "theory/twisting_curve.hpp"

namespace fs = std::filesystem;

namespace granlab::cli {

namespace {

const std::vector<int> kAllFigures = {4, 6, 7, 9, 10, 11, 12, 13, 14, 15, 16, 17, 19, 20};

// Figs. 4 and 6: the same CSVs as `granlab theory --out DIR` at the paper's X = 5.
void write_theory_csvs(const std::string& dir) {
  const double X = theory::kDefaultUpper;
  const double br = theory::rolling_plateau(X), bt = theory::twisting_plateau(X);
  auto curve = [&](const std::string& name, double plateau, auto moment) {
    std::ofstream out(fs::path(dir) / name);
    out << "theta_ratio,reference,epp\n";
    std::vector<double> grid;
    for (int i = 0; i <= 1000; ++i) grid.push_back(X * i / 1000.0);
    grid.push_back(1.0);
    grid.push_back(plateau);
    std::sort(grid.begin(), grid.end());
    grid.erase(std::unique(grid.begin(), grid.end()), grid.end());
    for (double t : grid)
      out << fmt::format("{:.17g},{:.17g},{:.17g}\n", t, moment(t), std::min(t, plateau));
    if (!out) throw Error(fmt::format("{}/{}: write failed", dir, name));
  };
  curve("rolling_curve.csv", br, [](double t) { return theory::rolling_moment(t); });
  curve("twisting_curve.csv", bt, [](double t) { return theory::twisting_moment(t); });
  std::ofstream out(fs::path(dir) / "plateau_vs_upper.csv");
  out << "upper,rolling_plateau,twisting_plateau,selected\n"
      << fmt::format("{:.17g},{:.17g},{:.17g},1\n", X, br, bt);
  if (!out) throw Error(fmt::format("{}/plateau_vs_upper.csv: write failed", dir));
}

std::vector<std::string> pngs_of(const std::string& dir, int fig) {
  std::vector<std::string> out;
  const std::string prefix = fmt::format("fig{:02}", fig);
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string n = e.path().filename().string();
    if (n.rfind(prefix, 0) == 0 && e.path().extension() == ".png") out.push_back(n);
  }
  std::sort(out.begin(), out.end());
  return out;
}

struct Outcome {
  bool ok = true;            // false: the figure failed (an error)
  analysis::FigureNote note;
};

Outcome make_figure(int fig, const std::vector<analysis::RunInfo>* runs, const std::string& out,
                    const analysis::FigureOptions& opt) {
  Outcome o;
  o.note.figure = fig;
  if (fig == 4 || fig == 6) {
    write_theory_csvs(out);
    run_python_script("theory_figures.py", {out});
    o.note.note = "analytic (src/theory, X = 5): rolling_curve.csv, twisting_curve.csv";
  } else if (fig == 7) {
    probe::ProbeSetup setup;  // the paper's defaults with beta = 0.3, as `granlab contact --figure`
    setup.model.beta = 0.3;
    setup.r_j = 1.2e-4;
    write_fig7(out, setup);
    o.note.note = "single contact (src/probe, beta = 0.3): fig07_*.csv";
  } else {
    if (!runs) throw Error(fmt::format("figure {}: give --runs DIR", fig));
    const auto data = analysis::write_figure_data(fig, *runs, out, opt);
    if (!data.available) {
      o.ok = false;
      o.note.note = "skipped: " + data.message;
      return o;
    }
    std::string files;
    for (const auto& f : data.files) files += (files.empty() ? "" : ", ") + fs::path(f).filename().string();
    o.note.note = data.message + " (" + files + ")";
    run_python_script("paper_figures.py", {std::to_string(fig), out});
  }
  o.note.pngs = pngs_of(out, fig);
  if (fig == 4 || fig == 6) {
    const std::string keep = fig == 4 ? "fig04_rolling.png" : "fig06_twisting.png";
    o.note.pngs = {keep};
  }
  o.note.drawn = true;
  return o;
}

std::vector<int> parse_figures(const std::vector<std::string>& args, bool& all, bool& report) {
  std::vector<int> figs;
  for (const auto& a : args) {
    if (a == "all" || a == "report") {
      (a == "all" ? all : report) = true;
      continue;
    }
    int n = 0;
    try {
      n = std::stoi(a);
    } catch (const std::exception&) {
      n = -1;
    }
    if (std::find(kAllFigures.begin(), kAllFigures.end(), n) == kAllFigures.end())
      throw Error(fmt::format("figure: '{}' is not one of 4 6 7 9 10 11 12 13 14 15 16 17 19 20, "
                              "all or report", a));
    figs.push_back(n);
  }
  if (all || report) figs = kAllFigures;
  return figs;
}

}  // namespace

void add_figure_command(CLI::App& app, int& status) {
  auto* cmd = app.add_subcommand(
      "figure", "Regenerate the paper's figures (PNG + CSV) from run folders (docs/figures.md)");
  auto which = std::make_shared<std::vector<std::string>>();
  auto runs_dir = std::make_shared<std::string>();
  auto out_dir = std::make_shared<std::string>("figures");
  auto opt = std::make_shared<analysis::FigureOptions>();
  cmd->add_option("figures", *which, "figure numbers (4 6 7 9 10 11 12 13 14 15 16 17 19 20), "
                                     "'all', or 'report' (all figures and report.md)")
      ->required();
  cmd->add_option("--runs", *runs_dir, "folder searched recursively for run folders (summary.json)");
  cmd->add_option("--out", *out_dir, "output folder for the PNG and CSV files (default: figures)");
  cmd->add_option("--run", opt->fabric_run, "run name (relative to --runs) for Figs. 15 and 20");
  cmd->add_option("--fabric-strain", opt->fabric_strain,
                  "axial strain of the Fig. 15 roses (default: the run's peak of phi_m)");
  cmd->callback([which, runs_dir, out_dir, opt, &status] {
    bool all = false, report = false;
    const auto figs = parse_figures(*which, all, report);
    fs::create_directories(*out_dir);
    std::vector<analysis::RunInfo> runs;
    const bool need_runs = std::any_of(figs.begin(), figs.end(), [](int f) { return f > 7; });
    if (!runs_dir->empty()) {
      runs = analysis::find_runs(*runs_dir);
      std::cout << fmt::format("{} run folders under {}\n", runs.size(), *runs_dir);
    } else if (need_runs && (all || report)) {
      throw Error("figure all/report: give --runs DIR");
    }
    std::vector<analysis::FigureNote> notes;
    int failures = 0;
    for (int f : figs) {
      if (f == 6 && std::find(figs.begin(), figs.end(), 4) != figs.end()) {
        notes.push_back({6, {"fig06_twisting.png"}, "analytic (drawn with Fig. 4)", true});
        continue;
      }
      Outcome o;
      try {
        o = make_figure(f, runs_dir->empty() ? nullptr : &runs, *out_dir, *opt);
      } catch (const Error& e) {
        if (!(all || report)) throw;
        o.ok = false;
        o.note = {f, {}, std::string("failed: ") + e.what(), false};
        ++failures;
      }
      if (!o.ok && !(all || report))
        throw Error(fmt::format("figure {}: {}", f, o.note.note));
      std::cout << fmt::format("Fig. {}: {}\n", f, o.note.note);
      notes.push_back(o.note);
    }
    if (report) {
      const std::string path = analysis::write_report(runs, *runs_dir, *out_dir, notes);
      std::cout << fmt::format("wrote {}\n", path);
    }
    status = failures == 0 ? 0 : 1;
  });
}

}  // namespace granlab::cli
