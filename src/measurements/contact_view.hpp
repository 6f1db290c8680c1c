#pragma once
// What the measurements need to know about one particle–particle contact. Plain data: the
// engine fills it from its own contact table (engine::ContactView: i = index_i, j = index_j,
// point = contact_point, normal, force = force_i, the three ratios; wall contacts left out).

#include <cstdint>

#include "core/vec3.hpp"

namespace granlab::measurements {

struct ContactView {
  std::uint32_t i = 0;  // first particle index
  std::uint32_t j = 0;  // second particle index (i != j; each touching pair listed once)
  Vec3 point;           // contact point [m]
  Vec3 normal;          // unit contact normal (either sense: the fabric counts n and −n)
  Vec3 force;           // total contact force on i, F_n n + F_s [N] (used for its norm)
  // Mobilisation ratios (value / cap) of the caps of Table 1 (docs/contact-model.md, "Parameters"):
  double sliding_ratio = 0.0;   // |F_s| / (μ F_n)
  double rolling_ratio = 0.0;   // |M_r| / (ζ_c F_n R / 4)
  double twisting_ratio = 0.0;  // |M_t| / (0.65 μ F_n R)
};

// A contact is "at the limit" when its ratio exceeds 0.99 of the cap (docs/measurements.md,
// "Limit fractions").
inline constexpr double kLimitRatio = 0.99;

// value / cap, with a zero cap (μ = 0, β = 0 or F_n = 0) read as 0 when the value is 0 too
// (nothing is mobilised) and as 1 (at the limit) when it is not.
constexpr double mobilisation_ratio(double value_abs, double cap) {
  if (cap > 0.0) return value_abs / cap;
  return value_abs > 0.0 ? 1.0 : 0.0;
}

constexpr bool at_sliding_limit(const ContactView& c) { return c.sliding_ratio > kLimitRatio; }
constexpr bool at_rolling_limit(const ContactView& c) { return c.rolling_ratio > kLimitRatio; }
constexpr bool at_twisting_limit(const ContactView& c) { return c.twisting_ratio > kLimitRatio; }

}  // namespace granlab::measurements
