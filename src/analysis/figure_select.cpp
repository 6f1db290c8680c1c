#include "analysis/figure_select.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>

namespace granlab::analysis {

bool same_value(double a, double b) { return std::abs(a - b) <= 1e-9 * (1.0 + std::abs(a)); }

double common_zeta_c(const std::vector<RunInfo>& runs) {
  std::vector<double> z;
  for (const auto& r : runs)
    if (r.standard_variant() && std::isfinite(r.zeta_c)) z.push_back(r.zeta_c);
  if (z.empty()) return std::nan("");
  std::sort(z.begin(), z.end());
  double best = z.front();
  std::size_t best_n = 0;
  for (std::size_t k = 0; k < z.size();) {
    std::size_t j = k;
    while (j < z.size() && same_value(z[j], z[k])) ++j;
    if (j - k > best_n) {
      best_n = j - k;
      best = z[k];
    }
    k = j;
  }
  return best;
}

RunList matrix_runs(const std::vector<RunInfo>& runs, const std::string& test) {
  const double zc = common_zeta_c(runs);
  RunList out;
  for (const auto& r : runs)
    if (r.standard_variant() && same_value(r.zeta_c, zc) && (test.empty() || r.test == test))
      out.push_back(&r);
  return out;
}

std::vector<double> distinct(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  std::vector<double> out;
  for (double v : values)
    if (out.empty() || !same_value(out.back(), v)) out.push_back(v);
  return out;
}

std::vector<double> nearest_values(const std::vector<double>& present,
                                   const std::vector<double>& targets) {
  std::vector<double> out;
  const auto values = distinct(present);
  for (double t : targets) {
    if (values.empty()) break;
    double best = values.front();
    for (double v : values)
      if (std::abs(v - t) < std::abs(best - t)) best = v;
    if (std::none_of(out.begin(), out.end(), [best](double v) { return same_value(v, best); }))
      out.push_back(best);
  }
  return out;
}

const RunInfo* representative(const RunList& candidates) {
  const RunInfo* best = nullptr;
  std::vector<RunInfo> copies;
  for (const RunInfo* r : candidates) copies.push_back(*r);
  const double zc = common_zeta_c(copies);  // the standard runs' ζ_c, not a crushing variant's
  auto key = [zc](const RunInfo* r) {
    return std::make_tuple(r->standard_variant() ? 0 : 1, same_value(r->zeta_c, zc) ? 0 : 1,
                           r->sample == "dense" ? 0 : 1,
                           std::abs(std::log(r->sigma3_Pa / 1e5)), std::abs(r->beta - 0.3),
                           r->name);
  };
  for (const RunInfo* r : candidates)
    if (!best || key(r) < key(best)) best = r;
  return best;
}

std::string variant_name(const RunInfo& r) {
  if (r.rolling && r.twisting) return r.equal_stiffness ? "Kr=Kt" : "rolling+twisting";
  if (r.rolling) return "rolling only";
  if (r.twisting) return "twisting only";
  return "none";
}

}  // namespace granlab::analysis
