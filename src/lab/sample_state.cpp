#include "lab/sample_state.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "measurements/measured_contact.hpp"
#include "measurements/inertial_number.hpp"
#include "measurements/void_ratio.hpp"

namespace granlab::lab {

using walls::WallId;

measurements::WallBox wall_box(const engine::Simulation& sim) {
  measurements::WallBox b;
  for (int a = 0; a < 3; ++a) {
    b.lo[a] = sim.wall(static_cast<WallId>(2 * a)).position;
    b.hi[a] = sim.wall(static_cast<WallId>(2 * a + 1)).position;
  }
  return b;
}

measurements::WallForces wall_forces(const engine::Simulation& sim) {
  auto f = [&](WallId w) { return dot(sim.wall(w).force, walls::inward_normal(w)); };
  return {f(WallId::x_lo), f(WallId::x_hi), f(WallId::y_lo),
          f(WallId::y_hi), f(WallId::z_lo), f(WallId::z_hi)};
}

double servo_error(const engine::Simulation& sim) {
  double worst = 0.0;
  for (int k = 0; k < walls::kWallCount; ++k) {
    const auto w = static_cast<WallId>(k);
    const walls::Wall& wall = sim.wall(w);
    if (wall.mode != walls::WallMode::servo || wall.target_stress <= 0.0) continue;
    worst = std::max(worst, std::abs(sim.wall_stress(w) - wall.target_stress) / wall.target_stress);
  }
  return worst;
}

namespace {
std::vector<measurements::MeasuredContact> pair_views(const engine::Simulation& sim,
                                                      std::vector<Vec3>* all_forces) {
  std::vector<measurements::MeasuredContact> views;
  views.reserve(sim.contact_count());
  sim.for_each_contact([&](const engine::ContactView& c) {
    if (all_forces) all_forces->push_back(c.force_i);
    if (c.is_wall) return;
    measurements::MeasuredContact v;
    v.i = c.index_i;
    v.j = c.index_j;
    v.point = c.contact_point;
    v.normal = c.normal;
    v.force = c.force_i;
    v.sliding_ratio = c.sliding_ratio;
    v.rolling_ratio = c.rolling_ratio;
    v.twisting_ratio = c.twisting_ratio;
    views.push_back(v);
  });
  return views;
}
}  // namespace

std::vector<measurements::MeasuredContact> contact_views(const engine::Simulation& sim) {
  return pair_views(sim, nullptr);
}

double unbalanced_ratio(const engine::Simulation& sim) {
  std::vector<Vec3> forces;
  pair_views(sim, &forces);
  return measurements::unbalanced_force_ratio(sim.particles().force, forces);
}

double equilibrium_ratio(const engine::Simulation& sim, double stress_scale_Pa) {
  std::vector<Vec3> forces;
  pair_views(sim, &forces);
  const double d = mean_diameter(sim);
  return measurements::unbalanced_force_ratio(sim.particles().force, forces,
                                              stress_scale_Pa * d * d);
}

double motion_per_step(const engine::Simulation& sim) {
  const auto& P = sim.particles();
  if (P.size() == 0) return 0.0;
  double s = 0.0;
  for (std::size_t i = 0; i < P.size(); ++i) s += norm(P.v[i]) + P.radius[i] * norm(P.w[i]);
  return s / static_cast<double>(P.size()) * sim.config().dt / mean_diameter(sim);
}

double mean_diameter(const engine::Simulation& sim) {
  const auto& r = sim.particles().radius;
  double s = 0.0;
  for (double x : r) s += 2.0 * x;
  return r.empty() ? 0.0 : s / static_cast<double>(r.size());
}

SampleState measure(const engine::Simulation& sim, const ShearReference& ref) {
  SampleState s;
  s.step = sim.step_count();
  s.time_s = sim.time();
  s.box = wall_box(sim);
  // Before shearing there is no reference: strains are zero (measured against the box itself).
  s.strain = measurements::wall_strain(ref.volume_m3 > 0.0 ? ref.box : s.box, s.box);
  s.stress = measurements::wall_stress(wall_forces(sim), s.box);
  s.void_ratio = measurements::void_ratio(s.box, sim.particles().radius);
  std::vector<Vec3> forces;
  const auto views = pair_views(sim, &forces);
  s.coordination = measurements::coordination(views, sim.particles().size());
  s.limits = measurements::limit_fractions(views);
  s.unbalanced_ratio = measurements::unbalanced_force_ratio(sim.particles().force, forces);
  const engine::EnergyLedger& L = sim.ledger();
  const double V = ref.volume_m3 > 0.0 ? ref.volume_m3 : s.box.volume_m3();
  s.E_n = L.elastic.E_n / V;
  s.E_s = L.elastic.E_s / V;
  s.E_r = L.elastic.E_r / V;
  s.E_t = L.elastic.E_t / V;
  s.E_k = L.E_k() / V;
  s.D_s = L.dissipated.D_s / V;
  s.D_r = L.dissipated.D_r / V;
  s.D_t = L.dissipated.D_t / V;
  s.D_damp = L.D_damp / V;
  s.D_visc = L.dissipated.D_visc / V;
  s.W = L.W / V;
  s.balance_error = L.balance_error();
  s.inertial_number =
      ref.strain_rate > 0.0
          ? measurements::inertial_number(ref.strain_rate, mean_diameter(sim), ref.density,
                                          s.stress.p)
          : std::numeric_limits<double>::quiet_NaN();
  s.servo_error = servo_error(sim);
  return s;
}

}  // namespace granlab::lab
