#include "analysis/report.hpp"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>

#include "analysis/figure_select.hpp"
#include "analysis/run_results.hpp"
#include "analysis/trends.hpp"
#include "core/error.hpp"
#include "core/atomic_file.hpp"
#include "measurements/void_ratio.hpp"

namespace granlab::analysis {

namespace {

// "0.6723", with the marker and the difference when off the target, "–" when unknown.
std::string reached_void_ratio(const RunInfo& r) {
  if (!std::isfinite(r.e_before_shear)) return "–";
  std::string s = fmt::format("{:.4f}", r.e_before_shear);
  if (r.void_ratio_off_target())
    s += fmt::format(" {} ({:+.4f})", kOffTargetMarker, r.e_before_shear - r.e_ini_target);
  return s;
}

std::string target_void_ratio(const RunInfo& r) {
  return std::isfinite(r.e_ini_target) ? fmt::format("{:g}", r.e_ini_target) : "–";
}

}  // namespace

std::string friction_table(const std::vector<RunInfo>& runs) {
  std::string md =
      "## Runs: void ratio before shearing, friction angles (docs/measurements.md, \"Strength window\"; Fig. 14)\n\n"
      "| run | test | sample | β | ζ_c | variant | σ3 [kPa] | e target | e before shear | "
      "peak φ [°] | ε1 at peak | residual φ [°] |\n"
      "|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  std::size_t off = 0;
  for (const auto& r : runs) {
    if (!r.has_shear()) continue;  // a prepared sample (campaign) or a run stopped early
    if (r.void_ratio_off_target()) ++off;
    const std::string id =
        fmt::format("| {} | {} | {} | {:g} | {:g} | {} | {:g} | {} | {} |", r.name, r.test,
                    r.sample, r.beta, r.zeta_c, variant_name(r), r.sigma3_Pa / 1000.0,
                    target_void_ratio(r), reached_void_ratio(r));
    try {
      const auto s = run_strength(r);
      md += fmt::format("{} {:.2f} | {:.4f} | {:.2f} |\n", id, s.peak_phi_deg, s.strain_at_peak,
                        s.residual_phi_deg);
    } catch (const Error&) {
      md += fmt::format("{} – | – | – |\n", id);
    }
  }
  md += fmt::format(
      "\ne target: the target void ratio of the last layer (`e_ini_target`); e before shear: the "
      "void ratio measured before shearing (`e_before_shear`), the state each run was sheared "
      "from. {} = the two differ by more than {:g} (the difference in brackets): {} run(s).\n",
      kOffTargetMarker, measurements::kVoidRatioTolerance, off);
  return md;
}

std::string write_report(const std::vector<RunInfo>& runs, const std::string& runs_dir,
                         const std::string& out_dir, const std::vector<FigureNote>& figures) {
  std::string md = "# granlab figure report\n\n";
  md += fmt::format("Runs: {} run folders under `{}`. Definitions: docs/figures.md and "
                    "docs/measurements.md, \"Strength and critical state\".\n\n",
                    runs.size(), runs_dir);
  md += "## Critical-state lines (docs/figures.md, \"Critical-state lines\"; Fig. 16)\n\n"
        "e_cs = Γ − λ log10(p / 1 kPa), least squares over the runs of one test kind and one β "
        "(standard model, common ζ_c; final window: the last 5 % of axial strain).\n\n"
        "| test | β | runs | σ3 values | Γ | λ | R² |\n|---|---|---|---|---|---|---|\n";
  std::vector<CsGroupPoint> pts;
  for (const RunInfo* r : matrix_runs(runs, "")) {
    if (!r->has_shear()) continue;
    const auto cs = run_critical_state(*r);
    pts.push_back({r->test, r->beta, r->sigma3_Pa, cs.p_Pa, cs.e});
  }
  for (const auto& f : fit_csl_groups(pts))
    md += f.fitted ? fmt::format("| {} | {:g} | {} | {} | {:.4f} | {:.4f} | {:.3f} |\n", f.test,
                                 f.beta, f.points, f.sigma3_values, f.line.gamma, f.line.lambda,
                                 f.line.r_squared)
                   : fmt::format("| {} | {:g} | {} | {} | – | – | – (needs ≥ 2 σ3) |\n", f.test,
                                 f.beta, f.points, f.sigma3_values);
  md += '\n';
  md += friction_table(runs);
  md += "\n## The paper's qualitative trends (docs/figures.md), computed\n\n"
        "| trend | computed as | result | evidence |\n|---|---|---|---|\n";
  for (const auto& c : trend_checks(runs))
    md += fmt::format("| {} | {} | **{}** | {} |\n", c.claim, c.definition, c.verdict, c.evidence);
  md += "\n## Figures\n\n";
  for (const auto& f : figures) {
    md += fmt::format("### Fig. {}\n\n{}\n\n", f.figure, f.note);
    if (f.drawn)
      for (const auto& p : f.pngs) md += fmt::format("![Fig. {}]({})\n\n", f.figure, p);
  }
  const std::string path = (std::filesystem::path(out_dir) / "report.md").string();
  write_file_atomic(path, md);
  return path;
}

}  // namespace granlab::analysis
