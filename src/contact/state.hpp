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

// The history's 10 values, each named once, in a fixed order: f(value) for F_s (x, y, z), M_r
// (x, y, z), M_t, n (x, y, z) — for tables that store them value by value (const or not).
template <class State, class F>
[[gnu::always_inline]] inline void for_each_state_value(State& s, F&& f) {
  f(s.F_s.x);
  f(s.F_s.y);
  f(s.F_s.z);
  f(s.M_r.x);
  f(s.M_r.y);
  f(s.M_r.z);
  f(s.M_t);
  f(s.n.x);
  f(s.n.y);
  f(s.n.z);
}
inline constexpr int kStateValues = 10;

}  // namespace granlab::contact
