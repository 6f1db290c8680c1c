// The contact passes: every candidate pair (pair_pass.hpp) and wall contact (wall_pass.hpp)
// evaluated through the contact law (src/contact) into contact-indexed arrays. Each contact is
// independent (parallel, any schedule); the per-particle sums are taken afterwards in a fixed
// order (step.cpp).

#include <algorithm>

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

// The pair table on packs of kPackWidth lanes, one block of the table each; or, where the
// build has wider packs (kWidePackWidth: 8 lanes with AVX-512) and the table stays in the cache
// from one step to the next, on packs of two blocks. The same bits either way (each lane has
// those of the one-contact law). Measured on the project's machines (docs/benchmark.md): the
// wide packs are 3–5 % faster with the 10k packing and the lab sample, and 8 lanes 6–13 %
// slower with 40k, whose table streams from memory.
template <bool Ledger, bool Dashpots>
void Simulation::evaluate_pairs(double dt_eval) {
  const bool streamed = pairs_.size() * pairs_.columns.bytes_per_entry() > kStreamedColumnsBytes;
  if constexpr (kWidePackWidth != kPackWidth)
    if (!streamed) return evaluate_pairs_on<kWidePackWidth, Ledger, Dashpots>(dt_eval, false);
  evaluate_pairs_on<kPackWidth, Ledger, Dashpots>(dt_eval, streamed);
}

// The pair pass on packs of W lanes; stream_rows: the table's rows are fetched ahead
// (PairPass::prefetch_rows).
template <int W, bool Ledger, bool Dashpots>
void Simulation::evaluate_pairs_on(double dt_eval, bool stream_rows) {
  PairTable& t = pairs_;
  const std::size_t n = t.size();
  const PairPass<W, Ledger, Dashpots, kPackWidth> pass{
      P_.x.data(),     P_.v.data(),      P_.w.data(),          P_.radius.data(),
      t.i.data(),      t.j.data(),       t.active.data(),      t.flags.data(),
      t.params.data(), &t.columns,       cfg_.model,           MinimumImage(box_),
      dt_eval,         cfg_.max_overlap_fraction,               t.stale.data(),
      stream_rows};
  // The table in the ledger's reduction blocks (reduction.hpp); with the ledger, each block's
  // dissipation is summed as its contacts are evaluated, in index order (pair_range): the
  // same bits at any thread count.
  const std::size_t blocks = (n + kReductionBlock - 1) / kReductionBlock;
  std::vector<contact::Dissipation>& sums = pair_dissipation_blocks_;
  if constexpr (Ledger) sums.assign(blocks, contact::Dissipation{});
  contact::Dissipation* const sums_out = sums.data();
  // Whole blocks per thread, balanced by busy time (thread_split.hpp).
  const bool bad = pair_split_.run(blocks, n >= parallel_min_items(), [&](const Share share) {
    bool over = false;
    for (std::size_t b = share.begin; b < share.end; ++b) {
      const std::size_t begin = b * kReductionBlock, end = std::min(n, begin + kReductionBlock);
      contact::Dissipation sum{};
      over = pair_range(pass, begin, end, sum) || over;
      if constexpr (Ledger) sums_out[b] = sum;
    }
    return over;
  });
  overlap_blown_ = overlap_blown_ || bad;
}

template <bool Ledger>
void Simulation::evaluate_walls(double dt_eval) {
  WallContactTable& t = wall_contacts_;
  const std::size_t n = t.size();
  WallPass<kPackWidth, Ledger> pass{
      P_.x.data(),        P_.v.data(),      P_.w.data(),      P_.radius.data(),
      t.p.data(),         t.wall.data(),    t.active.data(),  t.flags.data(),
      t.params.data(),    t.state.data(),   t.out.data(),     t.dissipation.data(),
      cfg_.model,         cfg_.wall_model,  {},               {},
      {},                 dt_eval,          cfg_.max_overlap_fraction};
  for (int q = 0; q < walls::kWallCount; ++q) {
    const auto id = static_cast<walls::WallId>(q);
    const int a = walls::axis_of(id);
    pass.normal[q] = walls::inward_normal(id);
    pass.point[q][a] = walls_[q].position;
    pass.velocity[q][a] = wall_step_du_[q] / cfg_.dt;  // the velocity it moved at this step
  }
  // A wall contact is a whole evaluation of the law, so a few hundred of them are worth
  // sharing (a lab sample of 10,000 spheres has about 3000 candidates). The touching ones are
  // those of the particles against the walls, unevenly spread over the table: the threads'
  // ranges of blocks of kPackWidth candidates follow their busy times (thread_split.hpp).
  constexpr std::size_t kShareFrom = 512;
  constexpr std::size_t W = kPackWidth;
  const std::size_t blocks = (n + W - 1) / W;
  const bool parallel = n >= std::min(kShareFrom, parallel_min_items());
  const bool bad = wall_split_.run(blocks, parallel, [&](const Share share) {
    return wall_range(pass, share.begin * W, std::min(n, share.end * W));
  });
  overlap_blown_ = overlap_blown_ || bad;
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
