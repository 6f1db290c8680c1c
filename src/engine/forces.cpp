// The contact passes: every candidate pair and wall contact evaluated through the contact law
// (src/contact) into contact-indexed arrays. Each contact is independent (parallel, any
// schedule); the per-particle sums are taken afterwards in a fixed order (step.cpp).

#include "core/parallel.hpp"
#include <algorithm>

#include "contact/law.hpp"
#include "contact/motion.hpp"
#include "contact/params.hpp"
#include "engine/simulation.hpp"

namespace granlab::engine {

namespace {
inline std::uint8_t flags_of(const contact::ContactResult& r) {
  return static_cast<std::uint8_t>((r.sliding ? kSliding : 0) | (r.rolling ? kRolling : 0) |
                                   (r.twisting ? kTwisting : 0));
}
}  // namespace

template <bool Ledger, bool Dashpots>
void Simulation::evaluate_pairs(double dt_eval) {
  PairTable& t = pairs_;
  const std::size_t n = t.size();
  const contact::ModelParams model = cfg_.model;
  const double frac = cfg_.max_overlap_fraction;
  const Vec3* x = P_.x.data();
  const Vec3* v = P_.v.data();
  const Vec3* w = P_.w.data();
  const double* r = P_.radius.data();
  const std::uint32_t* ti = t.i.data();
  const std::uint32_t* tj = t.j.data();
  std::uint8_t* active = t.active.data();
  std::uint8_t* flags = t.flags.data();
  contact::ContactParams* params = t.params.data();
  contact::ContactState* state = t.state.data();
  ContactForces* out = t.out.data();
  contact::Dissipation* diss = t.dissipation.data();
  const Box box = box_;
  int bad = 0;
#pragma omp parallel for schedule(static) reduction(| : bad) if (n >= parallel_min_items())
  for (std::size_t k = 0; k < n; ++k) {
    const std::uint32_t i = ti[k], j = tj[k];
    const Vec3 d = box.minimum_image(x[i] - x[j]);  // from j to i
    // Not touching (cheap test first, no sqrt): a contact that opened loses its history.
    const double reach = r[i] + r[j];
    const double dist2 = norm2(d);
    if (dist2 >= reach * reach) {
      if (active[k]) {
        active[k] = 0;
        flags[k] = 0;
        state[k] = {};
        out[k] = {};  // the per-particle sums add it unconditionally
      }
      continue;
    }
    if (!active[k]) {  // a new contact: parameters once, history from zero
      params[k] = contact::sphere_sphere_params(model, r[i], r[j]);
      state[k] = {};
      active[k] = 1;
    }
    // The law of src/contact, inline (contact-model.md §3–5).
    const contact::ContactMotion m =
        contact::sphere_sphere_motion_touching(d, dist2, v[i], w[i], r[i], v[j], w[j], r[j], dt_eval);
    const contact::ContactResult res = contact::evaluate_as<Ledger, Dashpots>(params[k], state[k], m);
    out[k] = {res.force_i, res.torque_i, res.torque_j};
    flags[k] = flags_of(res);
    if constexpr (Ledger) diss[k] = res.dissipated;
    bad |= m.u_n > frac * std::min(r[i], r[j]) ? 1 : 0;
  }
  overlap_blown_ = overlap_blown_ || bad != 0;
}

template <bool Ledger>
void Simulation::evaluate_walls(double dt_eval) {
  WallContactTable& t = wall_contacts_;
  const std::size_t n = t.size();
  const contact::ModelParams model = cfg_.model;
  const contact::WallModel wm = cfg_.wall_model;
  const double frac = cfg_.max_overlap_fraction;
  std::array<Vec3, walls::kWallCount> point{}, normal{}, velocity{};
  for (int q = 0; q < walls::kWallCount; ++q) {
    const auto id = static_cast<walls::WallId>(q);
    const int a = walls::axis_of(id);
    normal[q] = walls::inward_normal(id);
    point[q][a] = walls_[q].position;
    velocity[q][a] = wall_step_du_[q] / cfg_.dt;  // the velocity it moved at this step
  }
  int bad = 0;
#pragma omp parallel for schedule(static) reduction(| : bad) if (n >= parallel_min_items())
  for (std::size_t k = 0; k < n; ++k) {
    const std::uint32_t i = t.p[k];
    const int q = t.wall[k];
    const auto m = contact::sphere_wall_motion(P_.x[i], P_.v[i], P_.w[i], P_.radius[i], point[q],
                                               normal[q], velocity[q], dt_eval);
    if (!m) {
      if (t.active[k]) {
        t.active[k] = 0;
        t.flags[k] = 0;
        t.state[k] = {};
      }
      continue;
    }
    if (!t.active[k]) {
      t.params[k] = contact::sphere_wall_params(model, wm, P_.radius[i]);
      t.state[k] = {};
      t.active[k] = 1;
    }
    const contact::ContactResult res = contact::evaluate(t.params[k], t.state[k], *m, Ledger);
    t.out[k] = {res.force_i, res.torque_i, {}};
    t.flags[k] = flags_of(res);
    if constexpr (Ledger) t.dissipation[k] = res.dissipated;
    bad |= m->u_n > frac * P_.radius[i] ? 1 : 0;
  }
  overlap_blown_ = overlap_blown_ || bad != 0;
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
