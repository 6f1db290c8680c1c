#pragma once
// What the wall pass does to one entry k of the sphere–wall table (forces.cpp runs it over the
// table): the gap test, the contact bookkeeping (a contact that opened loses its history, a new
// one gets its parameters once), and the contact law (src/contact) for one touching contact or
// for W touching ones at once on packs of W lanes (core/pack.hpp), which gives each contact
// the bits of the one-contact law; WallBatch, which collects the touching entries pushed to it
// W at a time; and wall_range, the loop over a range of the table that pushes each entry.
// Internal to the engine; a header so that the pack
// path can be tested entry by entry against the one-contact path
// (tests/engine/test_wall_pass.cpp).

#include <array>
#include <cstdint>

#include "contact/law.hpp"
#include "contact/motion.hpp"
#include "contact/pack.hpp"
#include "contact/params.hpp"
#include "core/pack.hpp"
#include "core/parallel.hpp"
#include "engine/contact_table.hpp"
#include "engine/pair_pass.hpp"
#include "walls/wall.hpp"

namespace granlab::engine {

// The particles' and the wall table's arrays, the walls' planes this step and the models. W:
// the width of the packs. Ledger: the law also gives each contact's dissipation (in its row).
template <int W, bool Ledger>
struct WallPass {
  const Vec3 *x, *v, *w;  // particle positions [m], velocities [m/s], spins [rad/s]
  const double* r;        // radii [m]
  const std::uint32_t* p;       // particle index of each entry
  const std::uint8_t* wall;     // wall index 0..5 of each entry
  std::uint8_t *active, *flags;
  contact::ContactParams* params;
  contact::ContactState* state;
  ContactForces* out;
  contact::ModelParams model;
  contact::WallModel wall_model;
  std::array<Vec3, walls::kWallCount> point, normal, velocity;  // a point of each plane [m],
                                      // its inward unit normal, its velocity this step [m/s]
  double dt;                    // [s]
  double max_overlap_fraction;  // of the radius: the blow-up limit
  // The walls' sums' rows (WallContactTable::sum_rows). stream: stored past the caches
  // (store_line_streaming), for a team whose first thread reads them.
  WallSumRow* rows;
  bool stream = false;
  // Entry k's row from this evaluation: its force, stiffness and dissipation.
  void set_row(std::size_t k, const Vec3& force, const contact::Dissipation& dissipated) const {
    const double K_n = params[k].K_n;
    if (stream) {
      store_line_streaming(&rows[k].force.x, {force.x, force.y, force.z, K_n, dissipated.D_s,
                                              dissipated.D_r, dissipated.D_t, dissipated.D_visc});
    } else {  // value by value (a whole row made on the stack, then copied, waits for its parts)
      WallSumRow& row = rows[k];
      row.force = force;
      row.K_n = K_n;
      row.dissipated = dissipated;
    }
  }

  // --- gap test: the distance of the centre from the wall's plane [m] ---
  double gap(std::size_t k) const {
    const int q = wall[k];
    return dot(x[p[k]] - point[q], normal[q]);
  }
  bool touching(std::size_t k, double g) const { return !(g >= r[p[k]]); }

  // --- contact bookkeeping: a contact that opened or closed since the last step ---
  void track(std::size_t k, bool touching) const {
    if (touching == static_cast<bool>(active[k])) return;
    if (!touching) {
      active[k] = 0;
      flags[k] = 0;
      state[k] = {};
    } else {
      params[k] = contact::sphere_wall_params(model, wall_model, r[p[k]]);
      state[k] = {};
      active[k] = 1;
    }
  }

  // --- the law (docs/contact-model.md, "The law, in order") ---
  // One touching contact k at gap g. Returns whether its overlap exceeds the blow-up limit.
  bool one(std::size_t k, double g) const {
    const std::uint32_t i = p[k];
    const int q = wall[k];
    const contact::ContactMotion m = contact::sphere_wall_motion_touching(
        g, v[i], w[i], r[i], normal[q], velocity[q], dt);
    const contact::ContactResult res = contact::evaluate(params[k], state[k], m, Ledger);
    out[k] = {res.force_i, res.torque_i, {}};
    flags[k] = flags_of(res.sliding, res.rolling, res.twisting);
    set_row(k, res.force_i, Ledger ? res.dissipated : contact::Dissipation{});
    return m.u_n > max_overlap_fraction * r[i];
  }
  // W touching contacts k[0..W-1] at gaps g[0..W-1] (from gap()) on one pack. The law's
  // variant (dashpots or not) is that of each contact's parameters, as in one(): a pack whose
  // contacts differ goes one by one. Returns whether an overlap exceeds the blow-up limit.
  bool pack(const std::uint32_t* k, const double* g) const {
    int with_dashpots = 0;
    for (int l = 0; l < W; ++l) with_dashpots += contact::no_dashpots(params[k[l]]) ? 0 : 1;
    if (with_dashpots != 0 && with_dashpots != W) {
      bool bad = false;
      for (int l = 0; l < W; ++l) bad = one(k[l], g[l]) || bad;
      return bad;
    }
    std::uint32_t i[W], q[W];
    for (int l = 0; l < W; ++l) {
      i[l] = p[k[l]];
      q[l] = wall[k[l]];
    }
    const Pack<W> ri = gather<W>(r, i);
    const VecPack<W> n = gather<W>(normal.data(), q);
    const auto m = contact::sphere_wall_motion_touching<Pack<W>>(
        granlab::load<W>(g), gather<W>(v, i), gather<W>(w, i), ri, n, gather<W>(velocity.data(), q), Pack<W>(dt));
    contact::BasicContactState<Pack<W>> s = contact::load_state<W>(state, k);
    const auto res = with_dashpots == W
                         ? contact::evaluate_as<Ledger, true>(
                               contact::load_params<W, true>(params, k), s, m)
                         : contact::evaluate_as<Ledger, false>(
                               contact::load_params<W, false>(params, k), s, m);
    for (int l = 0; l < W; ++l) {
      state[k[l]] = contact::state_lane(s, l);
      out[k[l]] = {granlab::lane(res.force_i, l), granlab::lane(res.torque_i, l), {}};
      flags[k[l]] = flags_of(res.sliding[l], res.rolling[l], res.twisting[l]);
      contact::Dissipation d{};
      if constexpr (Ledger) d = contact::dissipation_lane(res.dissipated, l);
      set_row(k[l], out[k[l]].force_i, d);
    }
    return any_lane(m.u_n > max_overlap_fraction * ri);
  }
};

// Wall-table entries in any order, one push(k) each: the gap test and the bookkeeping of
// each, and the law on the touching ones, W at a time in the order pushed (finish: the last
// fewer than W one by one). Each entry's results are its own (the same bits in any pack).
template <int W, bool Ledger>
class WallBatch {
 public:
  explicit WallBatch(const WallPass<W, Ledger>& pass) : pass_(pass) {}
  void push(std::size_t k) {
    const double g = pass_.gap(k);
    const bool touching = pass_.touching(k, g);
    pass_.track(k, touching);
    if (!touching) return;
    if constexpr (W > 1) {
      lanes_[filled_] = static_cast<std::uint32_t>(k);
      gaps_[filled_++] = g;
      if (filled_ == W) {
        bad_ = pass_.pack(lanes_, gaps_) || bad_;
        filled_ = 0;
      }
    } else {
      bad_ = pass_.one(k, g) || bad_;
    }
  }
  // Evaluates what is left; returns whether an overlap exceeded the blow-up limit.
  bool finish() {
    for (int l = 0; l < filled_; ++l) bad_ = pass_.one(lanes_[l], gaps_[l]) || bad_;
    filled_ = 0;
    return bad_;
  }

 private:
  const WallPass<W, Ledger>& pass_;
  std::uint32_t lanes_[W > 1 ? W : 1];  // the touching entries not yet evaluated, and their gaps
  double gaps_[W > 1 ? W : 1];
  int filled_ = 0;
  bool bad_ = false;
};

// Entries [begin, end) of the wall table, in table order (WallBatch). Returns whether an
// overlap exceeded the blow-up limit.
template <int W, bool Ledger>
bool wall_range(const WallPass<W, Ledger>& pass, std::size_t begin, std::size_t end) {
  WallBatch<W, Ledger> batch(pass);
  for (std::size_t k = begin; k < end; ++k) batch.push(k);
  return batch.finish();
}

}  // namespace granlab::engine
