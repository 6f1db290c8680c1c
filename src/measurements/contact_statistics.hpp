#pragma once
// Contact statistics: fractions of contacts at the sliding, rolling and twisting limits, and the
// unbalanced-force ratio used as the equilibrium criterion (docs/measurements.md, "Limit
// fractions" and "Unbalanced-force ratio").

#include <cstddef>
#include <span>

#include "core/vec3.hpp"
#include "measurements/measured_contact.hpp"

namespace granlab::measurements {

struct LimitFractions {
  std::size_t contacts = 0;
  double sliding = 0.0;   // share of contacts with sliding_ratio > 0.99 (0 if no contact)
  double rolling = 0.0;   // share with rolling_ratio > 0.99
  double twisting = 0.0;  // share with twisting_ratio > 0.99
};
LimitFractions limit_fractions(std::span<const MeasuredContact> contacts);

// Unbalanced-force ratio = (mean over particles of |F_unbalanced|) / (mean over contacts of
// |F_contact|), F_unbalanced being the resultant of all forces on a particle. 0 when both
// means are 0 (nothing moves, nothing touches); +∞ when only the contact mean is 0.
double unbalanced_force_ratio(std::span<const Vec3> unbalanced_forces_N,
                              std::span<const MeasuredContact> contacts);
double unbalanced_force_ratio(std::span<const Vec3> unbalanced_forces_N,
                              std::span<const Vec3> contact_forces_N);
// The same, relative to a force scale that cannot vanish: (mean |F_unbalanced|) /
// max(mean |F_contact|, reference_force_N), reference_force_N > 0 (e.g. σ d̄², the contact
// force of a packing under the stress σ that a stage works at). An assembly whose contacts
// carry next to nothing is then judged by how large its unbalanced forces are on the stage's
// scale, not by a ratio of two vanishing numbers.
double unbalanced_force_ratio(std::span<const Vec3> unbalanced_forces_N,
                              std::span<const Vec3> contact_forces_N, double reference_force_N);

}  // namespace granlab::measurements
