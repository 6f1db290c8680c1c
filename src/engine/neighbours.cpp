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
  // Each pair's key (PairTable::gap_at_build): −1 where it overlaps (the pair pass's test), else
  // its surface gap [m] less a margin far above the rounding (≥ −1e-9 of the radii: after −1).
  const auto key_of = [&](const neighbour::Pair& p) {
    const double reach = P_.radius[p.a] + P_.radius[p.b];
    const double dist2 = norm2(at.box.minimum_image(at.x[p.a] - at.x[p.b]));
    return dist2 < reach * reach ? -1.0 : std::sqrt(dist2) - reach * (1.0 + 1e-9);
  };
  const std::size_t blocks = (pairs.size() + kReductionBlock - 1) / kReductionBlock;
  std::vector<double> gaps(pairs.size());
#pragma omp parallel for schedule(static) if (pairs.size() >= parallel_min_items())
  for (std::size_t b = 0; b < blocks; ++b) {
    const std::size_t begin = b * kReductionBlock;
    const std::size_t end = std::min(pairs.size(), begin + kReductionBlock);
    std::vector<std::pair<double, neighbour::Pair>> keyed;  // (key, pair), by key, stably
    keyed.reserve(end - begin);
    for (std::size_t k = begin; k < end; ++k) keyed.emplace_back(key_of(pairs[k]), pairs[k]);
    std::stable_sort(keyed.begin(), keyed.end(),
                     [](const auto& l, const auto& r) { return l.first < r.first; });
    for (std::size_t q = 0; q < keyed.size(); ++q)
      std::tie(gaps[begin + q], pairs[begin + q]) = keyed[q];
  }
  pairs_.rebuild(pairs, P_.id, pair_history);
  pairs_.gap_at_build = std::move(gaps);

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
