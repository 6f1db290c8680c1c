// Neighbour rebuild: optional Morton re-sort of the particles, Verlet pair search with the
// skin, wall-contact candidates, and transfer of every active contact's history to the new
// candidate of the same two particles.

#include <algorithm>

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
  // pass shares among threads), the pairs that overlap now first, then the rest, each part in
  // (a, b) order: the contacts of the coming steps are then consecutive, whole packs of them
  // (pair_pass.hpp), the rest, mostly apart, costs only its gap test, and the blocks stay
  // alike in work and in space.
  const auto overlapping = [&](const neighbour::Pair& p) {
    const double reach = P_.radius[p.a] + P_.radius[p.b];
    return norm2(at.box.minimum_image(at.x[p.a] - at.x[p.b])) < reach * reach;
  };
  const std::size_t blocks = (pairs.size() + kReductionBlock - 1) / kReductionBlock;
#pragma omp parallel for schedule(static) if (pairs.size() >= parallel_min_items())
  for (std::size_t b = 0; b < blocks; ++b) {
    const std::size_t end = std::min(pairs.size(), (b + 1) * kReductionBlock);
    std::stable_partition(pairs.begin() + static_cast<std::ptrdiff_t>(b * kReductionBlock),
                          pairs.begin() + static_cast<std::ptrdiff_t>(end), overlapping);
  }
  pairs_.rebuild(pairs, P_.id, pair_history);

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
