// The energy ledger's per-step sums (energy_ledger.hpp), all deterministic block sums.

#include "contact/law.hpp"
#include "engine/reduction.hpp"
#include "engine/simulation.hpp"

namespace granlab::engine {

namespace {

struct KineticSum {
  double translation = 0.0, rotation = 0.0;
  KineticSum& operator+=(const KineticSum& o) {
    translation += o.translation;
    rotation += o.rotation;
    return *this;
  }
};

}  // namespace

contact::ElasticEnergy Simulation::elastic_energy_now() const {
  using contact::ElasticEnergy;
  ElasticEnergy total = block_sum<ElasticEnergy>(pairs_.size(), [&](std::size_t k) {
    if (!pairs_.active[k]) return ElasticEnergy{};
    return contact::elastic_energy(pairs_.params[k], pairs_.state_of(k), pair_overlap(k));
  });
  total += block_sum<ElasticEnergy>(wall_contacts_.size(), [&](std::size_t e) {
    const std::uint32_t k = wall_contacts_.by_id[e];  // by (particle id, wall)
    if (!wall_contacts_.active[k]) return ElasticEnergy{};
    return contact::elastic_energy(wall_contacts_.params[k], wall_contacts_.state[k],
                                   wall_overlap(k));
  });
  return total;
}

const EnergyLedger& Simulation::ledger() const {
  if (cfg_.ledger) compute_ledger_state();
  return ledger_;
}

void Simulation::compute_ledger_state() const {
  ledger_.elastic = elastic_energy_now();
  const KineticSum k = block_sum<KineticSum>(P_.size(), [&](std::size_t i) {
    return KineticSum{0.5 * P_.mass[i] * norm2(P_.v[i]), 0.5 * P_.inertia[i] * norm2(P_.w[i])};
  });
  ledger_.E_k_translation = k.translation;
  ledger_.E_k_rotation = k.rotation;
}

void Simulation::accumulate_dissipation() {
  using contact::Dissipation;
  // The pairs' blocks were summed by pair_share (forces.cpp), in block order here.
  Dissipation pairs{};
  for (const Dissipation& b : pair_dissipation_blocks_) pairs += b;
  const Dissipation wall = wall_dissipation_;  // summed by sum_wall_contacts (forces.cpp)
  Dissipation s = pairs;
  s += wall;
  ledger_.dissipated += s;
  ledger_.D_p_walls += wall.D_s + wall.D_r + wall.D_t;
}

void Simulation::reset_ledger() {
  ledger_ = EnergyLedger{};
  compute_ledger_state();
  ledger_.E_e_start = ledger_.elastic.total();
  ledger_.E_k_start = ledger_.E_k();
}

}  // namespace granlab::engine
