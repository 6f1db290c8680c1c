// `granlab theory [--upper X] [--json] [--out DIR]` — the theory behind zeta_c = 2.1 and 1.3
// (Jiang, Shen & Wang 2015, Figs. 4 and 6): the rolling (Eq. 18) and twisting (Eq. 30)
// reference curves and their equal-work elastic-perfectly-plastic plateaus, all dimensionless
// (theta / theta_0, M / M_0; M_r0 = F_n R / 4, M_t0 = mu F_n R / 2).

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <string>
#include <system_error>
#include <vector>

#include "cli/commands.hpp"
#include "cli/python_script.hpp"
#include "core/error.hpp"
#include "theory/plateau.hpp"
#include "theory/rolling_curve.hpp"
#include "theory/twisting_curve.hpp"

namespace granlab::cli {

namespace {

// The upper limits of the plateau-vs-limit table (the paper uses X = 5).
constexpr double kTableUppers[] = {2.0, 3.0, 4.0, 5.0, 6.0, 8.0, 10.0};
// Largest accepted upper limit (the quadrature is verified up to there; see docs/theory.md).
constexpr double kMaxUpper = 1e6;
// Intervals of the theta grid of the curve CSVs.
constexpr int kCurveIntervals = 1000;

double parse_upper(const std::string& text) {
  double value = 0.0;
  const char* first = text.data();
  const char* last = first + text.size();
  const auto [end, ec] = std::from_chars(first, last, value);
  if (text.empty() || ec != std::errc() || end != last || !std::isfinite(value)) {
    throw Error(
        fmt::format("--upper: '{}' is not a number (allowed: 1 < X <= {})", text, kMaxUpper));
  }
  if (!(value > 1.0 && value <= kMaxUpper)) {
    throw Error(fmt::format("--upper: {} is out of range (allowed: 1 < X <= {})", text, kMaxUpper));
  }
  return value;
}

struct PlateauRow {
  double upper;
  double rolling;
  double twisting;
};

PlateauRow plateaus_at(double upper) {
  return PlateauRow{upper, theory::rolling_plateau(upper), theory::twisting_plateau(upper)};
}

std::ofstream open_csv(const std::filesystem::path& file) {
  std::ofstream out(file);
  if (!out) throw Error(fmt::format("{}: cannot write the file", file.string()));
  return out;
}

// theta grid on [0, max(5, X)] with theta = 1 (end of the elastic branch) and theta = b (the EPP
// corner) added, so that both kinks are exact in the CSV.
std::vector<double> theta_grid(double upper, double plateau) {
  const double top = std::max(theory::kDefaultUpper, upper);
  std::vector<double> grid;
  for (int i = 0; i <= kCurveIntervals; ++i) grid.push_back(top * i / kCurveIntervals);
  grid.push_back(1.0);
  if (plateau <= top) grid.push_back(plateau);
  std::sort(grid.begin(), grid.end());
  grid.erase(std::unique(grid.begin(), grid.end()), grid.end());
  return grid;
}

template <typename Curve>
void write_curve_csv(const std::filesystem::path& file, double upper, double plateau, Curve curve) {
  std::ofstream out = open_csv(file);
  out << "theta_ratio,reference,epp\n";
  for (const double theta : theta_grid(upper, plateau)) {
    out << fmt::format("{:.17g},{:.17g},{:.17g}\n", theta, curve(theta), std::min(theta, plateau));
  }
  if (!out) throw Error(fmt::format("{}: write failed", file.string()));
}

void write_outputs(const std::string& dir, const PlateauRow& chosen,
                   const std::vector<PlateauRow>& table) {
  const std::filesystem::path root(dir);
  std::error_code ec;
  std::filesystem::create_directories(root, ec);
  if (ec) throw Error(fmt::format("--out: cannot create directory '{}': {}", dir, ec.message()));
  write_curve_csv(root / "rolling_curve.csv", chosen.upper, chosen.rolling,
                  [](double t) { return theory::rolling_moment(t); });
  write_curve_csv(root / "twisting_curve.csv", chosen.upper, chosen.twisting,
                  [](double t) { return theory::twisting_moment(t); });
  {
    std::ofstream out = open_csv(root / "plateau_vs_upper.csv");
    out << "upper,rolling_plateau,twisting_plateau,selected\n";
    for (const PlateauRow& r : table) {
      out << fmt::format("{:.17g},{:.17g},{:.17g},{}\n", r.upper, r.rolling, r.twisting,
                         r.upper == chosen.upper ? 1 : 0);
    }
    if (!out)
      throw Error(fmt::format("{}: write failed", (root / "plateau_vs_upper.csv").string()));
  }
  try {
    run_python_script("theory_figures.py", {dir});
  } catch (const Error& e) {
    throw Error(
        fmt::format("CSVs written to {}, but fig04_rolling.png / fig06_twisting.png "
                    "were not: {}",
                    dir, e.what()));
  }
}

void print_human(const PlateauRow& chosen, const std::vector<PlateauRow>& table) {
  std::cout << "Equal-work elastic-perfectly-plastic plateaus (Jiang, Shen & Wang 2015, "
               "Eqs. 18 and 30)\n";
  std::cout << fmt::format("upper limit X = theta/theta0 = {}\n", chosen.upper);
  std::cout << fmt::format("rolling  plateau zeta_c = {:.10f}  (units of M_r0 = F_n R / 4)\n",
                           chosen.rolling);
  std::cout << fmt::format(
      "twisting plateau        = {:.10f}  (units of M_t0 = mu F_n R / 2; "
      "= {:.10f} mu F_n R)\n",
      chosen.twisting, 0.5 * chosen.twisting);
  std::cout << "\nplateau vs upper limit X:\n";
  std::cout << fmt::format("{:>8}  {:>10}  {:>10}\n", "X", "rolling", "twisting");
  for (const PlateauRow& r : table) {
    std::cout << fmt::format("{:>8}  {:>10.6f}  {:>10.6f}{}\n", r.upper, r.rolling, r.twisting,
                             r.upper == chosen.upper ? "  <- X" : "");
  }
}

}  // namespace

void add_theory_command(CLI::App& app, int& status) {
  auto* cmd = app.add_subcommand(
      "theory",
      "Rolling/twisting reference curves (Eqs. 18, 30) and their equal-work plateaus "
      "(paper Figs. 4 and 6)");
  auto upper_text = std::make_shared<std::string>("5");
  auto json = std::make_shared<bool>(false);
  auto out_dir = std::make_shared<std::string>();
  cmd->add_option("--upper", *upper_text,
                  "upper limit X of theta/theta0 for the equal-work integrals (> 1; paper: 5)");
  cmd->add_flag("--json", *json, "print one JSON line {upper, rolling_plateau, twisting_plateau}");
  cmd->add_option("--out", *out_dir,
                  "write rolling_curve.csv, twisting_curve.csv, plateau_vs_upper.csv and "
                  "fig04_rolling.png, fig06_twisting.png to DIR");
  cmd->callback([upper_text, json, out_dir, &status] {
    const double upper = parse_upper(*upper_text);
    const PlateauRow chosen = plateaus_at(upper);
    std::vector<PlateauRow> table;
    for (const double x : kTableUppers) table.push_back(x == upper ? chosen : plateaus_at(x));
    if (std::find(std::begin(kTableUppers), std::end(kTableUppers), upper) ==
        std::end(kTableUppers)) {
      table.push_back(chosen);
      std::sort(table.begin(), table.end(),
                [](const PlateauRow& a, const PlateauRow& b) { return a.upper < b.upper; });
    }
    if (*json) {
      std::cout << fmt::format(R"({{"upper": {}, "rolling_plateau": {}, "twisting_plateau": {}}})",
                               chosen.upper, chosen.rolling, chosen.twisting)
                << std::endl;
    } else {
      print_human(chosen, table);
    }
    if (!out_dir->empty()) {
      write_outputs(*out_dir, chosen, table);
      (*json ? std::cerr : std::cout)
          << fmt::format("wrote theory CSVs and figures to {}\n", *out_dir);
    }
    status = 0;
  });
}

}  // namespace granlab::cli
