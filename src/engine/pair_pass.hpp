#pragma once
// What the pair pass does to one entry k of the pair table (forces.cpp runs it over the table):
// the gap test, the contact bookkeeping (a contact that opened loses its history, a new one
// gets its parameters once), and the contact law (src/contact) for one touching contact or for
// W of them at once on packs of W lanes (core/pack.hpp), which gives each contact the bits of
// the one-contact law; and pair_range, the loop over a range of the table. Internal to the
// engine; a header so that the pack path can be tested entry by entry against the one-contact
// path (tests/engine/test_pair_pass.cpp).

#include <algorithm>
#include <cstdint>

#include "contact/law.hpp"
#include "contact/motion.hpp"
#include "contact/pack.hpp"
#include "contact/params.hpp"
#include "core/box.hpp"
#include "core/pack.hpp"
#include "engine/contact_table.hpp"
#include "engine/pair_batch.hpp"

namespace granlab::engine {

inline std::uint8_t flags_of(bool sliding, bool rolling, bool twisting) {
  return static_cast<std::uint8_t>((sliding ? kSliding : 0) | (rolling ? kRolling : 0) |
                                   (twisting ? kTwisting : 0));
}

// The gap of one candidate (S = double) or of W consecutive ones (S = Pack<W>): separation d
// from j to i (minimum image), |d|², and whether the spheres overlap.
template <class S>
struct Gap {
  VecOf<S> d;
  S dist2;
  MaskOf<S> touching;
};

// The particles' and the pair table's arrays (raw pointers: the byte stores to the flags
// cannot then alias the vectors' own bookkeeping), with the model and the step. Ledger: the
// law also gives each contact's dissipation; Dashpots: the law's dashpot terms are compiled in.
template <bool Ledger, bool Dashpots>
struct PairPass {
  const Vec3 *x, *v, *w;  // particle positions [m], velocities [m/s], spins [rad/s]
  const double* r;        // radii [m]
  const std::uint32_t *ti, *tj;
  std::uint8_t *active, *flags;
  contact::ContactParams* params;
  HotParams* hot;
  contact::ContactState* state;
  ContactForces* out;
  contact::Dissipation* diss;
  contact::ModelParams model;
  MinimumImage image;
  double dt;                    // [s]
  double max_overlap_fraction;  // of the smaller radius: the blow-up limit

  // --- gap test ---
  Gap<double> gap(std::size_t k) const {
    const std::uint32_t i = ti[k], j = tj[k];
    const Vec3 d = image(x[i] - x[j]);
    const double reach = r[i] + r[j];
    const double dist2 = norm2(d);  // the cheap test first, no sqrt
    return {d, dist2, dist2 < reach * reach};
  }
  // Candidates k .. k+W-1, with the same operations lane by lane.
  template <int W>
  Gap<Pack<W>> gaps(std::size_t k) const {
    const VecPack<W> s = gather<W>(x, ti + k) - gather<W>(x, tj + k);
    const VecPack<W> d{MinimumImage::one(s.x, Pack<W>(image.L.x), Pack<W>(image.half.x)),
                       MinimumImage::one(s.y, Pack<W>(image.L.y), Pack<W>(image.half.y)),
                       MinimumImage::one(s.z, Pack<W>(image.L.z), Pack<W>(image.half.z))};
    const Pack<W> reach = gather<W>(r, ti + k) + gather<W>(r, tj + k);
    const Pack<W> dist2 = norm2(d);
    return {d, dist2, dist2 < reach * reach};
  }

  // --- contact bookkeeping: a pair that opened or closed since the last step (rare) ---
  void track(std::size_t k, bool touching) const {
    if (touching == static_cast<bool>(active[k])) return;
    if (!touching) {
      active[k] = 0;
      flags[k] = 0;
      state[k] = {};
      out[k] = {};  // the per-particle sums add it unconditionally
    } else {
      params[k] = contact::sphere_sphere_params(model, r[ti[k]], r[tj[k]]);
      hot[k] = hot_params(params[k]);  // as PairTable::set_params
      state[k] = {};
      active[k] = 1;
    }
  }
  // Start fetching what the law will read of candidate k's partner j (a batch evaluates it later).
  void prefetch(std::size_t k) const {
    __builtin_prefetch(&v[tj[k]]);
    __builtin_prefetch(&w[tj[k]]);
  }

  // --- the law (docs/contact-model.md, "The law, in order") ---
  // One touching contact k. Returns whether its overlap exceeds the blow-up limit.
  bool one(std::uint32_t k, const Vec3& d, double dist2) const {
    const std::uint32_t i = ti[k], j = tj[k];
    const contact::ContactMotion m =
        contact::sphere_sphere_motion_touching(d, dist2, v[i], w[i], r[i], v[j], w[j], r[j], dt);
    const contact::ContactResult res = contact::evaluate_as<Ledger, Dashpots>(params[k], state[k], m);
    out[k] = {res.force_i, res.torque_i, res.torque_j};
    flags[k] = flags_of(res.sliding, res.rolling, res.twisting);
    if constexpr (Ledger) diss[k] = res.dissipated;
    return m.u_n > max_overlap_fraction * std::min(r[i], r[j]);
  }
  // W touching contacts k[0..W-1], separations and |d|² per lane in dx, dy, dz, dist2.
  template <int W>
  bool pack(const std::uint32_t* k, const double* dx, const double* dy, const double* dz,
            const double* dist2) const {
    std::uint32_t i[W], j[W];
    for (int l = 0; l < W; ++l) {
      i[l] = ti[k[l]];
      j[l] = tj[k[l]];
    }
    const Pack<W> ri = gather<W>(r, i), rj = gather<W>(r, j);
    const auto m = contact::sphere_sphere_motion_touching<Pack<W>>(
        VecPack<W>{load<W>(dx), load<W>(dy), load<W>(dz)}, load<W>(dist2), gather<W>(v, i),
        gather<W>(w, i), ri, gather<W>(v, j), gather<W>(w, j), rj, Pack<W>(dt));
    contact::BasicContactState<Pack<W>> s = contact::load_state<W>(state, k);
    const auto res = contact::evaluate_as<Ledger, Dashpots>(
        contact::load_params<W, Dashpots>(hot, params, k), s, m);
    for (int l = 0; l < W; ++l) {
      state[k[l]] = contact::state_lane(s, l);
      out[k[l]] = {lane(res.force_i, l), lane(res.torque_i, l), lane(res.torque_j, l)};
      flags[k[l]] = flags_of(res.sliding[l], res.rolling[l], res.twisting[l]);
      if constexpr (Ledger) diss[k[l]] = contact::dissipation_lane(res.dissipated, l);
    }
    return any_lane(m.u_n > max_overlap_fraction * select(rj < ri, rj, ri));  // as std::min
  }
};

// Pairs [begin, end) of the table, W lanes per pack (forces.cpp uses kPackWidth): the gap test
// (W candidates at once when W > 1), the contact bookkeeping, and the touching contacts into
// the batch that runs the law on them. Returns whether an overlap exceeded the blow-up limit.
template <int W, bool Ledger, bool Dashpots>
bool pair_range(const PairPass<Ledger, Dashpots> pass, std::size_t begin, std::size_t end) {
  PairBatch<W, PairPass<Ledger, Dashpots>> batch(pass);
  std::size_t k = begin;
  if constexpr (W > 1)
    for (; k + W <= end; k += W) {
      const Gap<Pack<W>> g = pass.template gaps<W>(k);
      for (int l = 0; l < W; ++l) {
        pass.track(k + l, g.touching[l]);
        batch.push_if(g.touching[l], static_cast<std::uint32_t>(k + l), lane(g.d, l), g.dist2[l]);
      }
    }
  for (; k < end; ++k) {
    const Gap<double> g = pass.gap(k);
    pass.track(k, g.touching);
    batch.push_if(g.touching, static_cast<std::uint32_t>(k), g.d, g.dist2);
  }
  return batch.finish();
}

}  // namespace granlab::engine
