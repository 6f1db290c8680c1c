// The contact passes: every candidate pair (pair_pass.hpp) and wall contact (wall_pass.hpp)
// evaluated through the contact law (src/contact) into contact-indexed arrays. Each contact is
// independent (parallel, any schedule); the per-particle sums are taken afterwards in a fixed
// order (step.cpp).

#include <algorithm>
#include <array>

#include "core/parallel.hpp"

#include "contact/law.hpp"
#include "contact/motion.hpp"
#include "contact/params.hpp"
#include "core/pack.hpp"
#include "engine/pair_pass.hpp"
#include "engine/wall_pass.hpp"
#include "engine/reduction.hpp"
#include "engine/simulation.hpp"

namespace granlab::engine {

// The pair pass over one thread's share of the table: its blocks of candidates
// (kReductionBlock pairs each), then its mirrors (PairTable::arrange); it marks the opened and
// closed contacts' particles of its domain `particles` (PairPass::stale). On packs of
// kWidePackWidth lanes: 8 over two blocks of the table with AVX-512, else kPackWidth, one block
// each. The same bits either way (each lane has those of the one-contact law). Measured on the
// project's machines (docs/benchmark.md): the packs of 8 are 3–5 % faster than those of 4 with
// the 10k packing and the lab sample, and 5 % (1 thread) and 9 % (2 threads) faster with 40k,
// whose table streams from memory (measured before its rows' prefetch was issued). The law's
// variant (ledger, dashpots) is chosen here, once per share.
bool Simulation::pair_share(const Share blocks, const Share mirrors, const Share particles,
                            const double dt_eval) {
  const bool dashpots = cfg_.model.c_n > 0.0 || cfg_.model.c_s > 0.0;
  return cfg_.ledger ? (dashpots ? pair_share_as<true, true>(blocks, mirrors, particles, dt_eval)
                                 : pair_share_as<true, false>(blocks, mirrors, particles, dt_eval))
                     : (dashpots ? pair_share_as<false, true>(blocks, mirrors, particles, dt_eval)
                                 : pair_share_as<false, false>(blocks, mirrors, particles, dt_eval));
}

template <bool Ledger, bool Dashpots>
bool Simulation::pair_share_as(const Share blocks, const Share mirrors, const Share particles,
                               const double dt_eval) {
  const bool streamed = pairs_.size() * pairs_.columns.bytes_per_entry() > kStreamedColumnsBytes;
  return pair_share_on<kWidePackWidth, Ledger, Dashpots>(blocks, mirrors, particles, dt_eval,
                                                         streamed);
}

// The pair pass on packs of W lanes; stream_rows: the table's rows are fetched ahead
// (PairPass::prefetch_rows). In each block of candidates it stops where their gaps at the
// neighbour build exceed what the particles can have closed since (gap_closed_: a candidate
// whose gap then was g > 2 d, d the largest displacement since, is apart now, since the
// distance of two centres changes by at most the sum of their displacements). With the
// ledger, each block's dissipation is summed as its contacts are evaluated, in index order
// (pair_range), into its slot of the block sums (contacts_and_forces sized them): the same
// bits at any thread count. The mirrors run without it: their primaries' dissipation is the
// ledger's. Returns whether an overlap exceeded the blow-up limit.
template <int W, bool Ledger, bool Dashpots>
bool Simulation::pair_share_on(const Share blocks, const Share mirrors, const Share particles,
                               const double dt_eval, const bool stream_rows) {
  PairTable& t = pairs_;
  const std::size_t n = t.size();
  auto pass = [&]<bool WithLedger>() {
    return PairPass<W, WithLedger, Dashpots, kPackWidth>{
        inputs_.xr.data(), inputs_.vw.data(), t.i.data(),          t.j.data(),
        t.active.data(),   t.flags.data(),
        t.params.data(), &t.columns,       cfg_.model,           MinimumImage(box_),
        dt_eval,         cfg_.max_overlap_fraction,               t.stale.data(),
        stream_rows,     static_cast<std::uint32_t>(particles.begin),
        static_cast<std::uint32_t>(particles.end)};
  };
  contact::Dissipation* const sums = pair_dissipation_blocks_.data();
  bool over = false;
  const auto candidates = pass.template operator()<Ledger>();
  const double* const gap0 = t.gap_at_build.data();
  const double closed = gap_closed_;
  for (std::size_t b = blocks.begin; b < blocks.end; ++b) {
    const std::size_t begin = b * kReductionBlock, all = std::min(n, begin + kReductionBlock);
    // The candidates that may touch: the block's overlapping ones at the build, then those
    // whose gap then was at most `closed` (rounded up to whole packs), and all that were
    // evaluated since the build (they may be touching: reach). The others are apart, as they
    // were, and inactive: evaluated they would give what they hold, zero.
    const std::size_t near = static_cast<std::size_t>(
        std::partition_point(gap0 + begin, gap0 + all, [&](double g) { return g <= closed; }) -
        gap0);
    const std::size_t end = std::min(
        all, std::max<std::size_t>(t.reach[b], begin + (near - begin + W - 1) / W * W));
    t.reach[b] = static_cast<std::uint32_t>(end);
    contact::Dissipation sum{};
    over = pair_range(candidates, begin, end, sum) || over;
    if constexpr (Ledger) sums[b] = sum;
  }
  if (mirrors.begin < mirrors.end) {  // (their primaries' dissipation is the ledger's)
    contact::Dissipation none{};  // (not computed)
    over = pair_range(pass.template operator()<false>(), mirrors.begin, mirrors.end, none) || over;
  }
  return over;
}

// The wall pass over the wall contacts of particles [particles.begin, particles.end): a range
// of the wall table, which is stored by particle index. Returns whether an overlap exceeded
// the blow-up limit.
bool Simulation::wall_share(const Share particles, const double dt_eval, const bool stream) {
  return cfg_.ledger ? wall_share_as<true>(particles, dt_eval, stream)
                     : wall_share_as<false>(particles, dt_eval, stream);
}

template <bool Ledger>
bool Simulation::wall_share_as(const Share particles, const double dt_eval, const bool stream) {
  WallContactTable& t = wall_contacts_;
  WallPass<kPackWidth, Ledger> pass{
      P_.x.data(),        P_.v.data(),      P_.w.data(),      P_.radius.data(),
      t.p.data(),         t.wall.data(),    t.active.data(),  t.flags.data(),
      t.params.data(),    t.state.data(),   t.out.data(),     cfg_.model,
      cfg_.wall_model,    {},               {},               {},
      dt_eval,            cfg_.max_overlap_fraction,          t.sum_rows.data(),
      stream};
  for (int q = 0; q < walls::kWallCount; ++q) {
    const auto id = static_cast<walls::WallId>(q);
    const int a = walls::axis_of(id);
    pass.normal[q] = walls::inward_normal(id);
    pass.point[q][a] = walls_[q].position;
    pass.velocity[q][a] = wall_step_du_[q] / cfg_.dt;  // the velocity it moved at this step
  }
  const auto [begin, end] = t.entries_of(static_cast<std::uint32_t>(particles.begin),
                                         static_cast<std::uint32_t>(particles.end));
  return wall_range(pass, begin, end);
}

// The walls' forces, contact stiffnesses and contact counts, and with the ledger the wall
// contacts' dissipation of this step (wall_dissipation_), from the rows that the wall pass
// wrote (WallSumRow), by (particle id, wall): independent of threads and particle order. The
// dissipation is summed in blocks of kReductionBlock entries of that order, each in order,
// then the blocks in order (as block_sum, reduction.hpp). The sums are kept in locals: the
// walls' members would carry each of them through memory from one entry to the next. In id
// order the rows lie scattered over the table, half of them written by the other core on two
// threads: they are fetched kSumAhead entries ahead.
void Simulation::sum_wall_contacts() {
  std::array<Vec3, walls::kWallCount> force{};
  std::array<double, walls::kWallCount> stiffness{};
  std::array<int, walls::kWallCount> contacts{};
  const WallSumRow* const rows = wall_contacts_.sum_rows.data();
  const std::vector<std::uint32_t>& by_id = wall_contacts_.by_id;
  const std::size_t n = by_id.size();
  constexpr std::size_t kSumAhead = 16;  // entries
  contact::Dissipation dissipated{};
  for (std::size_t begin = 0; begin < n; begin += kReductionBlock) {
    contact::Dissipation block{};
    for (std::size_t e = begin; e < std::min(n, begin + kReductionBlock); ++e) {
      if (e + kSumAhead < n) __builtin_prefetch(rows + by_id[e + kSumAhead]);  // one line
      const std::uint32_t k = by_id[e];
      if (!wall_contacts_.active[k]) continue;
      const WallSumRow& c = rows[k];
      const int q = wall_contacts_.wall[k];
      force[q] += c.force;
      stiffness[q] += c.K_n;
      ++contacts[q];
      if (cfg_.ledger) block += c.dissipated;
    }
    dissipated += block;
  }
  for (int q = 0; q < walls::kWallCount; ++q) {
    walls_[q].force = force[q];
    walls_[q].contact_stiffness = stiffness[q];
    walls_[q].contacts = contacts[q];
  }
  wall_dissipation_ = dissipated;
}

}  // namespace granlab::engine
