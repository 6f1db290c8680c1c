// The energy ledger's per-step sums (energy_ledger.hpp), all deterministic block sums.

#include "contact/law.hpp"
#include "engine/reduction.hpp"
#include "engine/simulation.hpp"

namespace granlab::engine {

namespace {

struct ElasticSum {
  ElasticParts e;
  ElasticSum& operator+=(const ElasticSum& o) {
    e.normal += o.e.normal;
    e.tangential += o.e.tangential;
    e.rolling += o.e.rolling;
    e.twisting += o.e.twisting;
    return *this;
  }
};

struct KineticSum {
  double translation = 0.0, rotation = 0.0;
  KineticSum& operator+=(const KineticSum& o) {
    translation += o.translation;
    rotation += o.rotation;
    return *this;
  }
};

ElasticSum to_sum(const contact::ElasticEnergy& e) {
  return {{e.normal, e.tangential, e.rolling, e.twisting}};
}

}  // namespace

ElasticParts Simulation::elastic_energy_now() const {
  const Box box = box_;
  const ElasticSum pairs = block_sum<ElasticSum>(pairs_.size(), [&](std::size_t k) {
    if (!pairs_.active[k]) return ElasticSum{};
    const std::uint32_t i = pairs_.i[k], j = pairs_.j[k];
    const double u_n = P_.radius[i] + P_.radius[j] - norm(box.minimum_image(P_.x[i] - P_.x[j]));
    return to_sum(contact::elastic_energy(pairs_.params[k], pairs_.state[k], u_n));
  });
  const ElasticSum wall = block_sum<ElasticSum>(wall_contacts_.size(), [&](std::size_t k) {
    if (!wall_contacts_.active[k]) return ElasticSum{};
    const std::uint32_t i = wall_contacts_.p[k];
    const auto id = static_cast<walls::WallId>(wall_contacts_.wall[k]);
    const int a = walls::axis_of(id);
    const double gap = (P_.x[i][a] - walls_[wall_contacts_.wall[k]].position) *
                       walls::inward_normal(id)[a];
    return to_sum(contact::elastic_energy(wall_contacts_.params[k], wall_contacts_.state[k],
                                          P_.radius[i] - gap));
  });
  ElasticSum total = pairs;
  total += wall;
  return total.e;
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
  ledger_.kinetic_translation = k.translation;
  ledger_.kinetic_rotation = k.rotation;
}

void Simulation::accumulate_dissipation() {
  using contact::Dissipation;
  // The pairs' blocks were summed by evaluate_pairs (forces.cpp), in block order here.
  Dissipation pairs{};
  for (const Dissipation& b : pair_dissipation_blocks_) pairs += b;
  const Dissipation wall = block_sum<Dissipation>(wall_contacts_.size(), [&](std::size_t k) {
    return wall_contacts_.active[k] ? wall_contacts_.dissipation[k] : Dissipation{};
  });
  Dissipation s = pairs;
  s += wall;
  ledger_.plastic_sliding += s.plastic_s;
  ledger_.plastic_rolling += s.plastic_r;
  ledger_.plastic_twisting += s.plastic_t;
  ledger_.viscous += s.viscous;
  ledger_.wall_plastic += wall.plastic_s + wall.plastic_r + wall.plastic_t;
}

void Simulation::reset_ledger() {
  ledger_ = EnergyLedger{};
  compute_ledger_state();
  ledger_.elastic_start = ledger_.elastic.total();
  ledger_.kinetic_start = ledger_.kinetic();
}

}  // namespace granlab::engine
