#include "analysis/report.hpp"

#include <fmt/format.h>

#include <filesystem>

#include "analysis/figure_select.hpp"
#include "analysis/run_results.hpp"
#include "analysis/trends.hpp"
#include "core/error.hpp"
#include "io/json_writer.hpp"

namespace granlab::analysis {

std::string write_report(const std::vector<RunInfo>& runs, const std::string& runs_dir,
                         const std::string& out_dir, const std::vector<FigureNote>& figures) {
  std::string md = "# granlab figure report\n\n";
  md += fmt::format("Runs: {} run folders under `{}`. Definitions: docs/figures.md; "
                    "spec: shared/spec/virtual-lab.md §5, shared/spec/figures.md.\n\n",
                    runs.size(), runs_dir);
  md += "## Critical-state lines (virtual-lab.md §5, Fig. 16)\n\n"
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
  md += "\n## Friction angles (virtual-lab.md §5, Fig. 14)\n\n"
        "| run | test | sample | β | ζ_c | variant | σ3 [kPa] | peak φ [°] | ε1 at peak | residual φ [°] |\n"
        "|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& r : runs) {
    if (!r.has_shear()) continue;  // a prepared sample (campaign) or a run stopped early
    try {
      const auto s = run_strength(r);
      md += fmt::format("| {} | {} | {} | {:g} | {:g} | {} | {:g} | {:.2f} | {:.4f} | {:.2f} |\n",
                        r.name, r.test, r.sample, r.beta, r.zeta_c, variant_name(r),
                        r.sigma3_Pa / 1000.0, s.peak_phi_deg, s.strain_at_peak, s.residual_phi_deg);
    } catch (const Error&) {
      md += fmt::format("| {} | {} | {} | {:g} | {:g} | {} | {:g} | – | – | – |\n", r.name, r.test,
                        r.sample, r.beta, r.zeta_c, variant_name(r), r.sigma3_Pa / 1000.0);
    }
  }
  md += "\n## Qualitative trends of figures.md, computed\n\n"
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
  io::write_text_file_atomic(path, md);
  return path;
}

}  // namespace granlab::analysis
