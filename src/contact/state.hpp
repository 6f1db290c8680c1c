#pragma once
// Per-contact history (MercuryDPM: kept apart from the parameters). Discarded when the
// contact opens. 10 doubles: small enough to live in a persistent contact table.

#include "core/lanes.hpp"
#include "core/vec3.hpp"

namespace granlab::contact {

// S: double for one contact, or a pack of lanes (core/lanes.hpp) for several at once.
template <class S>
struct BasicContactState {
  VecOf<S> F_s;          // stored elastic tangential force on i, in the tangent plane [N]
  VecOf<S> M_r;          // stored elastic rolling moment on i, in the tangent plane [N m]
  S M_t{0.0};  // stored elastic twisting moment on i about n, signed [N m]
  VecOf<S> n;            // the normal of the previous evaluation (zero vector: new contact)
};
using ContactState = BasicContactState<double>;

}  // namespace granlab::contact
