#include "lab/psd.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>
#include <string>

#include "core/error.hpp"
#include "core/format.hpp"

namespace granlab::lab {

namespace {


[[noreturn]] void row_error(std::size_t row, const std::string& what) {
  throw Error("psd table row " + std::to_string(row + 1) + ": " + what);
}

}  // namespace

Psd::Psd() = default;

Psd Psd::uniform_by_number(double d_min_m, double d_max_m) {
  if (!(d_min_m > 0.0) || !std::isfinite(d_min_m)) {
    throw Error("psd d_min = " + format_g(d_min_m) + " m: must be a finite diameter > 0");
  }
  if (!(d_max_m >= d_min_m) || !std::isfinite(d_max_m)) {
    throw Error("psd d_max = " + format_g(d_max_m) + " m: must be finite and >= d_min = " + format_g(d_min_m) +
                " m");
  }
  Psd psd;
  psd.d_min_m_ = d_min_m;
  psd.d_max_m_ = d_max_m;
  return psd;
}

Psd Psd::from_table(std::vector<PsdRow> rows) {
  if (rows.size() < 2) {
    throw Error("psd table: " + std::to_string(rows.size()) +
                " row(s) given, at least 2 (diameter, % finer) rows are needed");
  }
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const PsdRow& r = rows[k];
    if (!(r.diameter_m > 0.0) || !std::isfinite(r.diameter_m)) {
      row_error(k, "diameter " + format_g(r.diameter_m) + " m must be finite and > 0");
    }
    if (!(r.percent_finer >= 0.0 && r.percent_finer <= 100.0)) {
      row_error(k, "% finer " + format_g(r.percent_finer) + " is outside 0–100");
    }
    if (k > 0) {
      if (!(r.diameter_m > rows[k - 1].diameter_m)) {
        row_error(k, "diameter " + format_g(r.diameter_m) + " m must be larger than the previous row's " +
                         format_g(rows[k - 1].diameter_m) + " m (diameters strictly increasing)");
      }
      if (r.percent_finer < rows[k - 1].percent_finer) {
        row_error(k, "% finer " + format_g(r.percent_finer) + " is below the previous row's " +
                         format_g(rows[k - 1].percent_finer) + " (% finer must not decrease)");
      }
    }
  }
  if (rows.front().percent_finer != 0.0) {
    row_error(0, "% finer " + format_g(rows.front().percent_finer) +
                     " must be 0 (the first row is the smallest diameter of the set)");
  }
  if (rows.back().percent_finer != 100.0) {
    row_error(rows.size() - 1, "% finer " + format_g(rows.back().percent_finer) +
                                   " must be 100 (the last row is the largest diameter)");
  }

  Psd psd;
  psd.d_min_m_ = rows.front().diameter_m;
  psd.d_max_m_ = rows.back().diameter_m;
  // Number weight of interval k: ∫_a^b (ΔF/Δd) d⁻³ dd = (ΔF/Δd) (a⁻² − b⁻²)/2 (mass density
  // ΔF/Δd constant in the interval because F is linear in d; number density = mass / d³).
  double total = 0.0;
  psd.cumulative_number_.reserve(rows.size() - 1);
  for (std::size_t k = 0; k + 1 < rows.size(); ++k) {
    const double a = rows[k].diameter_m;
    const double b = rows[k + 1].diameter_m;
    const double dF = (rows[k + 1].percent_finer - rows[k].percent_finer) / 100.0;
    total += dF / (b - a) * 0.5 * (1.0 / (a * a) - 1.0 / (b * b));
    psd.cumulative_number_.push_back(total);
  }
  psd.rows_ = std::move(rows);
  return psd;
}

double Psd::sample(Rng& rng) const {
  if (rows_.empty()) return uniform(rng, d_min_m_, d_max_m_);
  // Pick the interval by its number weight, then d within it from the CDF of n ∝ d⁻³:
  // (a⁻² − d⁻²)/(a⁻² − b⁻²) = u  ⇒  d = (a⁻² − u (a⁻² − b⁻²))^(−1/2).
  const double u1 = uniform01(rng) * cumulative_number_.back();
  const auto it = std::upper_bound(cumulative_number_.begin(), cumulative_number_.end(), u1);
  const std::size_t k = std::min<std::size_t>(
      static_cast<std::size_t>(it - cumulative_number_.begin()), cumulative_number_.size() - 1);
  const double a = rows_[k].diameter_m;
  const double b = rows_[k + 1].diameter_m;
  const double ia2 = 1.0 / (a * a);
  const double ib2 = 1.0 / (b * b);
  const double u2 = uniform01(rng);
  const double d = 1.0 / std::sqrt(ia2 - u2 * (ia2 - ib2));
  return std::clamp(d, a, b);
}

std::vector<double> generate_diameters(const Psd& psd, std::size_t count, std::uint64_t seed) {
  Rng rng(seed);
  std::vector<double> d(count);
  for (double& v : d) v = psd.sample(rng);
  return d;
}

double mass_quantile_diameter(std::span<const double> diameters_m, double percent) {
  if (diameters_m.empty()) throw Error("gradation: the particle set is empty");
  if (!(percent > 0.0 && percent <= 100.0)) {
    throw Error("gradation: percentile " + format_g(percent) + " is outside (0, 100]");
  }
  std::vector<double> d(diameters_m.begin(), diameters_m.end());
  std::sort(d.begin(), d.end());
  double total = 0.0;
  for (double v : d) total += v * v * v;
  const double target = percent / 100.0 * total;
  double cum = 0.0;
  for (double v : d) {
    cum += v * v * v;
    if (cum >= target) return v;
  }
  return d.back();  // rounding: cum fell short of total by an ulp
}

Gradation gradation(std::span<const double> diameters_m) {
  Gradation gr;
  gr.d10_m = mass_quantile_diameter(diameters_m, 10.0);
  gr.d50_m = mass_quantile_diameter(diameters_m, 50.0);
  gr.d60_m = mass_quantile_diameter(diameters_m, 60.0);
  gr.cu = gr.d60_m / gr.d10_m;
  return gr;
}

std::vector<PsdRow> percent_finer_curve(std::span<const double> diameters_m,
                                        std::span<const double> sieve_diameters_m) {
  if (diameters_m.empty()) throw Error("gradation: the particle set is empty");
  std::vector<double> d(diameters_m.begin(), diameters_m.end());
  std::sort(d.begin(), d.end());
  std::vector<double> cum(d.size());
  double total = 0.0;
  for (std::size_t k = 0; k < d.size(); ++k) {
    total += d[k] * d[k] * d[k];
    cum[k] = total;
  }
  std::vector<PsdRow> curve;
  curve.reserve(sieve_diameters_m.size());
  for (double s : sieve_diameters_m) {
    const auto it = std::upper_bound(d.begin(), d.end(), s);  // first d > s
    const std::size_t n = static_cast<std::size_t>(it - d.begin());
    curve.push_back({s, n == 0 ? 0.0 : 100.0 * cum[n - 1] / total});
  }
  return curve;
}

double psd_percent_finer(const Psd& psd, double d_m) {
  if (d_m <= psd.d_min_m()) return 0.0;
  if (d_m >= psd.d_max_m()) return 100.0;
  if (!psd.is_table()) {
    const double a4 = std::pow(psd.d_min_m(), 4);
    const double b4 = std::pow(psd.d_max_m(), 4);
    return 100.0 * (std::pow(d_m, 4) - a4) / (b4 - a4);
  }
  const auto& rows = psd.rows();
  std::size_t k = 1;
  while (rows[k].diameter_m < d_m) ++k;
  const PsdRow& lo = rows[k - 1];
  const PsdRow& hi = rows[k];
  return lo.percent_finer +
         (hi.percent_finer - lo.percent_finer) * (d_m - lo.diameter_m) /
             (hi.diameter_m - lo.diameter_m);
}

}  // namespace granlab::lab
