// The contact passes: every candidate pair and wall contact evaluated through the contact law
// (src/contact) into contact-indexed arrays. Each contact is independent (parallel, any
// schedule); the per-particle sums are taken afterwards in a fixed order (step.cpp).

#include <omp.h>

#include <algorithm>

#include "core/parallel.hpp"

#include "contact/law.hpp"
#include "contact/motion.hpp"
#include "contact/pack4.hpp"
#include "contact/params.hpp"
#include "core/pack4.hpp"
#include "engine/reduction.hpp"
#include "engine/simulation.hpp"

namespace granlab::engine {

namespace {
inline std::uint8_t flags_of(bool sliding, bool rolling, bool twisting) {
  return static_cast<std::uint8_t>((sliding ? kSliding : 0) | (rolling ? kRolling : 0) |
                                   (twisting ? kTwisting : 0));
}

// What a pair pass reads and writes (the arrays of the particles and of the pair table).
struct PairArrays {
  const Vec3 *x, *v, *w;
  const double* r;
  const std::uint32_t *ti, *tj;
  std::uint8_t *active, *flags;
  contact::ContactParams* params;
  HotParams* hot;
  contact::ContactState* state;
  ContactForces* out;
  contact::Dissipation* diss;
  contact::ModelParams model;
  Box box;
  double dt, max_overlap_fraction;
};

// Pairs [begin, end) of the table. Touching pairs are evaluated four at a time: the law of
// src/contact on packs of four lanes (contact/pack4.hpp), which gives each contact the same
// bits as the one-contact law; the (at most three) left over at the end go through the
// one-contact law. Returns whether an overlap exceeded the blow-up limit. The arrays are
// copied into locals first (the byte stores to the flags may alias anything else).
template <bool Ledger, bool Dashpots>
bool pair_range(const PairArrays& a, std::size_t begin, std::size_t end) {
  const Vec3* const x = a.x;
  const Vec3* const v = a.v;
  const Vec3* const w = a.w;
  const double* const r = a.r;
  const std::uint32_t* const ti = a.ti;
  const std::uint32_t* const tj = a.tj;
  std::uint8_t* const active = a.active;
  std::uint8_t* const flags = a.flags;
  contact::ContactParams* const params = a.params;
  HotParams* const hot = a.hot;
  contact::ContactState* const state = a.state;
  ContactForces* const out = a.out;
  contact::Dissipation* const diss = a.diss;
  const MinimumImage minimum_image(a.box);
  const double dt = a.dt, frac = a.max_overlap_fraction;

  // One touching contact, through the one-contact law (docs/contact-model.md, "The law, in order").
  auto one = [=](std::uint32_t k, const Vec3& d, double dist2) {
    const std::uint32_t i = ti[k], j = tj[k];
    const contact::ContactMotion m =
        contact::sphere_sphere_motion_touching(d, dist2, v[i], w[i], r[i], v[j], w[j], r[j], dt);
    const contact::ContactResult res = contact::evaluate_as<Ledger, Dashpots>(params[k], state[k], m);
    out[k] = {res.force_i, res.torque_i, res.torque_j};
    flags[k] = flags_of(res.sliding, res.rolling, res.twisting);
    if constexpr (Ledger) diss[k] = res.dissipated;
    return m.u_n > frac * std::min(r[i], r[j]);
  };
  // Four touching contacts k[0..3] (d and dist2 per lane), through the same law on packs.
  auto four = [=](const std::uint32_t* k, const double* dx, const double* dy, const double* dz,
                  const double* dist2) {
    std::uint32_t i[4], j[4];
    for (int l = 0; l < 4; ++l) {
      i[l] = ti[k[l]];
      j[l] = tj[k[l]];
    }
    const Vec3x4 d{Pack4(dx[0], dx[1], dx[2], dx[3]), Pack4(dy[0], dy[1], dy[2], dy[3]),
                   Pack4(dz[0], dz[1], dz[2], dz[3])};
    const Pack4 ri = gather4(r, i), rj = gather4(r, j);
    const auto m = contact::sphere_sphere_motion_touching<Pack4>(
        d, Pack4(dist2[0], dist2[1], dist2[2], dist2[3]), gather4(v, i), gather4(w, i), ri,
        gather4(v, j), gather4(w, j), rj, Pack4(dt));
    contact::BasicContactState<Pack4> s = contact::load_state4(state, k);
    // The parameters from their hot part (one cache line per contact); the other dashpots
    // from the full record only when there are dashpots (r̄ and R are not used by the law).
    contact::BasicContactParams<Pack4> p;
    p.K_n = gather4(hot, k, &HotParams::K_n);
    p.K_s = gather4(hot, k, &HotParams::K_s);
    p.K_r = gather4(hot, k, &HotParams::K_r);
    p.K_t = gather4(hot, k, &HotParams::K_t);
    p.mu = gather4(hot, k, &HotParams::mu);
    p.roll_cap_per_Fn = gather4(hot, k, &HotParams::roll_cap_per_Fn);
    p.twist_cap_per_Fn = gather4(hot, k, &HotParams::twist_cap_per_Fn);
    if constexpr (Dashpots) {
      p.c_n = gather4(hot, k, &HotParams::c_n);
      p.c_s = gather4(params, k, &contact::ContactParams::c_s);
      p.c_r = gather4(params, k, &contact::ContactParams::c_r);
      p.c_t = gather4(params, k, &contact::ContactParams::c_t);
    }
    const auto res = contact::evaluate_as<Ledger, Dashpots>(p, s, m);
    for (int l = 0; l < 4; ++l) {
      state[k[l]] = contact::state_lane(s, l);
      out[k[l]] = {lane(res.force_i, l), lane(res.torque_i, l), lane(res.torque_j, l)};
      flags[k[l]] = flags_of(res.sliding[l], res.rolling[l], res.twisting[l]);
      if constexpr (Ledger) diss[k[l]] = contact::dissipation_lane(res.dissipated, l);
    }
    return any_lane(m.u_n > frac * select(rj < ri, rj, ri));  // as std::min(r_i, r_j)
  };

  // Touching candidates are collected into a buffer (branch-free: every candidate is written
  // to the next free slot, which advances only when it touches — most do, at random) and
  // evaluated in packs of four whenever kBatch have gathered (the < 4 left over move to the
  // front); at the end, packs of four and then one by one. With an AVX build only: without
  // 256-bit registers a pack costs more than four contacts one at a time, so every contact
  // then goes through the one-contact law, and the gap test runs one candidate at a time.
#if defined(__AVX__)
  constexpr int kBatch = 32;
#else
  constexpr int kBatch = 1;
#endif
  bool bad = false;
  std::uint32_t kb[kBatch + 4];
  double dx[kBatch + 4], dy[kBatch + 4], dz[kBatch + 4], dist2b[kBatch + 4];
  int filled = 0;
  // Evaluate the buffered contacts: all of them (at the end, or without packs) or whole packs.
  auto flush = [&](bool all) {
    int l = 0;
    if constexpr (kBatch >= 4)
      for (; l + 4 <= filled; l += 4) bad = four(kb + l, dx + l, dy + l, dz + l, dist2b + l) || bad;
    if (all || kBatch < 4) {
      for (; l < filled; ++l) bad = one(kb[l], {dx[l], dy[l], dz[l]}, dist2b[l]) || bad;
      filled = 0;
      return;
    }
    for (int m = 0; l < filled; ++l, ++m) {
      kb[m] = kb[l];
      dx[m] = dx[l];
      dy[m] = dy[l];
      dz[m] = dz[l];
      dist2b[m] = dist2b[l];
    }
    filled %= 4;
  };
  // Candidate k with separation d (from j to i) and |d|²: buffered if touching; a contact that
  // opened loses its history, a new one gets its parameters (once) and a zero history.
  auto candidate = [&](std::size_t k, double d_x, double d_y, double d_z, double dist2, bool touching) {
    kb[filled] = static_cast<std::uint32_t>(k);
    dx[filled] = d_x;
    dy[filled] = d_y;
    dz[filled] = d_z;
    dist2b[filled] = dist2;
    if (touching != static_cast<bool>(active[k])) {  // opened or closed this step (rare)
      if (!touching) {
        active[k] = 0;
        flags[k] = 0;
        state[k] = {};
        out[k] = {};  // the per-particle sums add it unconditionally
      } else {
        params[k] = contact::sphere_sphere_params(a.model, r[ti[k]], r[tj[k]]);
        hot[k] = hot_params(params[k]);  // as PairTable::set_params
        state[k] = {};
        active[k] = 1;
      }
    }
    if constexpr (kBatch > 1) {  // its pack comes up to kBatch contacts later: fetch j now
      __builtin_prefetch(&v[tj[k]]);
      __builtin_prefetch(&w[tj[k]]);
    }
    filled += touching ? 1 : 0;
  };

  std::size_t k = begin;
#if defined(__AVX__)
  // The gap test four candidates at a time (the same operations as one at a time).
  const Vec3x4 L{Pack4(minimum_image.L.x), Pack4(minimum_image.L.y), Pack4(minimum_image.L.z)};
  const Vec3x4 H{Pack4(minimum_image.half.x), Pack4(minimum_image.half.y),
                 Pack4(minimum_image.half.z)};
  for (; k + 4 <= end; k += 4) {
    const Vec3x4 s = gather4(x, ti + k) - gather4(x, tj + k);
    const Vec3x4 d{MinimumImage::one(s.x, L.x, H.x), MinimumImage::one(s.y, L.y, H.y),
                   MinimumImage::one(s.z, L.z, H.z)};
    const Pack4 reach = gather4(r, ti + k) + gather4(r, tj + k);
    const Pack4 dist2 = norm2(d);
    const Mask4 touching = dist2 < reach * reach;
    for (int l = 0; l < 4; ++l)
      candidate(k + l, d.x[l], d.y[l], d.z[l], dist2[l], touching[l]);
    if (filled >= kBatch) flush(false);
  }
#endif
  for (; k < end; ++k) {
    const std::uint32_t i = ti[k], j = tj[k];
    const Vec3 d = minimum_image(x[i] - x[j]);  // from j to i
    const double reach = r[i] + r[j];
    const double dist2 = norm2(d);  // the cheap test first, no sqrt
    candidate(k, d.x, d.y, d.z, dist2, dist2 < reach * reach);
    if (filled >= kBatch) flush(false);
  }
  flush(true);
  return bad;
}

}  // namespace

template <bool Ledger, bool Dashpots>
void Simulation::evaluate_pairs(double dt_eval) {
  PairTable& t = pairs_;
  const std::size_t n = t.size();
  const PairArrays arrays{P_.x.data(),      P_.v.data(),      P_.w.data(),      P_.radius.data(),
                          t.i.data(),       t.j.data(),       t.active.data(),  t.flags.data(),
                          t.params.data(),  t.hot.data(),    t.state.data(),   t.out.data(),     t.dissipation.data(),
                          cfg_.model,       box_,             dt_eval,          cfg_.max_overlap_fraction};
  // The table in the ledger's reduction blocks (reduction.hpp); with the ledger, each block's
  // dissipation is summed right after the block is evaluated, while it is in cache, in index
  // order: the same bits as a block_sum over the table afterwards.
  const std::size_t blocks = (n + kReductionBlock - 1) / kReductionBlock;
  std::vector<contact::Dissipation>& sums = pair_dissipation_blocks_;
  if constexpr (Ledger) sums.assign(blocks, contact::Dissipation{});
  const std::uint8_t* const active = t.active.data();
  const contact::Dissipation* const diss = t.dissipation.data();
  contact::Dissipation* const sums_out = sums.data();
  int bad = 0;
#pragma omp parallel reduction(| : bad) if (n >= parallel_min_items())
  {
    // This thread's contiguous share of whole blocks (each pair is independent: any split
    // gives the same bits).
    const std::size_t threads = static_cast<std::size_t>(omp_get_num_threads());
    const std::size_t me = static_cast<std::size_t>(omp_get_thread_num());
    const std::size_t b_begin = blocks * me / threads, b_end = blocks * (me + 1) / threads;
    for (std::size_t b = b_begin; b < b_end; ++b) {
      const std::size_t begin = b * kReductionBlock, end = std::min(n, begin + kReductionBlock);
      bad |= pair_range<Ledger, Dashpots>(arrays, begin, end) ? 1 : 0;
      if constexpr (Ledger) {
        contact::Dissipation sum{};
        for (std::size_t k = begin; k < end; ++k)
          sum += active[k] ? diss[k] : contact::Dissipation{};
        sums_out[b] = sum;
      }
    }
  }
  overlap_blown_ = overlap_blown_ || bad != 0;
}

template <bool Ledger>
void Simulation::evaluate_walls(double dt_eval) {
  WallContactTable& t = wall_contacts_;
  const std::size_t n = t.size();
  const contact::ModelParams model = cfg_.model;
  const contact::WallModel wm = cfg_.wall_model;
  const double frac = cfg_.max_overlap_fraction;
  std::array<Vec3, walls::kWallCount> point{}, normal{}, velocity{};
  for (int q = 0; q < walls::kWallCount; ++q) {
    const auto id = static_cast<walls::WallId>(q);
    const int a = walls::axis_of(id);
    normal[q] = walls::inward_normal(id);
    point[q][a] = walls_[q].position;
    velocity[q][a] = wall_step_du_[q] / cfg_.dt;  // the velocity it moved at this step
  }
  int bad = 0;
#pragma omp parallel for schedule(static) reduction(| : bad) if (n >= parallel_min_items())
  for (std::size_t k = 0; k < n; ++k) {
    const std::uint32_t i = t.p[k];
    const int q = t.wall[k];
    const auto m = contact::sphere_wall_motion(P_.x[i], P_.v[i], P_.w[i], P_.radius[i], point[q],
                                               normal[q], velocity[q], dt_eval);
    if (!m) {
      if (t.active[k]) {
        t.active[k] = 0;
        t.flags[k] = 0;
        t.state[k] = {};
      }
      continue;
    }
    if (!t.active[k]) {
      t.params[k] = contact::sphere_wall_params(model, wm, P_.radius[i]);
      t.state[k] = {};
      t.active[k] = 1;
    }
    const contact::ContactResult res = contact::evaluate(t.params[k], t.state[k], *m, Ledger);
    t.out[k] = {res.force_i, res.torque_i, {}};
    t.flags[k] = flags_of(res.sliding, res.rolling, res.twisting);
    if constexpr (Ledger) t.dissipation[k] = res.dissipated;
    bad |= m->u_n > frac * P_.radius[i] ? 1 : 0;
  }
  overlap_blown_ = overlap_blown_ || bad != 0;
}

template void Simulation::evaluate_pairs<true, true>(double);
template void Simulation::evaluate_pairs<false, true>(double);
template void Simulation::evaluate_pairs<true, false>(double);
template void Simulation::evaluate_pairs<false, false>(double);
template void Simulation::evaluate_walls<true>(double);
template void Simulation::evaluate_walls<false>(double);

void Simulation::sum_wall_forces() {
  for (walls::Wall& wall : walls_) {
    wall.force = {};
    wall.contact_stiffness = 0.0;
    wall.contacts = 0;
  }
  // In table order, i.e. by (particle id, wall): independent of threads and particle order.
  for (std::size_t k = 0; k < wall_contacts_.size(); ++k) {
    if (!wall_contacts_.active[k]) continue;
    walls::Wall& wall = walls_[wall_contacts_.wall[k]];
    wall.force += wall_contacts_.out[k].force_i;
    wall.contact_stiffness += wall_contacts_.params[k].K_n;
    ++wall.contacts;
  }
}

}  // namespace granlab::engine
