#pragma once
// granlab::engine::Simulation — the DEM engine behind the virtual lab.
//
//   ParticleSet ps;  ps.add_particle(x, r, rho);  ...
//   Box box{lo, hi, {false, false, false}};      // walls on non-periodic axes at lo / hi
//   SimulationConfig cfg;  cfg.dt = 1e-2;  cfg.model = ...;
//   Simulation sim(std::move(ps), box, cfg);
//   sim.set_wall_servo(WallId::z_hi, 50e3);      // or set_wall_velocity / set_wall_fixed
//   sim.step(1000);
//   sim.wall_stress(WallId::z_hi);  sim.ledger().balance_error();
//   sim.for_each_contact([](const ContactView& c) { ... });
//   sim.save("state.bin");  auto again = Simulation::restore("state.bin");
//
// One step (velocity Verlet, step.cpp): integrate-first-half → walls → neighbours → contacts →
// forces/gather → damping → integrate-second-half → measurements/ledger. Results are
// bit-identical at any thread count, on repeat, with or without the ledger, with or without
// particle re-sorting, and across save/restore. See docs/engine.md.

#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "core/box.hpp"
#include "engine/config.hpp"
#include "engine/contact_table.hpp"
#include "engine/pair_inputs.hpp"
#include "engine/contact_view.hpp"
#include "engine/energy_ledger.hpp"
#include "engine/particles.hpp"
#include "engine/phase_times.hpp"
#include "engine/thread_governor.hpp"
#include "engine/thread_split.hpp"
#include "integration/critical_timestep.hpp"
#include "neighbour/displacement.hpp"
#include "walls/wall.hpp"

namespace granlab::engine {

class Simulation {
 public:
  // Walls of non-periodic axes start at box.lo / box.hi (enabled per cfg.wall_enabled).
  // Builds the neighbour lists, evaluates the initial forces (no increments) and checks Δt.
  // Throws granlab::Error on bad input (Δt ≤ 0, particle outside a periodic box, ...).
  Simulation(ParticleSet particles, const Box& box, const SimulationConfig& cfg);

  // Advance n steps. Throws granlab::Error naming the step and particle id on a blow-up.
  void step(std::int64_t n = 1);
  // Up to max_threads OpenMP threads, each stretch of steps with whichever of one thread and
  // max_threads was faster in the last short timed trial (thread_governor.hpp); ≤ 1: off (the
  // steps run with the caller's OpenMP setting). Results do not depend on it. `settings`:
  // the governor's (ThreadGovernor::Settings; its compare_steps makes it a measurement).
  void set_thread_governor(int max_threads, const ThreadGovernor::Settings& settings = {});
  const ThreadGovernor* thread_governor() const { return governor_.get(); }  // null when off
  // Time each phase of the step from now on (true; the sums restart) or stop timing (false).
  void set_phase_timing(bool on) { phase_times_ = on ? std::make_shared<PhaseTimes>() : nullptr; }
  PhaseTimes phase_times() const { return phase_times_ ? *phase_times_ : PhaseTimes{}; }

  // --- particles -----------------------------------------------------------------------------
  struct NewParticle {
    Vec3 x;                 // centre [m]
    double radius = 0.0;    // [m]
    double density = 0.0;   // [kg/m³]
    int layer = 0;          // layer tag
    Vec3 v{}, w{};          // velocity [m/s], angular velocity [rad/s]
  };
  // Add particles (ids continue after the existing ones; neighbour lists are rebuilt at once).
  // Their kinetic energy enters the ledger's current state, not its start: call reset_ledger()
  // afterwards when the ledger should restart from here.
  void add_particles(const std::vector<NewParticle>& add);

  // --- walls ---------------------------------------------------------------------------------
  void set_wall_fixed(walls::WallId w);
  void set_wall_velocity(walls::WallId w, double velocity);  // along +axis [m/s]
  // Servo to a target stress, compressive > 0 [Pa], with the run's settings (cfg.servo) or
  // with settings of its own (max_speed 0: 0.01 r_min / Δt).
  void set_wall_servo(walls::WallId w, double target_stress);
  void set_wall_servo(walls::WallId w, double target_stress, const walls::ServoSettings& s);
  // Affine following along an axis (0, 1, 2; −1 = off): while on, every step the particles'
  // coordinates on that axis are mapped affinely from the box between its two walls before
  // the walls moved to the box after, x ← lo' + (x − lo) L'/L: the assembly is compressed or
  // stretched homogeneously with the walls (LAMMPS "remap x"), instead of the deformation
  // travelling in from the moving wall. Velocities are kept; the work of the mapping is not
  // in the ledger.
  void set_affine_axis(int axis);
  int affine_axis() const { return affine_axis_; }
  // Put a wall at a position [m] at once (e.g. lift the top wall before adding a layer). Not
  // counted as boundary work (a jump has no defined force path): reset the ledger afterwards.
  void set_wall_position(walls::WallId w, double position);
  const walls::Wall& wall(walls::WallId w) const { return walls_[static_cast<int>(w)]; }
  double wall_area(walls::WallId w) const;    // product of the current extents of the other axes [m²]
  double wall_stress(walls::WallId w) const;  // normal stress on the wall, compressive > 0 [Pa]

  // --- model ---------------------------------------------------------------------------------
  // Change the law of all existing and future contacts (e.g. the lab's "alternation": new β
  // and μ). Params are re-derived, history kept; the jump in stored energy goes into the
  // ledger as model_change. Re-checks Δt.
  void set_model(const contact::ModelParams& m);
  void set_wall_model(const contact::WallModel& w);
  void set_local_damping(double alpha) { cfg_.local_damping = alpha; }
  // FIRE relaxation on or off (config.hpp); switching it on starts it afresh (a = alpha_start).
  void set_fire(const FireSettings& f);
  const FireState& fire_state() const { return fire_; }
  void set_ledger(bool on);  // switching on restarts the ledger (reset_ledger)

  // --- contacts ------------------------------------------------------------------------------
  // Visit every current contact (sphere–sphere first, then sphere–wall).
  void for_each_contact(const std::function<void(const ContactView&)>& visit) const;
  std::size_t contact_count() const;       // sphere–sphere contacts (u_n > 0)
  std::size_t wall_contact_count() const;  // sphere–wall contacts
  std::size_t candidate_pairs() const { return pairs_.size(); }
  std::int64_t neighbour_builds() const { return builds_; }

  // --- state ---------------------------------------------------------------------------------
  const ParticleSet& particles() const { return P_; }
  const Box& box() const { return box_; }
  const SimulationConfig& config() const { return cfg_; }
  std::int64_t step_count() const { return step_; }
  double time() const { return static_cast<double>(step_) * cfg_.dt; }  // [s]
  // The ledger; its current stored energies (elastic, kinetic) are computed when it is read.
  const EnergyLedger& ledger() const;
  void reset_ledger();  // start the ledger afresh from the current state
  // Critical step estimate from the current contacts (critical_timestep.hpp).
  integration::CriticalStep critical_time_step() const;
  // Where warnings go (default: stderr).
  void set_warning_handler(std::function<void(const std::string&)> h) { warn_ = std::move(h); }

  // --- checkpoint ----------------------------------------------------------------------------
  // Binary file of the full state (particles, contact histories, walls, ledger, step count,
  // config). A restored run continues bit-identically to an uninterrupted one.
  // `label`: the caller's text saved inside the file, `data`: the caller's bytes (e.g. the lab
  // run's record, runs/run_record.hpp); restore gives both back.
  void save(const std::string& path, const std::string& label = {},
            const std::string& data = {}) const;
  static Simulation restore(const std::string& path, std::string* label = nullptr,
                            std::string* data = nullptr);

 private:
  struct RestoreTag {};
  Simulation(RestoreTag, ParticleSet particles, const Box& box, const SimulationConfig& cfg);
  void validate_input() const;
  void init_walls();

  // The step phases (step.cpp).
  void step_once();
  // This step's affine following of the walls (set_affine_axis): on `axis`,
  // x ← lo1 + (x − lo0) · scale, when the walls of that axis moved (on).
  struct AffineMap {
    bool on = false;
    int axis = 0;
    double lo0 = 0.0, lo1 = 0.0, scale = 1.0;  // [m], [m], [-]
  };
  AffineMap move_walls();  // the walls' move, and the particles' affine following of it
  void integrate_first_half(AffineMap map);
  void update_neighbours();
  // The contact law on every wall contact and candidate pair, then per particle the forces
  // gathered, local damping and (kick) the second half kick (ledger: the dissipation, D_d,
  // W_g), in one parallel region (step.cpp). Returns the seconds the first thread spent in
  // the contact law (for the phase times).
  double contacts_and_forces(double dt_eval, bool kick);
  void sum_contact_forces(std::size_t p, Vec3& f, Vec3& m);  // step.cpp
  // The force phase on one block of kParticleBlock particles (step.cpp).
  struct ForceMode {
    bool damped;  // the local damping's terms are computed (else they are all +0)
    bool kick;    // the second half kick
    bool gravity; // a body force (else g = 0: its force and work, exact zeros, are left out)
  };
  void force_block(std::size_t b, ForceMode mode);
  template <bool Damped, bool Ledger, bool Gravity> void force_block_as(std::size_t b, bool kick);
  void book_keeping();  // step.cpp: boundary work, wall response stiffness, ledger dissipation
  void relax_fire();  // fire.cpp

  // Helpers.
  // Rebuild the lists; Morton re-sort every cfg.sort_every builds (allow_sort), or now
  // (sort_now: new particles); never when cfg.sort_every = 0. Any order gives the same
  // trajectory.
  void rebuild_neighbours(bool allow_sort, bool sort_now = false);  // neighbours.cpp
  // What a build is made from: the positions, the box and the wall positions then (a restore
  // passes the saved ones of the last build, so that its lists are the same lists).
  struct BuildFrame {
    std::span<const Vec3> x;
    Box box;
    std::array<double, walls::kWallCount> wall_pos;
  };
  void rebuild_tables(const BuildFrame& at, const PairHistory& pair_history,
                      const std::vector<ContactRecord>& wall_history);
  // The table's domains for a team of `team` threads (PairTable::arrange): arranged again when
  // the team changes, after a rebuild, and every kDomainPeriod steps when the threads' busy
  // times have moved the boundaries by a block (step.cpp).
  void arrange_domains(int team);
  // Thread me's particles of a team of `threads`: its domain's, or (no domains for this
  // team) an equal share, in whole packs but the last [particle indices].
  Share particle_share(int threads, int me) const;
  // The pair pass over one thread's share of the pair table: the candidates' blocks
  // (kReductionBlock) `blocks`, then the mirror entries `mirrors`, for the thread whose domain
  // is the particles `particles` (those whose `stale` marks it writes); the wall pass over the
  // wall contacts of the particles `particles` (all: in table order). Each returns whether an
  // overlap exceeded the blow-up limit (forces.cpp).
  bool pair_share(Share blocks, Share mirrors, Share particles, double dt_eval);
  template <bool Ledger, bool Dashpots>
  bool pair_share_as(Share blocks, Share mirrors, Share particles, double dt_eval);
  template <int W, bool Ledger, bool Dashpots>
  bool pair_share_on(Share blocks, Share mirrors, Share particles, double dt_eval, bool stream_rows);
  // stream: the walls' sums' rows stored past the caches (another thread reads them).
  bool wall_share(Share particles, double dt_eval, bool stream);
  template <bool Ledger> bool wall_share_as(Share particles, double dt_eval, bool stream);
  void sum_wall_contacts();
  void check_blow_up_particles() const;   // checks.cpp
  // Non-finite state, or moving more than max_step_fraction of its radius in one step
  // (|v| Δt > frac r, or a surface speed |ω| r Δt > frac r).
  bool particle_blown_up(std::size_t i) const {
    return blown_up<double>(P_.x[i], P_.v[i], P_.w[i], P_.radius[i], cfg_.max_step_fraction,
                            cfg_.dt);
  }
  // The same test on a particle's values, without branches: position x [m], velocity v [m/s],
  // spin w [rad/s], radius r [m]; frac = max_step_fraction, Δt [s]. (A comparison with NaN is
  // false, so a non-finite v or ω fails its speed test; x − x = 0 only for a finite x.)
  // On a lane type S: double for one particle, Pack<W> for W (each lane as one).
  template <class S>
  static MaskOf<S> blown_up(const VecOf<S>& x, const VecOf<S>& v, const VecOf<S>& w, const S& r,
                            double frac, double dt) {
    const S lim = S(frac) * r / S(dt);
    const MaskOf<S> finite_x = (x.x - x.x == S(0.0)) && (x.y - x.y == S(0.0)) && (x.z - x.z == S(0.0));
    return !(finite_x && (norm2(v) <= lim * lim) && (norm2(w) * r * r <= lim * lim));
  }
  void report_overlap_blow_up() const;
  // Contact geometry, each formula written once (simulation.cpp): pair k's separation x_i − x_j
  // (minimum image, from j to i) and overlap u_n = r_i + r_j − |x_i − x_j|; wall contact k's
  // centre–plane distance (walls::centre_distance) and overlap u_n = r_i − distance [m].
  Vec3 pair_separation(std::size_t k) const;
  double pair_overlap(std::size_t k) const;
  double wall_centre_distance(std::size_t k) const;
  double wall_overlap(std::size_t k) const;
  void check_time_step();
  void update_box_from_walls();
  void compute_ledger_state() const;     // ledger.cpp: the current stored energies
  void accumulate_dissipation();
  contact::ElasticEnergy elastic_energy_now() const;
  double wall_velocity_for_step(int w) const;
  walls::ServoSettings with_default_cap(walls::ServoSettings s) const;

  ParticleSet P_;
  Box box_;
  SimulationConfig cfg_;
  std::array<walls::Wall, walls::kWallCount> walls_{};
  std::array<double, walls::kWallCount> wall_step_du_{};   // wall displacement this step [m]
  std::array<Vec3, walls::kWallCount> wall_force_old_{};   // wall force before this step [N]
  PairTable pairs_;
  WallContactTable wall_contacts_;
  neighbour::DisplacementTracker tracker_;
  std::array<double, walls::kWallCount> wall_pos_at_build_{};
  Box box_at_build_{};  // the box the lists were built in
  // The largest particle displacement since the last build [m], measured by the integration
  // pass of this step; < 0: not measured (update_neighbours measures it).
  double moved_since_build_ = -1.0;
  double skin_ = 0.0;
  std::int64_t step_ = 0;
  std::int64_t builds_ = 0;
  bool damping_zero_ = false;  // P_.damping_force / damping_torque hold only +0 (set by contacts_and_forces)
  mutable EnergyLedger ledger_;  // mutable: its current-state fields are refreshed when read
  struct DampingWork {
    double dissipated = 0.0;  // D_d of one block of particles this step [J]
    double gravity = 0.0;     // W_g of one block of particles this step [J]
  };
  std::vector<DampingWork> damping_work_;  // per-block sums of force_block
  std::vector<contact::Dissipation> pair_dissipation_blocks_;  // per-block sums of pair_share
  // This evaluation's bound on how much a candidate's gap can have closed since the neighbour
  // build, 2 × the largest displacement since then [m]: a candidate whose gap at the build
  // exceeds it is apart (contacts_and_forces; +inf when not known).
  double gap_closed_ = std::numeric_limits<double>::infinity();
  contact::Dissipation wall_dissipation_;  // the wall contacts' this step (sum_wall_contacts)
  // The threads' domains (not part of the state: any split gives the same bits): their
  // boundaries in particle blocks, moved towards equal busy times every kDomainPeriod steps
  // from the busy times summed over those steps.
  static constexpr int kDomainPeriod = 100;
  ThreadSplit domain_split_{0.5};
  int domain_team_ = 1;    // the team whose busy times domain_split_ is summing
  int domain_steps_ = 0;   // steps summed since its last update
  // What the pair pass reads of the particles, in its records (pair_inputs.hpp): written by
  // the first half-kick after its drift (inputs_fresh_), else taken from the particle arrays
  // when the contacts are evaluated.
  PairInputs inputs_;
  bool inputs_fresh_ = false;  // inputs_ holds the particle arrays' values
  FireState fire_;
  int affine_axis_ = -1;
  std::shared_ptr<ThreadGovernor> governor_;  // not part of the state (not saved)
  std::shared_ptr<PhaseTimes> phase_times_;   // when timing the phases (not saved)
  std::function<void(const std::string&)> warn_;
  bool warned_dt_ = false;
};

// The label of a checkpoint file (Simulation::save), after checking the whole file: its
// magic, version, size and checksum. Throws granlab::Error naming the file otherwise.
std::string read_checkpoint_label(const std::string& path);

}  // namespace granlab::engine
