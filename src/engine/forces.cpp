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
  contact::ContactState* const state = a.state;
  ContactForces* const out = a.out;

  contact::Dissipation* const diss = a.diss;
  const Box box = a.box;
  const double dt = a.dt, frac = a.max_overlap_fraction;

  // One touching contact, through the one-contact law (contact-model.md §3–5).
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
    const auto res = contact::evaluate_as<Ledger, Dashpots>(contact::load_params4(params, k), s, m);
    for (int l = 0; l < 4; ++l) {
      state[k[l]] = contact::state_lane(s, l);
      out[k[l]] = {lane(res.force_i, l), lane(res.torque_i, l), lane(res.torque_j, l)};
      flags[k[l]] = flags_of(res.sliding[l], res.rolling[l], res.twisting[l]);
      if constexpr (Ledger) diss[k[l]] = contact::dissipation_lane(res.dissipated, l);
    }
    return any_lane(m.u_n > frac * select(rj < ri, rj, ri));  // as std::min(r_i, r_j)
  };

  // Touching candidates are collected (branch-free: every candidate is written to the next
  // free slot, which advances only when it touches — about half do, at random) and evaluated
  // in packs of four once kBatch have gathered; what is left at the end goes in packs of four,
  // then one by one. With an AVX build only: without 256-bit registers a pack costs more than
  // four contacts one at a time, so every contact goes through the one-contact law.
#if defined(__AVX__)
  constexpr int kBatch = 32;
#else
  constexpr int kBatch = 1;
#endif
  bool bad = false;
  std::uint32_t kb[kBatch];
  double dx[kBatch], dy[kBatch], dz[kBatch], dist2b[kBatch];
  int filled = 0;
  auto flush = [&](int count) {
    int l = 0;
    if constexpr (kBatch >= 4)
      for (; l + 4 <= count; l += 4) bad = four(kb + l, dx + l, dy + l, dz + l, dist2b + l) || bad;
    for (; l < count; ++l) bad = one(kb[l], {dx[l], dy[l], dz[l]}, dist2b[l]) || bad;
  };
  for (std::size_t k = begin; k < end; ++k) {
    const std::uint32_t i = ti[k], j = tj[k];
    const Vec3 d = box.minimum_image(x[i] - x[j]);  // from j to i
    // Not touching (cheap test first, no sqrt): a contact that opened loses its history.
    const double reach = r[i] + r[j];
    const double dist2 = norm2(d);
    const bool touching = dist2 < reach * reach;
    kb[filled] = static_cast<std::uint32_t>(k);
    dx[filled] = d.x;
    dy[filled] = d.y;
    dz[filled] = d.z;
    dist2b[filled] = dist2;
    if (touching != static_cast<bool>(active[k])) {  // opened or closed this step (rare)
      if (!touching) {
        active[k] = 0;
        flags[k] = 0;
        state[k] = {};
        out[k] = {};  // the per-particle sums add it unconditionally
      } else {  // a new contact: parameters once, history from zero
        params[k] = contact::sphere_sphere_params(a.model, r[i], r[j]);
        state[k] = {};
        active[k] = 1;
      }
    }
    filled += touching ? 1 : 0;
    if (filled == kBatch) {
      flush(filled);
      filled = 0;
    }
  }
  flush(filled);
  return bad;
}

}  // namespace

template <bool Ledger, bool Dashpots>
void Simulation::evaluate_pairs(double dt_eval) {
  PairTable& t = pairs_;
  const std::size_t n = t.size();
  const PairArrays arrays{P_.x.data(),      P_.v.data(),      P_.w.data(),      P_.radius.data(),
                          t.i.data(),       t.j.data(),       t.active.data(),  t.flags.data(),
                          t.params.data(),  t.state.data(),   t.out.data(),     t.dissipation.data(),
                          cfg_.model,       box_,             dt_eval,          cfg_.max_overlap_fraction};
  int bad = 0;
#pragma omp parallel reduction(| : bad) if (n >= parallel_min_items())
  {
    // This thread's contiguous share (each pair is independent: any split gives the same bits).
    const std::size_t threads = static_cast<std::size_t>(omp_get_num_threads());
    const std::size_t me = static_cast<std::size_t>(omp_get_thread_num());
    const std::size_t begin = n * me / threads, end = n * (me + 1) / threads;
    bad |= pair_range<Ledger, Dashpots>(arrays, begin, end) ? 1 : 0;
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
