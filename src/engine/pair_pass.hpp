#pragma once
// What the pair pass does to one entry k of the pair table (forces.cpp runs it over the table):
// the gap test, the contact bookkeeping (a contact that opened loses its history, a new one
// gets its parameters once), and the contact law (src/contact) for one touching contact or for
// a block of W consecutive entries at once on packs of W lanes (core/pack.hpp), which gives
// each contact the bits of the one-contact law; and pair_range, the loop over a range of the
// table. Internal to the
// engine; a header so that the pack path can be tested entry by entry against the one-contact
// path (tests/engine/test_pair_pass.cpp).

#include <algorithm>
#include <cstdint>
#include <cstring>

#include "contact/law.hpp"
#include "contact/motion.hpp"
#include "contact/pack.hpp"
#include "contact/params.hpp"
#include "core/box.hpp"
#include "core/pack.hpp"
#include "engine/contact_table.hpp"
#include "engine/pair_inputs.hpp"

namespace granlab::engine {

inline std::uint8_t flags_of(bool sliding, bool rolling, bool twisting) {
  return static_cast<std::uint8_t>((sliding ? kSliding : 0) | (rolling ? kRolling : 0) |
                                   (twisting ? kTwisting : 0));
}

// The gap of one candidate (S = double) or of W consecutive ones (S = Pack<W>): separation d
// from j to i (minimum image), |d|², whether the spheres overlap, and their radii.
template <class S>
struct Gap {
  VecOf<S> d;
  S dist2;
  MaskOf<S> touching;
  S r_i, r_j;  // [m]
};

// Lane truth values as bytes 0 or 1, four lanes at a time: kLaneBytes[b][l] = bit l of b. The
// pair table's per-entry bytes (active, flags) are read and written through it a block at a
// time, in array order (the same on any byte order).
inline constexpr std::uint8_t kLaneBytes[16][4] = {
    {0, 0, 0, 0}, {1, 0, 0, 0}, {0, 1, 0, 0}, {1, 1, 0, 0}, {0, 0, 1, 0}, {1, 0, 1, 0},
    {0, 1, 1, 0}, {1, 1, 1, 0}, {0, 0, 0, 1}, {1, 0, 0, 1}, {0, 1, 0, 1}, {1, 1, 0, 1},
    {0, 0, 1, 1}, {1, 0, 1, 1}, {0, 1, 1, 1}, {1, 1, 1, 1}};
// Bytes l of the 4-byte word of lanes b: bit l of b.
inline std::uint32_t lane_word(int b) {
  std::uint32_t w;
  std::memcpy(&w, kLaneBytes[b & 15], 4);
  return w;
}

// sum += the lanes of `on` of q, mechanism by mechanism in lane order (the ledger's order, as
// the contacts one by one). The lanes that dissipated nothing by a mechanism (±0; for all but
// sliding nearly every lane, nearly every step) are skipped, which leaves the sum's bits as
// they are: it starts at +0 and so is never −0, and adding ±0 to it changes nothing.
template <int W>
[[gnu::always_inline]] inline void add_in_lane_order(contact::Dissipation& sum,
                                                     const contact::BasicDissipation<Pack<W>>& q,
                                                     const Mask<W>& on) {
  auto add = [&](double& total, const Pack<W>& v) {
    const Mask<W> some = on && !(v == 0.0);
    if (!any_lane(some)) return;
    double t = total;
    for (int l = 0; l < W; ++l)
      if (some[l]) t += lane(v, l);
    total = t;
  };
  add(sum.D_s, q.D_s);
  add(sum.D_r, q.D_r);
  add(sum.D_t, q.D_t);
  add(sum.D_visc, q.D_visc);
}

// The size of a pair table's per-step columns above which the pair pass prefetches their rows
// itself (PairPass::prefetch_rows) [bytes]: between the 10k packing's 6.2 MB of columns, which
// stay in the cache from one step to the next, and the 40k packing's 25 MB, whose step the
// prefetch makes about 3 % faster at 1 thread and at 2 (docs/benchmark.md).
inline constexpr std::size_t kStreamedColumnsBytes = std::size_t{12} << 20;

// The particles' and the pair table's arrays (raw pointers: the byte stores to the flags
// cannot then alias the vectors' own bookkeeping), with the model and the step. W: the width
// of the packs; B: that of the table's blocks (PairColumns), W or W/2 (a pack of 8 lanes over
// two blocks of 4). Ledger: the law also gives each contact's dissipation; Dashpots: the law's
// dashpot terms are compiled in.
template <int W, bool Ledger, bool Dashpots, int B = W>
struct PairPass {
  static_assert(W == B || W == 2 * B, "a pack spans one block of the table or two");
  // The particles' positions and radii, velocities and spins (pair_inputs.hpp), which the
  // entries' particle indices ti, tj index.
  const PositionRadius* xr;
  const VelocitySpin* vw;
  const std::uint32_t *ti, *tj;
  std::uint8_t *active, *flags;
  contact::ContactParams* params;
  PairColumns<B>* columns;  // history and last forces
  contact::ModelParams model;
  MinimumImage image;
  double dt;                    // [s]
  double max_overlap_fraction;  // of the smaller radius: the blow-up limit
  // Per particle: its touching pairs changed (PairTable::stale), marked for the particles
  // [own_begin, own_end) only, those of the thread's domain: every pair of such a particle
  // has an entry evaluated by that thread (PairTable::arrange), so no thread writes another's
  // marks.
  std::uint8_t* stale = nullptr;
  bool stream_rows = false;       // prefetch the table's rows ahead (prefetch_rows)
  std::uint32_t own_begin = 0, own_end = UINT32_MAX;

  // --- gap test ---
  Gap<double> gap(std::size_t k) const {
    const PositionRadius &a = xr[ti[k]], &b = xr[tj[k]];
    const Vec3 d = image(a.x - b.x);
    const double reach = a.r + b.r;
    const double dist2 = norm2(d);  // the cheap test first, no sqrt
    return {d, dist2, dist2 < reach * reach, a.r, b.r};
  }
  // Candidates k .. k+W-1, with the same operations lane by lane.
  Gap<Pack<W>> gaps(std::size_t k) const {
    Pack<W> a[PositionRadius::count], b[PositionRadius::count];
    gather_records<W>(xr->values(), PositionRadius::count, ti + k, a);
    gather_records<W>(xr->values(), PositionRadius::count, tj + k, b);
    const VecPack<W> d = image(VecPack<W>{a[0], a[1], a[2]} - VecPack<W>{b[0], b[1], b[2]});
    const Pack<W> ri = a[3], rj = b[3];
    const Pack<W> reach = ri + rj;
    const Pack<W> dist2 = norm2(d);
    return {d, dist2, dist2 < reach * reach, ri, rj};
  }

  // --- contact bookkeeping: a pair that opened or closed since the last step (rare) ---
  void track(std::size_t k, bool touching) const {
    if (touching == static_cast<bool>(active[k])) return;
    if (stale)
      for (const std::uint32_t p : {ti[k], tj[k]})
        if (p >= own_begin && p < own_end) stale[p] = 1;
    if (!touching) {
      active[k] = 0;
      flags[k] = 0;
      columns->state.set(k, {});
      columns->out[k] = {};  // zero while not active (pack keeps it so)
    } else {
      params[k] = contact::sphere_sphere_params(model, xr[ti[k]].r, xr[tj[k]].r);
      columns->state.set(k, {});
      active[k] = 1;
    }
  }
  // The same for candidates k .. k+W-1: first whether any of them opened or closed, four lanes'
  // bytes (0 or 1) at a time.
  void track_block(std::size_t k, const Mask<W>& touching) const {
    static_assert(W % 4 == 0, "packs of whole groups of four lanes");
    const int b = touching.bits();
    for (int l = 0; l < W; l += 4) {
      if (std::memcmp(active + k + l, kLaneBytes[(b >> l) & 15], 4) == 0) continue;
      for (int q = l; q < l + 4; ++q) track(k + q, touching[q]);
    }
  }
  // The prefetches below are always inlined: not inlined, GCC deletes the calls to them (see
  // prefetch_for_write, core/parallel.hpp).
  // Start fetching what the law will read of the partners j of candidates k .. k+W-1.
  [[gnu::always_inline]] void prefetch(std::size_t k) const {
    for (int l = 0; l < W; ++l) {  // a record spans one line or two
      const double* const first = vw[tj[k + l]].values();
      __builtin_prefetch(first);
      __builtin_prefetch(first + VelocitySpin::count - 1);
    }
  }
  // Start fetching what the gap test will read of the partners j of candidates k .. k+W-1
  // (at 40k spheres a tenth of the step is spent waiting for them without it).
  [[gnu::always_inline]] void prefetch_gap(std::size_t k) const {
    for (int l = 0; l < W; ++l) __builtin_prefetch(&xr[tj[k + l]]);  // one line
  }
  // Start fetching the table's blocks of candidates k .. k+W-1: the history, read once, and
  // the outputs, about to be stored. Only when the table is too large to stay
  // in the cache from one step to the next (stream_rows): the hardware's own prefetching does
  // not keep ahead of the table's streams then (docs/benchmark.md, "What bounds each case").
  [[gnu::always_inline]] void prefetch_rows(std::size_t k) const {
    for (std::size_t h = 0; h < W; h += B) columns->state.template prefetch_block<false>(k + h);
    const char* const first = reinterpret_cast<const char*>(columns->out.data() + k);
    constexpr std::size_t bytes = W * sizeof(PairForces);
    for (std::size_t at = 0; at < bytes; at += 64) __builtin_prefetch(first + at, 1, 3);
    __builtin_prefetch(first + bytes - 1, 1, 3);
  }

  // --- the law (docs/contact-model.md, "The law, in order") ---
  // One touching contact k; with the ledger its dissipation is added to `dissipated`.
  // Returns whether its overlap exceeds the blow-up limit.
  bool one(std::size_t k, const Vec3& d, double dist2, contact::Dissipation& dissipated) const {
    const std::uint32_t i = ti[k], j = tj[k];
    const double ri = xr[i].r, rj = xr[j].r;
    const contact::ContactMotion m = contact::sphere_sphere_motion_touching(
        d, dist2, vw[i].v, vw[i].w, ri, vw[j].v, vw[j].w, rj, dt);
    contact::ContactState s = columns->state.get(k);
    const contact::ContactResult res = contact::evaluate_as<Ledger, Dashpots>(params[k], s, m);
    columns->state.set(k, s);
    columns->out[k] = PairForces({res.force_i, res.torque_i, res.torque_j});
    flags[k] = flags_of(res.sliding, res.rolling, res.twisting);
    if constexpr (Ledger) dissipated += res.dissipated;
    return m.u_n > max_overlap_fraction * std::min(ri, rj);
  }
  // The W candidates k .. k+W-1 (k a multiple of W; one or two blocks of the columns) on one pack,
  // their gaps g: the law runs on every lane and keeps the results of the touching ones. The
  // others, apart (finite separations, negative overlaps) and holding zero history and forces,
  // keep their values. With the ledger the touching lanes' dissipation is added to
  // `dissipated`, lane by lane in entry order. Returns whether a touching overlap exceeds the
  // blow-up limit.
  bool pack(std::size_t k, const Gap<Pack<W>>& g, contact::Dissipation& dissipated) const {
    const Mask<W> on = g.touching;
    const Pack<W> ri = g.r_i, rj = g.r_j;
    Pack<W> a[VelocitySpin::count], b[VelocitySpin::count];
    gather_records<W>(vw->values(), VelocitySpin::count, ti + k, a);
    gather_records<W>(vw->values(), VelocitySpin::count, tj + k, b);
    const auto m = contact::sphere_sphere_motion_touching<Pack<W>>(
        g.d, g.dist2, VecPack<W>{a[0], a[1], a[2]}, VecPack<W>{a[3], a[4], a[5]}, ri,
        VecPack<W>{b[0], b[1], b[2]}, VecPack<W>{b[3], b[4], b[5]}, rj, Pack<W>(dt));
    contact::BasicContactState<Pack<W>> s = columns->state.template load<W>(k);
    // the springs from the radii, as when the contacts formed (params[k])
    contact::BasicContactParams<Pack<W>> p = contact::sphere_sphere_springs(model, ri, rj);
    if constexpr (Dashpots)
      contact::for_each_dashpot_param([&](auto field) {
        field(p) = Pack<W>::from_lanes([&](int l) { return field(params[k + l]); });
      });
    const auto res = contact::evaluate_as<Ledger, Dashpots>(p, s, m);
    columns->state.template store_where<W>(k, s, on);
    {  // the lanes not touching hold zero forces (track), and keep them
      auto kept = [&](const Pack<W>& value) { return select(on, value, Pack<W>(0.0)); };
      const Pack<W> out[PairForces::count] = {
          kept(res.torque_i.x), kept(res.torque_i.y), kept(res.torque_i.z),
          kept(res.force_i.x),  kept(res.force_i.y),  kept(res.force_i.z),
          kept(res.torque_j.x), kept(res.torque_j.y), kept(res.torque_j.z)};
      store_records<W>(columns->out[k].values(), out);
    }
    const Mask<W> sliding = res.sliding && on, rolling = res.rolling && on,
                  twisting = res.twisting && on;
    // flags_of, four lanes (bytes) at a time: kSliding = 1, kRolling = 2, kTwisting = 4
    static_assert(kSliding == 1 && kRolling == 2 && kTwisting == 4 && W % 4 == 0);
    const int bs = sliding.bits(), br = rolling.bits(), bt = twisting.bits();
    for (int l = 0; l < W; l += 4) {
      const std::uint32_t word =
          lane_word(bs >> l) | lane_word(br >> l) << 1 | lane_word(bt >> l) << 2;
      std::memcpy(flags + k + l, &word, 4);
    }
    if constexpr (Ledger) add_in_lane_order(dissipated, res.dissipated, on);
    return any_lane(on && m.u_n > max_overlap_fraction * select(rj < ri, rj, ri));  // as std::min
  }
};

// Pairs [begin, end) of the table (begin a multiple of W): the gap test, the contact
// bookkeeping, and the law on the touching contacts — W consecutive candidates at a time when
// W > 1, as the table's blocks hold them (the neighbour build puts the pairs that overlap
// first, so whole packs of them touch), the remainder one by one. With the ledger, the
// touching contacts' dissipation is added to `dissipated` in entry order (the ledger's order:
// the same at any pack width and thread count). Returns whether an overlap exceeded the
// blow-up limit.
template <bool StreamRows, int W, bool Ledger, bool Dashpots, int B>
bool pair_range_as(const PairPass<W, Ledger, Dashpots, B> pass, std::size_t begin,
                   std::size_t end, contact::Dissipation& dissipated) {
  bool bad = false;
  std::size_t k = begin;
  if constexpr (W > 1)
    for (; k + W <= end; k += W) {
      if (k + 3 * W <= end) pass.prefetch(k + 2 * W);  // the partners two packs ahead
      if (k + 9 * W <= end) {
        pass.prefetch_gap(k + 8 * W);  // their positions, eight ahead
        if constexpr (StreamRows) pass.prefetch_rows(k + 8 * W);  // and the table's rows
      }
      const Gap<Pack<W>> g = pass.gaps(k);
      pass.track_block(k, g.touching);
      if (any_lane(g.touching)) bad = pass.pack(k, g, dissipated) || bad;
    }
  for (; k < end; ++k) {
    const Gap<double> g = pass.gap(k);
    pass.track(k, g.touching);
    if (g.touching) bad = pass.one(k, g.d, g.dist2, dissipated) || bad;
  }
  return bad;
}
// The loop with the rows' prefetch compiled in or out (pass.stream_rows): the loop over a table
// that stays in the cache carries none of it.
template <int W, bool Ledger, bool Dashpots, int B>
bool pair_range(const PairPass<W, Ledger, Dashpots, B> pass, std::size_t begin, std::size_t end,
                contact::Dissipation& dissipated) {
  return pass.stream_rows ? pair_range_as<true>(pass, begin, end, dissipated)
                          : pair_range_as<false>(pass, begin, end, dissipated);
}

}  // namespace granlab::engine
