#include "analysis/figure_data.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <cmath>
#include <filesystem>

#include "analysis/energy_partition.hpp"
#include "analysis/fabric_rows.hpp"
#include "analysis/figure_select.hpp"
#include "analysis/particles.hpp"
#include "analysis/run_results.hpp"
#include "analysis/shear_band.hpp"
#include "analysis/table.hpp"
#include "core/error.hpp"

namespace fs = std::filesystem;

namespace granlab::analysis {

namespace {

std::string path_in(const std::string& dir, const std::string& file) {
  return (fs::path(dir) / file).string();
}

RunList with_shear(const RunList& runs) {
  RunList out;
  for (const RunInfo* r : runs)
    if (r->has_shear()) out.push_back(r);
  return out;
}

std::vector<std::string> id_cells(const RunInfo& r) {
  return {cell(r.name), r.test, r.sample, num(r.e_ini_target), num(r.e_before_shear),
          num(r.beta), num(r.zeta_c), cell(variant_name(r)), num(r.sigma3_Pa)};
}
// e_ini: the target void ratio; e_before_shear: the one reached (the figure labels show both)
const std::vector<std::string> kIdHeader = {
    "run", "test", "sample", "e_ini", "e_before_shear", "beta", "zeta_c", "variant", "sigma3_Pa"};
std::vector<std::string> header_with(std::vector<std::string> extra) {
  std::vector<std::string> h = kIdHeader;
  h.insert(h.end(), extra.begin(), extra.end());
  return h;
}

// q, stress ratio, e and CN vs ε1 of each run (Figs. 11, 12, 17, 19).
std::string write_curves(const std::string& file, const RunList& runs) {
  CsvOut out(file, header_with({"eps_1", "q_Pa", "stress_ratio", "e", "CN"}));
  for (const RunInfo* r : runs) {
    const auto eps = r->shear.numbers("eps_1"), q = r->shear.numbers("q"),
               sr = r->shear.numbers("stress_ratio"), e = r->shear.numbers("e"),
               cn = r->shear.numbers("CN");
    for (std::size_t k = 0; k < eps.size(); ++k) {
      auto c = id_cells(*r);
      c.insert(c.end(), {num(eps[k]), num(q[k]), num(sr[k]), num(e[k]), num(cn[k])});
      out.row(c);
    }
  }
  out.close();
  return file;
}

RunList filter(const RunList& runs, auto pred) {
  RunList out;
  for (const RunInfo* r : runs)
    if (pred(*r)) out.push_back(r);
  return out;
}

std::vector<double> betas_of(const RunList& runs) {
  std::vector<double> b;
  for (const RunInfo* r : runs) b.push_back(r->beta);
  return b;
}

FigureData missing(const std::string& why) { return {false, why, {}}; }

FigureData fig9(const std::vector<RunInfo>& runs, const std::string& dir) {
  for (const auto& r : runs) {
    const fs::path psd = fs::path(r.dir) / "psd.csv";
    if (!fs::exists(psd)) continue;
    const TextTable t = read_text_table(psd.string());
    const auto d = t.numbers("diameter_m"), f = t.numbers("percent_finer"),
               fp = t.numbers("percent_finer_prescribed");
    const std::string file = path_in(dir, "fig09_psd.csv");
    CsvOut out(file, {"run", "diameter_m", "percent_finer", "percent_finer_prescribed"});
    for (std::size_t k = 0; k < d.size(); ++k)
      out.row({cell(r.name), num(d[k]), num(f[k]), num(fp[k])});
    out.close();
    return {true, "PSD of run " + r.name, {file}};
  }
  return missing("no run folder has psd.csv");
}

// Vertical x–z sections through the sample centre (Figs. 10 and 13): one CTC and one PSC run.
FigureData fig_section(int fig, const std::vector<RunInfo>& runs, const std::string& dir) {
  const std::string file = path_in(dir, fmt::format("fig{}_section.csv", fig));
  CsvOut out(file,
             {"run", "test", "eps_1", "x_m", "z_m", "r_m", "layer", "nonaffine_displacement_m"});
  std::string used;
  std::vector<std::string> files = {file};
  CsvOut band(path_in(dir, "fig13_band.csv"),
              {"run", "test", "eps_1", "e_band", "e_outside", "localisation", "inclination_deg",
               "centre_x_m", "centre_z_m", "sphere_radius_m"});
  for (const std::string test : {"ctc", "psc"}) {
    RunList c;
    for (const auto& r : runs)
      if (r.test == test && !list_snapshots(r.dir).empty()) c.push_back(&r);
    const RunInfo* r = representative(c);
    if (!r) continue;
    const auto snaps = list_snapshots(r->dir);
    const Snapshot& s = fig == 10 ? snaps.front() : snaps.back();
    const auto particles = read_particles(s.csv);
    const Extent ext = particle_extent(particles);
    // coloured by the non-affine displacement: the shear band is the jump between blocks
    for (const auto& sc : vertical_section(non_affine(particles), 0.5 * (ext.lo.y + ext.hi.y)))
      out.row({cell(r->name), test, num(s.eps_1), num(sc.x_m), num(sc.z_m), num(sc.r_m),
               std::to_string(sc.layer), num(sc.displacement_m)});
    if (fig == 13) {
      const BandResult b = detect_shear_band(particles);
      if (b.valid)
        band.row({cell(r->name), test, num(s.eps_1), num(b.e_band), num(b.e_outside),
                  num(b.localisation), num(b.inclination_deg), num(b.centre_x_m),
                  num(b.centre_z_m), num(b.radius_m)});
    }
    used += (used.empty() ? "" : ", ") + r->name;
  }
  if (used.empty()) return missing("no run folder has snapshots/particles_NNN.csv");
  out.close();
  if (fig == 13) {
    band.close();
    files.push_back(band.path());
  }
  return {true, "sections of " + used, files};
}

FigureData fig11(const std::vector<RunInfo>& runs, const std::string& dir) {
  const RunList ctc = with_shear(matrix_runs(runs, "ctc"));
  const auto betas = nearest_values(betas_of(ctc), {0.0, 0.2, 0.5});
  const RunList use = filter(ctc, [&](const RunInfo& r) {
    for (double b : betas)
      if (same_value(b, r.beta)) return true;
    return false;
  });
  if (use.empty()) return missing("no CTC run with shear rows");
  return {true, fmt::format("{} CTC runs, beta in {{{}}}", use.size(), fmt::join(betas, ", ")),
          {write_curves(path_in(dir, "fig11_curves.csv"), use)}};
}

FigureData fig12(const std::vector<RunInfo>& runs, const std::string& dir) {
  const RunList psc = with_shear(matrix_runs(runs, "psc"));
  if (psc.empty()) return missing("no PSC run with shear rows");
  const double beta = nearest_values(betas_of(psc), {0.2}).front();
  const RunList use = filter(with_shear(matrix_runs(runs, "")),
                             [&](const RunInfo& r) { return same_value(r.beta, beta); });
  std::vector<std::string> files = {write_curves(path_in(dir, "fig12_curves.csv"), use)};
  CsvOut band(path_in(dir, "fig12_band.csv"),
              header_with({"snapshot", "eps_1", "e_band", "e_outside", "e_all", "localisation",
                           "inclination_deg", "sphere_radius_m", "spheres"}));
  for (const RunInfo* r : use) {
    const auto snaps = list_snapshots(r->dir);
    for (std::size_t k = 1; k < snaps.size(); ++k) {  // snapshot 0: no displacement yet
      const BandResult b = detect_shear_band(read_particles(snaps[k].csv));
      if (!b.valid) continue;
      auto c = id_cells(*r);
      c.insert(c.end(), {std::to_string(k), num(snaps[k].eps_1), num(b.e_band), num(b.e_outside),
                         num(b.e_all), num(b.localisation), num(b.inclination_deg),
                         num(b.radius_m), std::to_string(b.spheres.size())});
      band.row(c);
    }
  }
  band.close();
  files.push_back(band.path());
  return {true, fmt::format("{} runs at beta = {}", use.size(), beta), files};
}

FigureData fig14(const std::vector<RunInfo>& runs, const std::string& dir) {
  const RunList use = matrix_runs(runs, "");
  const std::string file = path_in(dir, "fig14_strength.csv");
  CsvOut out(file, header_with({"peak_phi_deg", "strain_at_peak", "residual_phi_deg"}));
  std::size_t n = 0;
  for (const RunInfo* r : use) {
    try {
      const RunStrength s = run_strength(*r);
      auto c = id_cells(*r);
      c.insert(c.end(), {num(s.peak_phi_deg), num(s.strain_at_peak), num(s.residual_phi_deg)});
      out.row(c);
      ++n;
    } catch (const Error&) {  // a run stopped before shearing has no strength
    }
  }
  if (n == 0) return missing("no run with a strength (shear rows or summary values)");
  out.close();
  return {true, fmt::format("{} runs", n), {file}};
}

const RunInfo* chosen_run(const std::vector<RunInfo>& runs, const FigureOptions& opt, auto pred) {
  RunList c;
  for (const auto& r : runs)
    if (pred(r) && (opt.fabric_run.empty() || r.name == opt.fabric_run)) c.push_back(&r);
  return representative(c);
}

FigureData fig15(const std::vector<RunInfo>& runs, const std::string& dir, const FigureOptions& opt) {
  const RunInfo* r = chosen_run(runs, opt, [](const RunInfo& x) {
    return x.has_shear() && fs::exists(fs::path(x.dir) / "fabric.csv");
  });
  if (!r) return missing("no run folder with fabric.csv and shear rows" +
                         (opt.fabric_run.empty() ? std::string() : " named " + opt.fabric_run));
  const double strain = opt.fabric_strain >= 0.0 ? opt.fabric_strain : run_strength(*r).strain_at_peak;
  const auto rows = fabric_at_strain(read_fabric((fs::path(r->dir) / "fabric.csv").string()), strain);
  if (rows.empty()) return missing("fabric.csv of " + r->name + " has no rows");
  const std::string file = path_in(dir, "fig15_fabric.csv");
  CsvOut out(file, header_with({"target_eps_1", "eps_1", "plane", "set", "contacts", "bin",
                                "angle_lo_deg", "fraction"}));
  for (const auto& row : rows)
    for (std::size_t b = 0; b < kRoseBins; ++b) {
      auto c = id_cells(*r);
      c.insert(c.end(), {num(strain), num(row.eps_1), row.plane, row.set, num(row.contacts),
                         std::to_string(b), num(5.0 * static_cast<double>(b)), num(row.bins[b])});
      out.row(c);
    }
  out.close();
  return {true, fmt::format("run {} at eps_1 = {:.4g} (target {:.4g})", r->name, rows.front().eps_1, strain),
          {file}};
}

FigureData fig16(const std::vector<RunInfo>& runs, const std::string& dir) {
  const RunList use = with_shear(matrix_runs(runs, ""));
  if (use.empty()) return missing("no run with shear rows");
  const std::string loci = path_in(dir, "fig16_loci.csv"), cs = path_in(dir, "fig16_cs.csv"),
                    csl = path_in(dir, "fig16_csl.csv");
  CsvOut lo(loci, header_with({"eps_1", "p_Pa", "e"}));
  CsvOut co(cs, header_with({"q_cs_Pa", "p_cs_Pa", "e_cs", "CN_cs", "e_start"}));
  std::vector<CsGroupPoint> pts;
  for (const RunInfo* r : use) {
    const auto eps = r->shear.numbers("eps_1"), p = r->shear.numbers("p"), e = r->shear.numbers("e");
    for (std::size_t k = 0; k < eps.size(); ++k) {
      auto c = id_cells(*r);
      c.insert(c.end(), {num(eps[k]), num(p[k]), num(e[k])});
      lo.row(c);
    }
    const RunCriticalState s = run_critical_state(*r);
    auto c = id_cells(*r);
    c.insert(c.end(), {num(s.q_Pa), num(s.p_Pa), num(s.e), num(s.CN), num(s.e_start)});
    co.row(c);
    pts.push_back({r->test, r->beta, r->sigma3_Pa, s.p_Pa, s.e});
  }
  CsvOut fo(csl, {"test", "beta", "points", "sigma3_values", "fitted", "gamma", "lambda", "r_squared"});
  for (const CslFit& f : fit_csl_groups(pts))
    fo.row({f.test, num(f.beta), std::to_string(f.points), std::to_string(f.sigma3_values),
            f.fitted ? "1" : "0", f.fitted ? num(f.line.gamma) : "nan",
            f.fitted ? num(f.line.lambda) : "nan", f.fitted ? num(f.line.r_squared) : "nan"});
  lo.close();
  co.close();
  fo.close();
  return {true, fmt::format("{} runs", use.size()), {loci, cs, csl}};
}

FigureData fig17(const std::vector<RunInfo>& runs, const std::string& dir) {
  const double zc = common_zeta_c(runs);
  RunList others;
  for (const auto& r : runs)
    if (r.test == "ctc" && r.standard_variant() && r.has_shear() && !same_value(r.zeta_c, zc))
      others.push_back(&r);
  if (others.empty()) return missing("no CTC run with a zeta_c other than the common one");
  const RunInfo& ref = *others.front();
  RunList base;  // common ζ_c, same sample and σ3, β nearest 0.2 (paper Fig. 17: (0.2, 2.1))
  for (const auto& r : runs)
    if (r.test == "ctc" && r.standard_variant() && r.has_shear() && same_value(r.zeta_c, zc) &&
        r.sample == ref.sample && same_value(r.sigma3_Pa, ref.sigma3_Pa))
      base.push_back(&r);
  RunList use = filter(others, [&](const RunInfo& r) {
    return r.sample == ref.sample && same_value(r.sigma3_Pa, ref.sigma3_Pa);
  });
  if (!base.empty()) {
    const double b = nearest_values(betas_of(base), {0.2}).front();
    for (const RunInfo* r : base)
      if (same_value(r->beta, b)) use.push_back(r);
  }
  return {true, fmt::format("{} runs ({} sample, sigma3 = {} Pa)", use.size(), ref.sample, ref.sigma3_Pa),
          {write_curves(path_in(dir, "fig17_curves.csv"), use)}};
}

FigureData fig19(const std::vector<RunInfo>& runs, const std::string& dir) {
  RunList variants;
  for (const auto& r : runs)
    if (r.test == "ctc" && !r.standard_variant() && r.has_shear()) variants.push_back(&r);
  if (variants.empty()) return missing("no CTC run with rolling or twisting off or K_r = K_t");
  const RunInfo& ref = *variants.front();
  RunList use = filter(variants, [&](const RunInfo& r) {
    return r.sample == ref.sample && same_value(r.sigma3_Pa, ref.sigma3_Pa) && same_value(r.beta, ref.beta);
  });
  for (const auto& r : runs)
    if (r.test == "ctc" && r.standard_variant() && r.has_shear() && r.sample == ref.sample &&
        same_value(r.sigma3_Pa, ref.sigma3_Pa) && same_value(r.beta, ref.beta) &&
        same_value(r.zeta_c, ref.zeta_c))
      use.insert(use.begin(), &r);
  return {true, fmt::format("{} runs at beta = {}", use.size(), ref.beta),
          {write_curves(path_in(dir, "fig19_curves.csv"), use)}};
}

FigureData fig20(const std::vector<RunInfo>& runs, const std::string& dir, const FigureOptions& opt) {
  const RunInfo* r = chosen_run(runs, opt, [](const RunInfo& x) { return x.has_shear(); });
  if (!r) return missing("no run with shear rows");
  const auto rows = energy_partition(r->shear);
  double wmax = 0.0;
  for (const auto& e : rows) wmax = std::max(wmax, std::abs(e.W));
  const std::string file = path_in(dir, "fig20_energy.csv");
  CsvOut out(file, header_with({"eps_1", "W", "E_n", "E_s", "E_r", "E_t", "dE_n", "dE_s", "dE_r",
                                "dE_t", "dE_k", "D_s", "D_r", "D_t", "D_damp", "D_visc",
                                "share_dE_n", "share_dE_s", "share_dE_r", "share_dE_t", "share_D_s",
                                "share_D_r", "share_D_t", "share_D_damp", "share_D_visc",
                                "share_D_total"}));
  for (const auto& e : rows) {
    auto c = id_cells(*r);
    const double D = e.D_s + e.D_r + e.D_t + e.D_damp + e.D_visc;
    for (double v : {e.eps_1, e.W, e.E_n, e.E_s, e.E_r, e.E_t, e.dE_n, e.dE_s, e.dE_r, e.dE_t,
                     e.dE_k, e.D_s, e.D_r, e.D_t, e.D_damp, e.D_visc})
      c.push_back(num(v));
    for (double v : {e.dE_n, e.dE_s, e.dE_r, e.dE_t, e.D_s, e.D_r, e.D_t, e.D_damp, e.D_visc, D})
      c.push_back(num(energy_share(v, e.W, wmax)));
    out.row(c);
  }
  out.close();
  return {true, "run " + r->name, {file}};
}

}  // namespace

std::vector<int> run_figures() { return {9, 10, 11, 12, 13, 14, 15, 16, 17, 19, 20}; }

FigureData write_figure_data(int figure, const std::vector<RunInfo>& runs, const std::string& dir,
                             const FigureOptions& opt) {
  fs::create_directories(dir);
  switch (figure) {
    case 9: return fig9(runs, dir);
    case 10: return fig_section(10, runs, dir);
    case 11: return fig11(runs, dir);
    case 12: return fig12(runs, dir);
    case 13: return fig_section(13, runs, dir);
    case 14: return fig14(runs, dir);
    case 15: return fig15(runs, dir, opt);
    case 16: return fig16(runs, dir);
    case 17: return fig17(runs, dir);
    case 19: return fig19(runs, dir);
    case 20: return fig20(runs, dir, opt);
    default: throw Error(fmt::format("figure {}: not a run-based figure", figure));
  }
}

}  // namespace granlab::analysis
