// Neighbour rebuild: optional Morton re-sort of the particles, Verlet pair search with the
// skin, wall-contact candidates, and transfer of every active contact's history by ids.

#include <algorithm>

#include "engine/simulation.hpp"
#include "neighbour/morton.hpp"
#include "neighbour/pair_search.hpp"

namespace granlab::engine {

void Simulation::rebuild_neighbours(bool allow_sort, bool sort_now) {
  const std::vector<ContactRecord> pair_history = pairs_.records(P_.id);
  const std::vector<ContactRecord> wall_history = wall_contacts_.records(P_.id);
  const bool sort = cfg_.sort_every > 0 && P_.size() > 1 &&
                    (sort_now || (allow_sort && builds_ % cfg_.sort_every == 0));
  if (sort) {
    const double r_max = *std::max_element(P_.radius.begin(), P_.radius.end());
    const auto order = neighbour::morton_order(P_.x, P_.id, box_, 2.0 * r_max + skin_);
    P_.permute(order);
  }
  std::array<double, walls::kWallCount> wall_pos{};
  for (int q = 0; q < walls::kWallCount; ++q) wall_pos[q] = walls_[q].position;
  rebuild_tables(BuildFrame{P_.x, box_, wall_pos}, pair_history, wall_history);
  ++builds_;
}

void Simulation::rebuild_tables(const BuildFrame& at,
                                const std::vector<ContactRecord>& pair_history,
                                const std::vector<ContactRecord>& wall_history) {
  const auto pairs = neighbour::find_pairs(at.x, P_.radius, at.box, skin_);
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
