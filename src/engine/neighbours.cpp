// Neighbour rebuild: optional Morton re-sort of the particles, Verlet pair search with the
// skin, wall-contact candidates, and transfer of every active contact's history to the new
// candidate of the same two particles.

#include <algorithm>
#include <cmath>
#include <tuple>
#include <utility>
#include <vector>

#include "core/parallel.hpp"

#include "engine/reduction.hpp"
#include "engine/simulation.hpp"
#include "neighbour/morton.hpp"
#include "neighbour/pair_search.hpp"

namespace granlab::engine {

void Simulation::rebuild_neighbours(bool allow_sort, bool sort_now) {
  const std::vector<ContactRecord> wall_history = wall_contacts_.records(P_.id);
  inputs_fresh_ = false;  // the particles may be reordered
  const bool sort = cfg_.sort_every > 0 && P_.size() > 1 &&
                    (sort_now || (allow_sort && builds_ % cfg_.sort_every == 0));
  std::vector<std::uint32_t> new_index;  // particle at old index o → its index now (if sorted)
  if (sort) {
    const double r_max = *std::max_element(P_.radius.begin(), P_.radius.end());
    const auto order = neighbour::morton_order(P_.x, P_.id, box_, 2.0 * r_max + skin_);
    P_.permute(order);
    new_index.resize(order.size());
    for (std::size_t k = 0; k < order.size(); ++k)
      new_index[order[k]] = static_cast<std::uint32_t>(k);
  }
  std::array<double, walls::kWallCount> wall_pos{};
  for (int q = 0; q < walls::kWallCount; ++q) wall_pos[q] = walls_[q].position;
  const PairTable before = std::move(pairs_);  // its contacts go to the new table (by particles)
  pairs_ = PairTable{};
  rebuild_tables(BuildFrame{P_.x, box_, wall_pos}, PairHistory{{}, &before, new_index},
                 wall_history);
  ++builds_;
}

void Simulation::rebuild_tables(const BuildFrame& at, const PairHistory& pair_history,
                                const std::vector<ContactRecord>& wall_history) {
  auto pairs = neighbour::find_pairs(at.x, P_.radius, at.box, skin_);
  // In each block of the table (kReductionBlock pairs of the (a, b) order, the unit the pair
  // pass shares among threads), the pairs that overlap now first, in (a, b) order, then the
  // rest by increasing gap: the contacts of the coming steps are consecutive, whole packs of
  // them (pair_pass.hpp), and the pair pass leaves out the end of the rest, whose gaps are
  // wider than the particles can have closed since (Simulation::pair_share_on). The blocks
  // stay alike in work and in space.
  const auto overlapping = [&](const neighbour::Pair& p) {
    const double reach = P_.radius[p.a] + P_.radius[p.b];
    return norm2(at.box.minimum_image(at.x[p.a] - at.x[p.b])) < reach * reach;
  };
  // The surface gap [m], less a margin far above its rounding (PairTable::gap_at_build).
  const auto gap_of = [&](const neighbour::Pair& p) {
    const double reach = P_.radius[p.a] + P_.radius[p.b];
    return std::sqrt(norm2(at.box.minimum_image(at.x[p.a] - at.x[p.b]))) -
           reach * (1.0 + 1e-9);
  };
  const std::size_t blocks = (pairs.size() + kReductionBlock - 1) / kReductionBlock;
  std::vector<double> gaps(pairs.size(), -1.0);
#pragma omp parallel for schedule(static) if (pairs.size() >= parallel_min_items())
  for (std::size_t b = 0; b < blocks; ++b) {
    const std::size_t begin = b * kReductionBlock;
    const std::size_t end = std::min(pairs.size(), begin + kReductionBlock);
    const auto first = pairs.begin() + static_cast<std::ptrdiff_t>(begin);
    const auto last = pairs.begin() + static_cast<std::ptrdiff_t>(end);
    const auto apart =
        static_cast<std::size_t>(std::stable_partition(first, last, overlapping) - pairs.begin());
    std::vector<std::pair<double, neighbour::Pair>> rest;  // (gap, pair)
    rest.reserve(end - apart);
    for (std::size_t k = apart; k < end; ++k) rest.emplace_back(gap_of(pairs[k]), pairs[k]);
    std::stable_sort(rest.begin(), rest.end(),
                     [](const auto& l, const auto& r) { return l.first < r.first; });
    for (std::size_t q = 0; q < rest.size(); ++q)
      std::tie(gaps[apart + q], pairs[apart + q]) = rest[q];
  }
  pairs_.rebuild(pairs, P_.id, pair_history);
  pairs_.gap_at_build = std::move(gaps);
  // A contact carried over (active) may lie among the rest, if it opened since it was last
  // evaluated: the pair pass evaluates it at least once (PairTable::reach).
  for (std::size_t k = 0; k < pairs.size(); ++k)
    if (pairs_.active[k]) pairs_.reach[k / kReductionBlock] = static_cast<std::uint32_t>(k + 1);

  std::vector<std::pair<std::uint32_t, std::uint8_t>> candidates;
  for (std::size_t i = 0; i < P_.size(); ++i) {
    for (int q = 0; q < walls::kWallCount; ++q) {
      if (!walls_[q].enabled) continue;
      const double gap = walls::centre_distance(static_cast<walls::WallId>(q), at.wall_pos[q], at.x[i]);
      if (gap - P_.radius[i] < skin_)
        candidates.emplace_back(static_cast<std::uint32_t>(i), static_cast<std::uint8_t>(q));
    }
  }
  wall_contacts_.rebuild(std::move(candidates), P_.id, wall_history);
  tracker_.reset(at.x);
  box_at_build_ = at.box;
  wall_pos_at_build_ = at.wall_pos;
}

}  // namespace granlab::engine
