#pragma once
// The contact law's structs for four contacts at once (core/pack4.hpp): loading lanes from
// four entries of a contact table and storing them back. Used by the engine's force loop to
// run the one law of law.hpp on packs of four touching contacts.

#include <cstdint>

#include "contact/law.hpp"
#include "contact/params.hpp"
#include "contact/state.hpp"
#include "core/pack4.hpp"

namespace granlab::contact {

// The parameters of table entries k[0..3].
[[gnu::always_inline]] inline BasicContactParams<Pack4> load_params4(const ContactParams* p,
                                                                    const std::uint32_t* k) {
  using P = ContactParams;
  BasicContactParams<Pack4> q;
  q.r_bar = gather4(p, k, &P::r_bar);
  q.R = gather4(p, k, &P::R);
  q.K_n = gather4(p, k, &P::K_n);
  q.K_s = gather4(p, k, &P::K_s);
  q.K_r = gather4(p, k, &P::K_r);
  q.K_t = gather4(p, k, &P::K_t);
  q.mu = gather4(p, k, &P::mu);
  q.roll_cap_per_Fn = gather4(p, k, &P::roll_cap_per_Fn);
  q.twist_cap_per_Fn = gather4(p, k, &P::twist_cap_per_Fn);
  q.c_n = gather4(p, k, &P::c_n);
  q.c_s = gather4(p, k, &P::c_s);
  q.c_r = gather4(p, k, &P::c_r);
  q.c_t = gather4(p, k, &P::c_t);
  return q;
}

// The histories of table entries k[0..3], and lane l of a pack of histories.
[[gnu::always_inline]] inline BasicContactState<Pack4> load_state4(const ContactState* s,
                                                                  const std::uint32_t* k) {
  using S = ContactState;
  return {gather4(s, k, &S::F_s), gather4(s, k, &S::M_r), gather4(s, k, &S::M_t),
          gather4(s, k, &S::n)};
}
[[gnu::always_inline]] inline ContactState state_lane(const BasicContactState<Pack4>& q, int l) {
  return {granlab::lane(q.F_s, l), granlab::lane(q.M_r, l), granlab::lane(q.M_t, l),
          granlab::lane(q.n, l)};
}
[[gnu::always_inline]] inline Dissipation dissipation_lane(const BasicDissipation<Pack4>& q, int l) {
  return {granlab::lane(q.D_s, l), granlab::lane(q.D_r, l),
          granlab::lane(q.D_t, l), granlab::lane(q.D_visc, l)};
}

}  // namespace granlab::contact
