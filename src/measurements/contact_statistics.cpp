#include "measurements/contact_statistics.hpp"

#include <algorithm>
#include <limits>

namespace granlab::measurements {

LimitFractions limit_fractions(std::span<const MeasuredContact> contacts) {
  LimitFractions f;
  f.contacts = contacts.size();
  if (contacts.empty()) return f;
  std::size_t s = 0, r = 0, t = 0;
  for (const MeasuredContact& c : contacts) {
    if (at_sliding_limit(c)) ++s;
    if (at_rolling_limit(c)) ++r;
    if (at_twisting_limit(c)) ++t;
  }
  const double n = static_cast<double>(contacts.size());
  f.sliding = static_cast<double>(s) / n;
  f.rolling = static_cast<double>(r) / n;
  f.twisting = static_cast<double>(t) / n;
  return f;
}

namespace {

double ratio_of_means(double sum_unbalanced, std::size_t n_particles, double sum_contact,
                      std::size_t n_contacts) {
  const double mean_u = n_particles > 0 ? sum_unbalanced / static_cast<double>(n_particles) : 0.0;
  const double mean_c = n_contacts > 0 ? sum_contact / static_cast<double>(n_contacts) : 0.0;
  if (mean_c > 0.0) return mean_u / mean_c;
  return mean_u > 0.0 ? std::numeric_limits<double>::infinity() : 0.0;
}

double sum_of_norms(std::span<const Vec3> forces_N) {
  double s = 0.0;
  for (const Vec3& f : forces_N) s += norm(f);
  return s;
}

}  // namespace

double unbalanced_force_ratio(std::span<const Vec3> unbalanced_forces_N,
                              std::span<const MeasuredContact> contacts) {
  double sc = 0.0;
  for (const MeasuredContact& c : contacts) sc += norm(c.force);
  return ratio_of_means(sum_of_norms(unbalanced_forces_N), unbalanced_forces_N.size(), sc,
                        contacts.size());
}

double unbalanced_force_ratio(std::span<const Vec3> unbalanced_forces_N,
                              std::span<const Vec3> contact_forces_N) {
  return ratio_of_means(sum_of_norms(unbalanced_forces_N), unbalanced_forces_N.size(),
                        sum_of_norms(contact_forces_N), contact_forces_N.size());
}

double unbalanced_force_ratio(std::span<const Vec3> unbalanced_forces_N,
                              std::span<const Vec3> contact_forces_N, double reference_force_N) {
  const double su = sum_of_norms(unbalanced_forces_N), sc = sum_of_norms(contact_forces_N);
  const auto np = static_cast<double>(std::max<std::size_t>(unbalanced_forces_N.size(), 1));
  const auto nc = static_cast<double>(std::max<std::size_t>(contact_forces_N.size(), 1));
  return (su / np) / std::max(sc / nc, reference_force_N);
}

}  // namespace granlab::measurements
