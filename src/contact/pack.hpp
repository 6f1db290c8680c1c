#pragma once
// The contact law's structs for W contacts at once (core/pack.hpp): loading lanes from W
// entries of arrays of whole structs and taking lane l back out (the law's pack tests use
// them; the engine's pair table keeps its per-step values in blocks of W instead and loads
// them whole: engine/lane_columns.hpp).

#include <cstdint>

#include "contact/law.hpp"
#include "contact/params.hpp"
#include "contact/state.hpp"
#include "core/pack.hpp"

namespace granlab::contact {

// The law's parameters of entries k[0..W-1] (params.hpp): the springs, and the dashpots when
// Dashpots (else left zero: the law without dashpots does not read them).
template <int W, bool Dashpots>
[[gnu::always_inline]] inline BasicContactParams<Pack<W>> load_params(const ContactParams* p,
                                                                    const std::uint32_t* k) {
  BasicContactParams<Pack<W>> q;
  for_each_spring_param([&](auto field) {
    field(q) = Pack<W>::from_lanes([&](int l) { return field(p[k[l]]); });
  });
  if constexpr (Dashpots)
    for_each_dashpot_param([&](auto field) {
      field(q) = Pack<W>::from_lanes([&](int l) { return field(p[k[l]]); });
    });
  return q;
}

// The histories of table entries k[0..W-1], and lane l of a pack of histories.
template <int W>
[[gnu::always_inline]] inline BasicContactState<Pack<W>> load_state(const ContactState* s,
                                                                  const std::uint32_t* k) {
  using S = ContactState;
  return {gather<W>(s, k, &S::F_s), gather<W>(s, k, &S::M_r), gather<W>(s, k, &S::M_t),
          gather<W>(s, k, &S::n)};
}
template <int W>
[[gnu::always_inline]] inline ContactState state_lane(const BasicContactState<Pack<W>>& q, int l) {
  return {granlab::lane(q.F_s, l), granlab::lane(q.M_r, l), granlab::lane(q.M_t, l),
          granlab::lane(q.n, l)};
}
template <int W>
[[gnu::always_inline]] inline Dissipation dissipation_lane(const BasicDissipation<Pack<W>>& q, int l) {
  return {granlab::lane(q.D_s, l), granlab::lane(q.D_r, l),
          granlab::lane(q.D_t, l), granlab::lane(q.D_visc, l)};
}

}  // namespace granlab::contact
