#include "measurements/inertial_number.hpp"

#include <cmath>
#include <limits>

namespace granlab::measurements {

double inertial_number(double strain_rate_per_s, double mean_diameter_m, double density_kg_m3,
                       double mean_stress_Pa) {
  if (!(mean_stress_Pa > 0.0)) return std::numeric_limits<double>::infinity();
  // I = ε̇ d̄ √(ρ/p) (docs/measurements.md, "Inertial number")
  return std::abs(strain_rate_per_s) * mean_diameter_m * std::sqrt(density_kg_m3 / mean_stress_Pa);
}

}  // namespace granlab::measurements
