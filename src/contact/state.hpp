#pragma once
// Per-contact history (MercuryDPM: kept apart from the parameters). Discarded when the
// contact opens. 10 doubles: small enough to live in a persistent contact table.

#include "core/vec3.hpp"

namespace granlab::contact {

struct ContactState {
  Vec3 F_s;          // stored elastic tangential force on i, in the tangent plane [N]
  Vec3 M_r;          // stored elastic rolling moment on i, in the tangent plane [N m]
  double M_t = 0.0;  // stored elastic twisting moment on i about n, signed [N m]
  Vec3 n;            // the normal of the previous evaluation (zero vector: new contact)
};

}  // namespace granlab::contact
