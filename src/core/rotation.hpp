#pragma once
// Rotations of vectors: Rodrigues' formula and the minimal rotation between two unit vectors.

#include <cmath>
#include <numbers>

#include "core/vec3.hpp"

namespace granlab {

// Rotate v about the unit axis k by the angle phi [rad] (Rodrigues' formula, right-handed).
inline Vec3 rotate_about(const Vec3& v, const Vec3& k, double phi) {
  const double c = std::cos(phi), s = std::sin(phi);
  return v * c + cross(k, v) * s + k * (dot(k, v) * (1.0 - c));
}

// Rotate v by the smallest rotation that takes the unit vector a onto the unit vector b
// (axis a × b). For a == b it returns v; for a == −b (no unique minimal rotation) it rotates
// by π about an axis normal to a.
inline Vec3 rotate_minimal(const Vec3& v, const Vec3& a, const Vec3& b) {
  const Vec3 axis = cross(a, b);
  const double s = norm(axis);  // sin of the angle
  const double c = dot(a, b);   // cos of the angle
  if (s < 1e-300) {
    if (c > 0.0) return v;
    // Antiparallel: pick any axis normal to a.
    Vec3 t = std::abs(a.x) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
    const Vec3 k = tangential_part(t, a) / norm(tangential_part(t, a));
    return rotate_about(v, k, std::numbers::pi);
  }
  const Vec3 k = axis / s;
  // Rodrigues with cos = c and sin = s given directly (no trigonometry).
  return v * c + cross(k, v) * s + k * (dot(k, v) * (1.0 - c));
}

}  // namespace granlab
