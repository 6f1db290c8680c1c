#pragma once
// What the measurements need to know about one particle–particle contact. Plain data, so that
// measurements/ depends on nothing but core and is tested without an engine: the lab fills it
// from the engine's own view of a contact (lab::contact_views from engine::ContactView:
// i = index_i, j = index_j, point = contact_point, normal, force = force_i, the three ratios;
// wall contacts left out). The ratios are the engine's: value / cap, 0 where the cap is 0 (the
// law then holds the value at 0 as well).

#include <cstdint>

#include "core/vec3.hpp"

namespace granlab::measurements {

struct MeasuredContact {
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

constexpr bool at_sliding_limit(const MeasuredContact& c) { return c.sliding_ratio > kLimitRatio; }
constexpr bool at_rolling_limit(const MeasuredContact& c) { return c.rolling_ratio > kLimitRatio; }
constexpr bool at_twisting_limit(const MeasuredContact& c) { return c.twisting_ratio > kLimitRatio; }

}  // namespace granlab::measurements
