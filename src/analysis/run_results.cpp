#include "analysis/run_results.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "measurements/strength.hpp"

namespace granlab::analysis {

namespace {
double required(const RunInfo& run, double value, const char* key) {
  if (!std::isnan(value)) return value;
  throw Error(fmt::format("run {}: no shear rows in history.csv and no '{}' in summary.json",
                          run.name, key));
}
}  // namespace

RunStrength run_strength(const RunInfo& run) {
  RunStrength s;
  if (run.has_shear()) {
    const auto eps = run.shear.numbers("eps_1");
    const auto phi = run.shear.numbers("phi_m_deg");
    const auto st = measurements::strength(eps, phi);
    s.peak_phi_deg = st.peak_phi_deg;
    s.strain_at_peak = st.strain_at_peak;
    s.residual_phi_deg = st.residual_phi_deg;
    s.from_history = true;
    return s;
  }
  s.peak_phi_deg = required(run, run.summary.peak_phi_deg, "peak_phi_deg");
  s.strain_at_peak = required(run, run.summary.strain_at_peak, "strain_at_peak");
  s.residual_phi_deg = required(run, run.summary.residual_phi_deg, "residual_phi_deg");
  return s;
}

RunCriticalState run_critical_state(const RunInfo& run) {
  RunCriticalState c;
  c.e_start = std::nan("");
  if (run.has_shear()) {
    const auto eps = run.shear.numbers("eps_1");
    c.q_Pa = measurements::final_window_mean(eps, run.shear.numbers("q"));
    c.p_Pa = measurements::final_window_mean(eps, run.shear.numbers("p"));
    const auto e = run.shear.numbers("e");
    c.e = measurements::final_window_mean(eps, e);
    c.CN = measurements::final_window_mean(eps, run.shear.numbers("CN"));
    c.e_start = e.front();
    c.from_history = true;
    return c;
  }
  c.q_Pa = required(run, run.summary.q_cs, "q_cs");
  c.p_Pa = required(run, run.summary.p_cs, "p_cs");
  c.e = required(run, run.summary.e_cs, "e_cs");
  c.CN = required(run, run.summary.CN_cs, "CN_cs");
  return c;
}

std::vector<CslFit> fit_csl_groups(const std::vector<CsGroupPoint>& points) {
  std::vector<CsGroupPoint> sorted = points;
  std::stable_sort(sorted.begin(), sorted.end(), [](const auto& a, const auto& b) {
    return a.test != b.test ? a.test < b.test : a.beta < b.beta - 1e-9;
  });
  std::vector<CslFit> fits;
  std::size_t k = 0;
  while (k < sorted.size()) {
    std::size_t end = k;
    std::vector<measurements::CriticalStatePoint> group;
    std::vector<double> sigma3s;
    while (end < sorted.size() && sorted[end].test == sorted[k].test &&
           std::abs(sorted[end].beta - sorted[k].beta) <= 1e-9) {
      group.push_back({sorted[end].p_Pa, sorted[end].e});
      const double s3 = sorted[end].sigma3_Pa;
      if (std::none_of(sigma3s.begin(), sigma3s.end(), [s3](double v) {
            return std::abs(v - s3) <= 1e-6 * std::max(std::abs(v), std::abs(s3));
          }))
        sigma3s.push_back(s3);
      ++end;
    }
    CslFit f;
    f.test = sorted[k].test;
    f.beta = sorted[k].beta;
    f.points = group.size();
    f.sigma3_values = sigma3s.size();
    if (f.sigma3_values >= 2) {
      f.line = measurements::fit_critical_state_line(group);
      f.fitted = true;
    }
    fits.push_back(f);
    k = end;
  }
  return fits;
}

}  // namespace granlab::analysis
