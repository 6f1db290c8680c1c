#include "analysis/trends.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>

#include "analysis/figure_select.hpp"
#include "analysis/run_results.hpp"
#include "core/error.hpp"

namespace granlab::analysis {

TrendCheck monotone_check(const std::string& claim, const std::string& definition,
                          const std::vector<GroupSeries>& groups, bool increasing) {
  std::size_t n = 0, ok = 0;
  std::string failed;
  for (const auto& g : groups) {
    std::vector<std::size_t> order(g.x.size());
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](auto a, auto b) { return g.x[a] < g.x[b]; });
    if (distinct(g.x).size() < 2) continue;
    ++n;
    bool mono = true;
    for (std::size_t k = 1; k < order.size(); ++k) {
      const double dy = g.y[order[k]] - g.y[order[k - 1]];
      if (same_value(g.x[order[k]], g.x[order[k - 1]])) continue;
      if (increasing ? !(dy > 0.0) : !(dy < 0.0)) mono = false;
    }
    if (mono) ++ok;
    else failed += (failed.empty() ? "" : "; ") + g.group;
  }
  TrendCheck c{claim, definition, "n/a", "no group with two or more values"};
  if (n == 0) return c;
  c.verdict = ok == n ? "yes" : (ok == 0 ? "no" : "partly");
  c.evidence = fmt::format("{} of {} groups", ok, n);
  if (!failed.empty()) c.evidence += " (not: " + failed + ")";
  return c;
}

namespace {

struct Row {
  const RunInfo* run;
  RunStrength s;
  RunCriticalState cs;
};

std::vector<Row> rows_of(const RunList& runs) {
  std::vector<Row> rows;
  for (const RunInfo* r : runs) {
    if (!r->has_shear()) continue;
    rows.push_back({r, run_strength(*r), run_critical_state(*r)});
  }
  return rows;
}

// Groups by everything but β (test, sample, σ3), x = β.
std::vector<GroupSeries> by_beta(const std::vector<Row>& rows, auto value) {
  std::map<std::string, GroupSeries> g;
  for (const auto& r : rows) {
    const std::string key = fmt::format("{} {} s3={:g}kPa", r.run->test, r.run->sample,
                                        r.run->sigma3_Pa / 1000.0);
    g[key].group = key;
    g[key].x.push_back(r.run->beta);
    g[key].y.push_back(value(r));
  }
  std::vector<GroupSeries> out;
  for (auto& [k, v] : g) out.push_back(v);
  return out;
}

TrendCheck fraction_check(const std::string& claim, const std::string& definition,
                          const std::vector<Row>& rows, auto select, auto holds) {
  std::size_t n = 0, ok = 0;
  for (const auto& r : rows)
    if (select(r)) {
      ++n;
      if (holds(r)) ++ok;
    }
  TrendCheck c{claim, definition, "n/a", "no such run"};
  if (n == 0) return c;
  c.verdict = ok == n ? "yes" : (ok == 0 ? "no" : "partly");
  c.evidence = fmt::format("{} of {} runs", ok, n);
  return c;
}

}  // namespace

namespace {

// Softening and dilation by β and sample (docs/figures.md, "The paper's trends").
void shape_checks(const std::vector<Row>& rows, std::vector<TrendCheck>& out) {
  const double soften_deg = 1.0;  // softening: peak φ exceeds residual φ by more than 1°
  out.push_back(fraction_check(
      "beta > 0: all samples soften", "peak φ − residual φ > 1° (final window 5 % strain)", rows,
      [](const Row& r) { return r.run->beta > 0.0; },
      [&](const Row& r) { return r.s.peak_phi_deg - r.s.residual_phi_deg > soften_deg; }));
  out.push_back(fraction_check(
      "beta > 0: all samples dilate", "e at the critical state > e at the start of shearing", rows,
      [](const Row& r) { return r.run->beta > 0.0; },
      [](const Row& r) { return r.cs.e > r.cs.e_start; }));
  out.push_back(fraction_check(
      "beta = 0: dense samples soften and dilate", "peak − residual φ > 1° and e_cs > e_start",
      rows, [](const Row& r) { return r.run->beta == 0.0 && r.run->sample == "dense"; },
      [&](const Row& r) {
        return r.s.peak_phi_deg - r.s.residual_phi_deg > soften_deg && r.cs.e > r.cs.e_start;
      }));
  out.push_back(fraction_check(
      "beta = 0: loose samples harden and contract",
      "peak − residual φ <= 1° and e_cs < e_start", rows,
      [](const Row& r) { return r.run->beta == 0.0 && r.run->sample == "loose"; },
      [&](const Row& r) {
        return r.s.peak_phi_deg - r.s.residual_phi_deg <= soften_deg && r.cs.e < r.cs.e_start;
      }));
}

// Strength and critical state against β, per (test, sample, σ3).
void beta_checks(const std::vector<Row>& rows, std::vector<TrendCheck>& out) {
  const std::string grp = "per (test, sample, σ3), strictly increasing in β";
  out.push_back(monotone_check("peak φ increases with beta", grp,
                               by_beta(rows, [](const Row& r) { return r.s.peak_phi_deg; }), true));
  out.push_back(monotone_check("residual φ increases with beta", grp,
                               by_beta(rows, [](const Row& r) { return r.s.residual_phi_deg; }), true));
  out.push_back(monotone_check("strain at the peak increases with beta", grp,
                               by_beta(rows, [](const Row& r) { return r.s.strain_at_peak; }), true));
  out.push_back(monotone_check("critical deviator stress increases with beta", grp,
                               by_beta(rows, [](const Row& r) { return r.cs.q_Pa; }), true));
  out.push_back(monotone_check("critical void ratio increases with beta", grp,
                               by_beta(rows, [](const Row& r) { return r.cs.e; }), true));
  out.push_back(monotone_check("critical CN decreases with beta",
                               "per (test, sample, σ3), strictly decreasing in β",
                               by_beta(rows, [](const Row& r) { return r.cs.CN; }), false));
  out.push_back(fraction_check("beta = 0: strength clearly below the sand range",
                               "peak φ < 30°", rows,
                               [](const Row& r) { return r.run->beta == 0.0; },
                               [](const Row& r) { return r.s.peak_phi_deg < 30.0; }));
}

// PSC vs CTC at the same β, sample, σ3.
void psc_check(const std::vector<Row>& rows, std::vector<TrendCheck>& out) {
  std::size_t n = 0, ok = 0;
  for (const auto& a : rows)
    for (const auto& b : rows)
      if (a.run->test == "psc" && b.run->test == "ctc" && same_value(a.run->beta, b.run->beta) &&
          a.run->sample == b.run->sample && same_value(a.run->sigma3_Pa, b.run->sigma3_Pa)) {
        ++n;
        if (a.s.peak_phi_deg > b.s.peak_phi_deg) ++ok;
      }
  out.push_back({"PSC stronger than CTC", "peak φ(PSC) > peak φ(CTC), same β, sample, σ3",
                 n == 0 ? "n/a" : (ok == n ? "yes" : (ok == 0 ? "no" : "partly")),
                 fmt::format("{} of {} pairs", ok, n)});
}

// CSL: Γ and λ increase with β.
void csl_checks(const std::vector<Row>& rows, std::vector<TrendCheck>& out) {
  std::vector<CsGroupPoint> pts;
  for (const auto& r : rows) pts.push_back({r.run->test, r.run->beta, r.run->sigma3_Pa, r.cs.p_Pa, r.cs.e});
  std::map<std::string, GroupSeries> g, l;
  for (const auto& f : fit_csl_groups(pts)) {
    if (!f.fitted) continue;
    g[f.test].group = l[f.test].group = f.test;
    g[f.test].x.push_back(f.beta);
    g[f.test].y.push_back(f.line.gamma);
    l[f.test].x.push_back(f.beta);
    l[f.test].y.push_back(f.line.lambda);
  }
  std::vector<GroupSeries> gs, ls;
  for (auto& [k, v] : g) gs.push_back(v);
  for (auto& [k, v] : l) ls.push_back(v);
  out.push_back(monotone_check("CSL intercept Γ increases with beta", "per test, over the fitted β", gs, true));
  out.push_back(monotone_check("CSL slope λ increases with beta", "per test, over the fitted β", ls, true));
}

// ζ_c: at fixed β the strength increases with ζ_c.
void zeta_c_check(const std::vector<RunInfo>& runs, std::vector<TrendCheck>& out) {
  std::map<std::string, GroupSeries> g;
  for (const auto& r : runs) {
    if (!r.standard_variant() || !r.has_shear() || r.test != "ctc") continue;
    const std::string key = fmt::format("{} b={:g} s3={:g}kPa", r.sample, r.beta, r.sigma3_Pa / 1000.0);
    g[key].group = key;
    g[key].x.push_back(r.zeta_c);
    g[key].y.push_back(run_strength(r).peak_phi_deg);
  }
  std::vector<GroupSeries> gs;
  for (auto& [k, v] : g) gs.push_back(v);
  out.push_back(monotone_check("at fixed beta the strength increases with zeta_c",
                               "CTC, per (sample, β, σ3), peak φ strictly increasing in ζ_c", gs, true));
}

// The role of twisting: removing a resistance lowers the strength.
void twisting_checks(const std::vector<RunInfo>& runs, std::vector<TrendCheck>& out) {
  // variant -> peak φ, in the first CTC set that has "rolling only" etc., at the common ζ_c
  // (the variants are compared with the reference run of the same ζ_c, not a crushing run)
  std::map<std::string, double> peak;
  const double zc = common_zeta_c(runs);
  std::string where;
  for (const auto& r : runs)
    if (r.test == "ctc" && !r.standard_variant() && r.has_shear() && where.empty())
      where = fmt::format("{} b={:g} s3={:g}", r.sample, r.beta, r.sigma3_Pa);
  for (const auto& r : runs)
    if (r.test == "ctc" && r.has_shear() && same_value(r.zeta_c, zc) &&
        fmt::format("{} b={:g} s3={:g}", r.sample, r.beta, r.sigma3_Pa) == where &&
        !peak.contains(variant_name(r)))
      peak[variant_name(r)] = run_strength(r).peak_phi_deg;
  auto has = [&](const char* v) { return peak.contains(v); };
  TrendCheck a{"removing either resistance lowers strength",
               "peak φ(rolling only) and peak φ(twisting only) < peak φ(rolling+twisting)", "n/a",
               "runs missing"};
  if (has("rolling+twisting") && (has("rolling only") || has("twisting only"))) {
    bool ok = true;
    for (const char* v : {"rolling only", "twisting only"})
      if (has(v) && !(peak[v] < peak["rolling+twisting"])) ok = false;
    a.verdict = ok ? "yes" : "no";
    a.evidence = where;
  }
  out.push_back(a);
  TrendCheck b{"removing rolling lowers strength more than removing twisting",
               "peak φ(twisting only) < peak φ(rolling only)", "n/a", "runs missing"};
  if (has("rolling only") && has("twisting only")) {
    b.verdict = peak["twisting only"] < peak["rolling only"] ? "yes" : "no";
    b.evidence = fmt::format("{:.2f}° vs {:.2f}°", peak["twisting only"], peak["rolling only"]);
  }
  out.push_back(b);
}

// Energy: sliding dissipates most, damping least, nearly all work dissipated at the end.
void energy_checks(const std::vector<Row>& rows, std::vector<TrendCheck>& out) {
  std::size_t n = 0, most = 0, least = 0, nearly = 0;
  for (const auto& r : rows) {
    const auto& t = r.run->shear;
    const double Ds = t.numbers("D_s").back(), Dr = t.numbers("D_r").back(),
                 Dt = t.numbers("D_t").back(), Dd = t.numbers("D_damp").back(),
                 Dv = t.numbers("D_visc").back(), W = t.numbers("W").back();
    if (!(W > 0.0)) continue;
    ++n;
    // The plastic mechanisms the run has: rolling and twisting only with β > 0 and the
    // resistance on (at β = 0 their caps are zero, so D_r = D_t = 0 by construction and say
    // nothing of how much the damping dissipates).
    const bool shaped = r.run->beta > 0.0;
    std::vector<double> plastic{Ds};
    if (shaped && r.run->rolling) plastic.push_back(Dr);
    if (shaped && r.run->twisting) plastic.push_back(Dt);
    if (Ds >= std::max(*std::max_element(plastic.begin(), plastic.end()), Dd)) ++most;
    if (Dd <= *std::min_element(plastic.begin(), plastic.end())) ++least;
    if ((Ds + Dr + Dt + Dd + Dv) / W > 0.9) ++nearly;
  }
  auto v = [n](std::size_t ok) { return n == 0 ? "n/a" : (ok == n ? "yes" : (ok == 0 ? "no" : "partly")); };
  out.push_back({"tangential sliding dissipates the most",
                 "D_s ≥ D_r, D_t, D_damp at the end (D_r, D_t where β > 0)",
                 v(most), fmt::format("{} of {} runs", most, n)});
  out.push_back({"local damping dissipates the least",
                 "D_damp ≤ D_s, D_r, D_t at the end (D_r, D_t where β > 0)",
                 v(least), fmt::format("{} of {} runs", least, n)});
  out.push_back({"nearly all boundary work dissipated at the end", "D_total / W > 0.9 at the end",
                 v(nearly), fmt::format("{} of {} runs", nearly, n)});
}

}  // namespace

std::vector<TrendCheck> trend_checks(const std::vector<RunInfo>& runs) {
  std::vector<TrendCheck> out;
  const auto rows = rows_of(matrix_runs(runs, ""));
  shape_checks(rows, out);
  beta_checks(rows, out);
  psc_check(rows, out);
  csl_checks(rows, out);
  zeta_c_check(runs, out);
  twisting_checks(runs, out);
  energy_checks(rows, out);
  return out;
}
}  // namespace granlab::analysis
