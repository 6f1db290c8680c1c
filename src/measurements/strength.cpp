#include "measurements/strength.hpp"

#include <algorithm>
#include <sstream>
#include <string>

#include "core/error.hpp"

namespace granlab::measurements {

namespace {

void check_series(std::span<const double> strain, std::span<const double> values, double window) {
  if (strain.empty() || strain.size() != values.size()) {
    throw Error("strength: strain series (" + std::to_string(strain.size()) +
                " samples) and value series (" + std::to_string(values.size()) +
                " samples) must be non-empty and of equal length");
  }
  if (!(window >= 0.0)) {
    std::ostringstream s;
    s << "strength: final strain window " << window << " must be >= 0";
    throw Error(s.str());
  }
}

}  // namespace

double final_window_mean(std::span<const double> strain, std::span<const double> values,
                         double window) {
  check_series(strain, values, window);
  const double start = *std::max_element(strain.begin(), strain.end()) - window;
  double sum = 0.0;
  std::size_t n = 0;
  for (std::size_t k = 0; k < strain.size(); ++k) {
    if (strain[k] >= start) {
      sum += values[k];
      ++n;
    }
  }
  return sum / static_cast<double>(n);  // n >= 1: the maximum-strain sample is always in
}

Strength strength(std::span<const double> strain, std::span<const double> phi_m_deg,
                  double window) {
  check_series(strain, phi_m_deg, window);
  Strength s;
  const auto peak = std::max_element(phi_m_deg.begin(), phi_m_deg.end());
  s.peak_phi_deg = *peak;
  s.strain_at_peak = strain[static_cast<std::size_t>(peak - phi_m_deg.begin())];
  s.residual_phi_deg = final_window_mean(strain, phi_m_deg, window);
  const double start = *std::max_element(strain.begin(), strain.end()) - window;
  s.residual_samples = static_cast<std::size_t>(
      std::count_if(strain.begin(), strain.end(), [&](double e) { return e >= start; }));
  return s;
}

}  // namespace granlab::measurements
