#include "engine/simulation.hpp"

#include <algorithm>
#include <chrono>
#include <omp.h>
#include <cmath>
#include <cstdio>
#include <string>

#include "contact/law.hpp"
#include "core/error.hpp"
#include "walls/servo.hpp"

namespace granlab::engine {

using walls::WallId;

Simulation::Simulation(ParticleSet particles, const Box& box, const SimulationConfig& cfg)
    : Simulation(RestoreTag{}, std::move(particles), box, cfg) {
  init_walls();
  rebuild_neighbours(true);
  contacts_and_forces(0.0, false);  // forces of the initial configuration (no increments)
  check_time_step();
  reset_ledger();
}

Simulation::Simulation(RestoreTag, ParticleSet particles, const Box& box,
                       const SimulationConfig& cfg)
    : P_(std::move(particles)), box_(box), cfg_(cfg) {
  warn_ = [](const std::string& m) { std::fprintf(stderr, "granlab: warning: %s\n", m.c_str()); };
  validate_input();
  if (cfg_.skin > 0.0) {
    skin_ = cfg_.skin;
  } else {
    double sum = 0.0;
    for (double r : P_.radius) sum += r;
    skin_ = P_.size() > 0 ? 0.1 * 2.0 * sum / static_cast<double>(P_.size()) : 0.0;
  }
  for (std::size_t i = 0; i < P_.size(); ++i)
    for (int a = 0; a < 3; ++a) P_.x[i][a] = box_.wrap(a, P_.x[i][a]);
}

void Simulation::validate_input() const {
  if (!(cfg_.dt > 0.0)) throw Error("time step dt = " + std::to_string(cfg_.dt) + " s: must be > 0");
  if (cfg_.local_damping < 0.0 || cfg_.local_damping >= 1.0)
    throw Error("local damping alpha = " + std::to_string(cfg_.local_damping) +
                ": must lie in [0, 1)");
  for (int a = 0; a < 3; ++a) {
    if (!(box_.hi[a] > box_.lo[a]))
      throw Error("box axis " + std::to_string(a) + ": hi must exceed lo");
    if (!box_.periodic[a]) continue;
    for (std::size_t i = 0; i < P_.size(); ++i) {
      const double xa = P_.x[i][a];
      if (!(xa >= box_.lo[a] - box_.length(a) && xa < box_.hi[a] + box_.length(a)))
        throw Error("particle id " + std::to_string(P_.id[i]) + " lies more than one period "
                    "outside the periodic box on axis " + std::to_string(a));
    }
  }
}

// The servo settings s with the default cap where s has none: 0.01 r_min per step [m/s].
walls::ServoSettings Simulation::with_default_cap(walls::ServoSettings s) const {
  if (s.max_speed <= 0.0) {
    double r_min = 0.0;
    if (P_.size() > 0) r_min = *std::min_element(P_.radius.begin(), P_.radius.end());
    s.max_speed = 0.01 * r_min / cfg_.dt;
  }
  return s;
}

void Simulation::init_walls() {
  const walls::ServoSettings servo = with_default_cap(cfg_.servo);
  for (int w = 0; w < walls::kWallCount; ++w) {
    const auto id = static_cast<WallId>(w);
    const int a = walls::axis_of(id);
    walls::Wall& wall = walls_[w];
    wall.enabled = !box_.periodic[a] && cfg_.wall_enabled[w];
    wall.position = walls::is_upper(id) ? box_.hi[a] : box_.lo[a];
    wall.start_position = wall.position;
    wall.servo = servo;
  }
}

void Simulation::step(std::int64_t n) {
  if (!governor_) {
    for (std::int64_t s = 0; s < n; ++s) step_once();
    return;
  }
  // Thread-count governor (thread_governor.hpp): the same bits at any count. It is told the
  // wall time of every step.
  int current = 0;
  for (std::int64_t s = 0; s < n; ++s) {
    const int t = governor_->threads();
    if (t != current) omp_set_num_threads(current = t);
    const auto t0 = std::chrono::steady_clock::now();
    step_once();
    governor_->record(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  omp_set_num_threads(governor_->max_threads());
}

void Simulation::set_thread_governor(int max_threads, const ThreadGovernor::Settings& settings) {
  if (max_threads <= 1) {
    governor_.reset();
    return;
  }
  governor_ = std::make_shared<ThreadGovernor>(max_threads, settings);
}

void Simulation::add_particles(const std::vector<NewParticle>& add) {
  for (const NewParticle& q : add) {
    P_.add_particle(q.x, q.radius, q.density, q.layer, q.v, q.w);
    for (int a = 0; a < 3; ++a) P_.x.back()[a] = box_.wrap(a, P_.x.back()[a]);
  }
  validate_input();
  rebuild_neighbours(true, true);  // the new particles sorted in among the others
  check_time_step();
}

// --- walls -----------------------------------------------------------------------------------

namespace {
void require_wall_axis(const Box& box, WallId w) {
  if (box.periodic[walls::axis_of(w)])
    throw Error(std::string("wall ") + std::string(walls::wall_name(w)) +
                " is on a periodic axis: periodic axes have no walls");
}
}  // namespace

void Simulation::set_wall_fixed(WallId w) {
  require_wall_axis(box_, w);
  walls_[static_cast<int>(w)].mode = walls::WallMode::fixed;
  walls_[static_cast<int>(w)].velocity = 0.0;
}

void Simulation::set_wall_velocity(WallId w, double velocity) {
  require_wall_axis(box_, w);
  walls_[static_cast<int>(w)].mode = walls::WallMode::velocity;
  walls_[static_cast<int>(w)].velocity = velocity;
}

void Simulation::set_wall_servo(WallId w, double target_stress) {
  set_wall_servo(w, target_stress, cfg_.servo);  // the run's own settings, not a stage's
}

void Simulation::set_wall_servo(WallId w, double target_stress, const walls::ServoSettings& s) {
  require_wall_axis(box_, w);
  walls::Wall& wall = walls_[static_cast<int>(w)];
  wall.mode = walls::WallMode::servo;
  wall.target_stress = target_stress;
  wall.servo = with_default_cap(s);
}

void Simulation::set_affine_axis(int axis) {
  if (axis < -1 || axis > 2) throw Error("affine axis " + std::to_string(axis) + ": must be 0, 1, 2 or -1");
  if (axis >= 0 && box_.periodic[axis])
    throw Error("affine axis " + std::to_string(axis) + ": the axis is periodic (no walls)");
  affine_axis_ = axis;
}

void Simulation::set_wall_position(WallId w, double position) {
  require_wall_axis(box_, w);
  walls_[static_cast<int>(w)].position = position;
  update_box_from_walls();
  rebuild_neighbours(false);  // wall-contact candidates for the new position
}

double Simulation::wall_area(WallId w) const {
  const int a = walls::axis_of(w);
  return box_.length((a + 1) % 3) * box_.length((a + 2) % 3);  // current extents
}

double Simulation::wall_stress(WallId w) const {
  return walls::normal_stress(w, walls_[static_cast<int>(w)], wall_area(w));
}

double Simulation::wall_velocity_for_step(int w) const {
  const walls::Wall& wall = walls_[w];
  switch (wall.mode) {
    case walls::WallMode::fixed:
      return 0.0;
    case walls::WallMode::velocity:
      return wall.velocity;
    case walls::WallMode::servo: {
      const auto id = static_cast<WallId>(w);
      const double k = wall.servo.measured_stiffness
                           ? std::min(wall.contact_stiffness, wall.response_stiffness)
                           : wall.contact_stiffness;
      const double out = walls::servo_outward_speed(wall_stress(id), wall.target_stress,
                                                    wall_area(id), k, cfg_.dt,
                                                    wall.servo.relaxation, wall.servo.max_speed);
      return walls::is_upper(id) ? out : -out;  // outward = +axis for the upper wall
    }
  }
  return 0.0;
}

void Simulation::update_box_from_walls() {
  for (int a = 0; a < 3; ++a) {
    if (box_.periodic[a]) continue;
    box_.lo[a] = walls_[2 * a].position;
    box_.hi[a] = walls_[2 * a + 1].position;
  }
}

// --- model -----------------------------------------------------------------------------------

// New parameters for every active contact of `table` (params_of(k)); the springs of directions
// that no longer exist are emptied, in the order `order` (empty: table order). Returns the
// change of stored elastic energy [J].
template <class Table, class ParamsOf, class OverlapOf>
double reassign_params(Table& table, ParamsOf params_of, OverlapOf overlap_of,
                       std::span<const std::uint32_t> order = {}) {
  double before = 0.0, after = 0.0;
  for (std::size_t e = 0; e < table.size(); ++e) {
    const std::size_t k = order.empty() ? e : order[e];
    if (!table.active[k]) continue;
    const double u_n = overlap_of(k);
    contact::ContactState s = table.state_of(k);
    before += contact::elastic_energy(table.params[k], s, u_n).total();
    table.set_params(k, params_of(k));
    if (table.params[k].K_s <= 0.0) s.F_s = {};  // a spring that no longer exists holds nothing
    if (table.params[k].K_r <= 0.0) s.M_r = {};
    if (table.params[k].K_t <= 0.0) s.M_t = 0.0;
    table.set_state(k, s);
    after += contact::elastic_energy(table.params[k], s, u_n).total();
  }
  return after - before;
}

void Simulation::set_model(const contact::ModelParams& m) {
  cfg_.model = m;
  const double change = reassign_params(
      pairs_,
      [&](std::size_t k) {
        return contact::sphere_sphere_params(m, P_.radius[pairs_.i[k]], P_.radius[pairs_.j[k]]);
      },
      [&](std::size_t k) { return pair_overlap(k); });
  set_wall_model(cfg_.wall_model);  // wall params depend on the model too (E, ξ, β, ζ_c)
  ledger_.W_model += change;
  check_time_step();
}

void Simulation::set_wall_model(const contact::WallModel& wm) {
  cfg_.wall_model = wm;
  ledger_.W_model += reassign_params(
      wall_contacts_,
      [&](std::size_t k) {
        return contact::sphere_wall_params(cfg_.model, wm, P_.radius[wall_contacts_.p[k]]);
      },
      [&](std::size_t k) { return wall_overlap(k); }, wall_contacts_.by_id);
}

// --- contact geometry (the one place each formula is written) -------------------------------

Vec3 Simulation::pair_separation(std::size_t k) const {
  return box_.minimum_image(P_.x[pairs_.i[k]] - P_.x[pairs_.j[k]]);
}

double Simulation::pair_overlap(std::size_t k) const {
  return P_.radius[pairs_.i[k]] + P_.radius[pairs_.j[k]] - norm(pair_separation(k));
}

double Simulation::wall_centre_distance(std::size_t k) const {
  const auto id = static_cast<WallId>(wall_contacts_.wall[k]);
  return walls::centre_distance(id, walls_[wall_contacts_.wall[k]].position,
                                P_.x[wall_contacts_.p[k]]);
}

double Simulation::wall_overlap(std::size_t k) const {
  return P_.radius[wall_contacts_.p[k]] - wall_centre_distance(k);
}

void Simulation::set_ledger(bool on) {
  cfg_.ledger = on;
  if (on) reset_ledger();
}

// --- contacts --------------------------------------------------------------------------------

std::size_t Simulation::contact_count() const {
  const auto candidates_end = pairs_.active.begin() + static_cast<std::ptrdiff_t>(pairs_.size());
  return static_cast<std::size_t>(std::count(pairs_.active.begin(), candidates_end, 1));
}

std::size_t Simulation::wall_contact_count() const {
  return static_cast<std::size_t>(
      std::count(wall_contacts_.active.begin(), wall_contacts_.active.end(), 1));
}

namespace {
double ratio(double value, double cap) { return cap > 0.0 ? value / cap : 0.0; }

void fill_limits(ContactView& c, std::uint8_t flags) {
  const contact::ContactParams& p = *c.params;
  const contact::ContactState& s = c.state;
  c.F_s = s.F_s;
  c.M_r = s.M_r;
  c.M_t = s.M_t;
  c.sliding = flags & kSliding;
  c.rolling = flags & kRolling;
  c.twisting = flags & kTwisting;
  if (p.K_s > 0.0) c.sliding_ratio = ratio(norm(s.F_s), p.mu * c.F_n_elastic);
  if (p.K_r > 0.0) c.rolling_ratio = ratio(norm(s.M_r), p.roll_cap_per_Fn * c.F_n_elastic);
  if (p.K_t > 0.0) c.twisting_ratio = ratio(std::abs(s.M_t), p.twist_cap_per_Fn * c.F_n_elastic);
}
}  // namespace

void Simulation::for_each_contact(const std::function<void(const ContactView&)>& visit) const {
  for (std::size_t k = 0; k < pairs_.size(); ++k) {
    if (!pairs_.active[k]) continue;
    const std::uint32_t i = pairs_.i[k], j = pairs_.j[k];
    ContactView c;
    c.id_i = P_.id[i];
    c.id_j = P_.id[j];
    c.index_i = i;
    c.index_j = j;
    const Vec3 d = pair_separation(k);
    c.normal = d / norm(d);
    c.overlap = pair_overlap(k);
    c.contact_point = P_.x[i] - c.normal * (P_.radius[i] - 0.5 * c.overlap);
    c.force_i = pairs_.out_of(k).force_i;
    c.params = &pairs_.params[k];
    c.state = pairs_.state_of(k);
    c.F_n_elastic = c.params->K_n * c.overlap;
    fill_limits(c, pairs_.flags[k]);
    visit(c);
  }
  for (const std::uint32_t k : wall_contacts_.by_id) {  // by (particle id, wall)
    if (!wall_contacts_.active[k]) continue;
    const std::uint32_t i = wall_contacts_.p[k];
    ContactView c;
    c.is_wall = true;
    c.wall = static_cast<WallId>(wall_contacts_.wall[k]);
    c.id_i = P_.id[i];
    c.index_i = i;
    c.normal = walls::inward_normal(c.wall);
    const double gap = wall_centre_distance(k);
    c.overlap = P_.radius[i] - gap;
    c.contact_point = P_.x[i] - c.normal * gap;
    c.force_i = wall_contacts_.out[k].force_i;
    c.params = &wall_contacts_.params[k];
    c.state = wall_contacts_.state[k];
    c.F_n_elastic = c.params->K_n * c.overlap;
    fill_limits(c, wall_contacts_.flags[k]);
    visit(c);
  }
}

}  // namespace granlab::engine
