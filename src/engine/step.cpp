// One time step of the engine, as named phases (velocity Verlet; see simulation.hpp).

#include "core/parallel.hpp"
#include <omp.h>

#include <algorithm>
#include <atomic>
#include <bit>
#include <cstdint>
#include <cmath>
#include <limits>
#include <thread>
#include <type_traits>
#include <utility>

#include "core/pack.hpp"
#include "engine/simulation.hpp"
#include "integration/local_damping.hpp"
#include "integration/velocity_verlet.hpp"
#include "engine/reduction.hpp"

namespace granlab::engine {

void Simulation::step_once() {
  ++step_;
  PhaseClock clock(phase_times_.get());  // per-phase wall time, when asked for (phase_times.hpp)
  // wall velocities (fixed / prescribed / servo), positions, box — from the walls' forces of
  // the previous step: no particle is read
  const AffineMap follow = move_walls();
  clock.lap(&PhaseTimes::walls);
  integrate_first_half(follow);  // v += a Δt/2, x += v Δt (forces of the previous step), then
                                 // the affine following of the walls' move
  clock.lap(&PhaseTimes::integrate);
  update_neighbours();      // Verlet rebuild (+ Morton re-sort) when moved > skin/2
  clock.lap(&PhaseTimes::neighbours);
  // contact law per wall contact and pair → contact arrays; then per particle the sums in
  // fixed id order, local damping, v += a Δt/2 — one parallel region
  const double law_s = contacts_and_forces(cfg_.dt, true);
  if (cfg_.fire.enabled) relax_fire();  // FIRE: velocities turned towards the forces, or zeroed
  clock.lap_split(&PhaseTimes::contacts, law_s, &PhaseTimes::forces);
  book_keeping();           // boundary work, the walls' response stiffness, the ledger's dissipation
  clock.lap(&PhaseTimes::book_keeping);
}

namespace {
// Particle i's values (S = double), or those of particles i .. i + W − 1 as W lanes
// (S = Pack<W>), and back.
template <class S>
[[gnu::always_inline]] inline VecOf<S> vecs_at(const Vec3* a) {
  if constexpr (std::is_same_v<S, double>) return *a;
  else return load_vecs<S::width>(a);
}
template <class S>
[[gnu::always_inline]] inline S values_at(const double* a) {
  if constexpr (std::is_same_v<S, double>) return *a;
  else return load<S::width>(a);
}
template <class S>
[[gnu::always_inline]] inline void put_vecs(Vec3* a, const VecOf<S>& v) {
  if constexpr (std::is_same_v<S, double>) *a = v;
  else store_vecs<S::width>(a, v);
}
template <class V>
[[gnu::always_inline]] inline auto& component(V& v, int axis) {
  return axis == 0 ? v.x : (axis == 1 ? v.y : v.z);
}
// The side of a pair a particle's sums read (sum_contact_forces): as_j = 1 where the particle
// is the pair's j, else 0. side_sign: −1 or +1 (the sign bit set from as_j, no branch).
[[gnu::always_inline]] inline double side_sign(std::uint32_t as_j) {
  return std::bit_cast<double>(std::uint64_t{0x3FF0000000000000} | std::uint64_t{as_j} << 63);
}
}  // namespace

// v += (F + F_d)/m Δt/2, ω += (M + M_d)/I Δt/2, x += v Δt (wrapped), the blow-up test, the
// affine following of this step's wall move (move_walls) and the largest displacement since
// the last neighbour build (for update_neighbours), in one parallel pass
// (integration::kick_one and drift_one), kPackWidth particles at a time on packs (each lane
// with the bits of one particle), the remainder one by one.
void Simulation::integrate_first_half(const AffineMap map) {
  const std::size_t n = P_.size();
  const double h = 0.5 * cfg_.dt, dt = cfg_.dt, frac = cfg_.max_step_fraction;
  const PeriodicWrap wrap(box_);
  const MinimumImage image(box_);
  Vec3* x = P_.x.data();
  Vec3* v = P_.v.data();
  Vec3* w = P_.w.data();
  const Vec3* F = P_.force.data();
  const Vec3* Fd = P_.damping_force.data();
  const Vec3* M = P_.torque.data();
  const Vec3* Md = P_.damping_torque.data();
  const double* im = P_.inv_mass.data();
  const double* iI = P_.inv_inertia.data();
  const double* r = P_.radius.data();
  inputs_.resize(n);
  PositionRadius* const xr = inputs_.xr.data();
  VelocitySpin* const vw = inputs_.vw.data();
  const std::vector<Vec3>& reference = tracker_.reference();  // positions at the last build
  const Vec3* x_build = reference.data();
  const bool track = reference.size() == n;
  const bool damped = !damping_zero_;  // else F_d = M_d = 0 exactly: not read (same bits)
  // Particles i .. i + width(S) − 1: whether one blew up; their largest |x − x_build|² [m²]
  // raises moved2 (a max, so the same at any thread count and pack width).
  auto advance = [&]<class S>(std::size_t i, double& moved2) -> bool {
    using V = VecOf<S>;
    V vi = vecs_at<S>(v + i), wi = vecs_at<S>(w + i), xi = vecs_at<S>(x + i);
    const V f = damped ? vecs_at<S>(F + i) + vecs_at<S>(Fd + i) : vecs_at<S>(F + i);
    const V m = damped ? vecs_at<S>(M + i) + vecs_at<S>(Md + i) : vecs_at<S>(M + i);
    integration::kick_one(vi, wi, f, m, values_at<S>(im + i), values_at<S>(iI + i), S(h));
    integration::drift_one(xi, vi, S(dt), wrap);
    const bool bad = any_lane(blown_up<S>(xi, vi, wi, values_at<S>(r + i), frac, dt));
    if (map.on) {
      S& c = component(xi, map.axis);
      c = S(map.lo1) + (c - S(map.lo0)) * S(map.scale);
    }
    put_vecs<S>(x + i, xi);
    put_vecs<S>(v + i, vi);
    put_vecs<S>(w + i, wi);
    if constexpr (std::is_same_v<S, double>) {  // the pair pass's records of them
      xr[i] = {xi, r[i]};
      vw[i] = {vi, wi};
    } else {
      const S position_radius[] = {xi.x, xi.y, xi.z, values_at<S>(r + i)};
      const S velocity_spin[] = {vi.x, vi.y, vi.z, wi.x, wi.y, wi.z};
      store_records<S::width>(xr[i].values(), position_radius);
      store_records<S::width>(vw[i].values(), velocity_spin);
    }
    if (track) {
      const S d2 = norm2(image(xi - vecs_at<S>(x_build + i)));
      for (int l = 0; l < Lanes<S>::width; ++l) moved2 = std::max(moved2, lane(d2, l));
    }
    return bad;
  };
  // Each thread its domain's particles (particle_share), the packs and then the rest.
  constexpr std::size_t W = kPackWidth;
  // The records of particles [a, b), fetched for writing kWriteAhead particles ahead: those
  // that another thread's pair pass read are on that core (prefetch_for_write).
  constexpr std::size_t kWriteAhead = 32;
  auto prefetch_records = [&](std::size_t a, std::size_t b) __attribute__((always_inline)) {
    prefetch_for_write(xr + a, (b - a) * sizeof(PositionRadius));
    prefetch_for_write(vw + a, (b - a) * sizeof(VelocitySpin));
  };
  int any = 0;
  double moved2 = 0.0;  // max |x − x_build|² [m²]
#pragma omp parallel reduction(| : any) reduction(max : moved2) if (n >= parallel_min_items())
  {
    const int threads = omp_get_num_threads(), me = omp_get_thread_num();
    const Share mine = particle_share(threads, me);
    std::size_t i = mine.begin;
    if constexpr (W > 1)
      for (; i + W <= mine.end; i += W) {
        prefetch_records(std::min(i + kWriteAhead, mine.end), std::min(i + kWriteAhead + W, mine.end));
        any |= advance.template operator()<Pack<W>>(i, moved2) ? 1 : 0;
      }
    for (; i < mine.end; ++i) any |= advance.template operator()<double>(i, moved2) ? 1 : 0;
  }
  if (any) check_blow_up_particles();  // finds the worst particle and throws
  moved_since_build_ = track ? std::sqrt(moved2) : -1.0;
  inputs_fresh_ = true;
}

// The contact force and moment on particle p, in the fixed order that makes results
// independent of the thread count: its pairs in increasing partner id — first where p is j
// (receives −F_i and torque_j), then where p is i — then its walls. Only the touching pairs
// are read (PairTable::act): the others would add exact zeros (out_of(k) = 0), which change
// no sum (f starts at +0 and so is never −0). Both sides in one loop, so that a particle has
// one loop end to predict, not two (the ends of these short loops of varying length were
// nearly all of a step's mispredicted branches, docs/benchmark.md): where p is j, s = −1
// and s·F_i = −F_i exactly, so f + s·F_i has the bits of f − F_i.
inline void Simulation::sum_contact_forces(std::size_t p, Vec3& f, Vec3& m) {
  if (pairs_.stale[p]) pairs_.refresh_touching(p);  // its pairs opened or closed
  const std::uint32_t* act = pairs_.act.data();
  const PairForces* out = pairs_.columns.out.data();
  const std::uint32_t mid = pairs_.act_mid[p], end = pairs_.act_end[p];
  for (std::uint32_t e = pairs_.inc_start[p]; e < end; ++e) {
    const std::uint32_t as_j = e < mid ? 1u : 0u;  // (no branch: a flag)
    const PairForces& k = out[act[e]];
    f += side_sign(as_j) * k.force_i;
    m += k.torque_on(as_j);
  }
  const std::uint32_t w0 = wall_contacts_.first[p];
  for (std::uint32_t q = w0; q < w0 + wall_contacts_.count[p]; ++q) {
    if (!wall_contacts_.active[q]) continue;
    f += wall_contacts_.out[q].force_i;
    m += wall_contacts_.out[q].torque_i;
  }
}

// The force phase on particles [b kParticleBlock, (b + 1) kParticleBlock) ∩ [0, N), per
// particle: the contact force and moment summed in the fixed order of sum_contact_forces
// (+ gravity, where g ≠ 0), the local damping F_d = −α|F| sign(v), M_d = −α|M| sign(ω), and (kick) the
// second half kick v += (F + F_d)/m Δt/2, ω += (M + M_d)/I Δt/2. With the ledger, also
// D_d = −½(F_d⁰ + F_d¹)·Δx − ½(M_d⁰ + M_d¹)·Δθ (Δx = v Δt, Δθ = ω Δt: the half-step velocities
// that moved the particles) and W_g = m g·Δx, summed into the block's slot: lane by lane over
// its packs, the lanes' sums then in lane order, then the remainder (the same bits at any
// thread count). Without local damping (α = 0) the damping terms are exact zeros: once
// the arrays hold only zeros they are neither computed, stored nor added (F + (±0) = F: the
// same bits, F never being −0).
void Simulation::force_block(const std::size_t b, const ForceMode mode) {
  const auto as = [&]<bool Damped, bool Ledger>() {
    mode.gravity ? force_block_as<Damped, Ledger, true>(b, mode.kick)
                 : force_block_as<Damped, Ledger, false>(b, mode.kick);
  };
  if (cfg_.ledger)
    mode.damped ? as.template operator()<true, true>() : as.template operator()<false, true>();
  else
    mode.damped ? as.template operator()<true, false>() : as.template operator()<false, false>();
}

template <bool Damped, bool Ledger, bool Gravity>
void Simulation::force_block_as(const std::size_t b, const bool kick) {
  const std::size_t n = P_.size();
  const Vec3 g = cfg_.gravity;
  const double alpha = cfg_.local_damping, h = 0.5 * cfg_.dt, dt = cfg_.dt;
  // Raw pointers: the stores through them cannot alias the vectors' own bookkeeping.
  Vec3* const force_out = P_.force.data();
  Vec3* const torque_out = P_.torque.data();
  Vec3* const fd_io = P_.damping_force.data();
  Vec3* const md_io = P_.damping_torque.data();
  Vec3* const v = P_.v.data();
  Vec3* const w = P_.w.data();
  const double* const mass = P_.mass.data();
  const double* const inv_mass = P_.inv_mass.data();
  const double* const inv_inertia = P_.inv_inertia.data();
  // Particles p .. p + width(S) − 1, their contact sums taken: the local damping, the
  // ledger's terms (added to `dissipated` and `gravity`, one sum per lane) and the second
  // half-kick. Always inlined: GCC keeps the ledger's variant out of line otherwise.
  auto finish = [&]<class S>(std::size_t p, S& dissipated, S& gravity)
                    __attribute__((always_inline)) {
    using V = VecOf<S>;
    const V force = vecs_at<S>(force_out + p), m = vecs_at<S>(torque_out + p);
    const V vp = vecs_at<S>(v + p), wp = vecs_at<S>(w + p);
    V f_total = force, m_total = m;
    if constexpr (Damped) {
      const V fd = integration::local_damping(force, vp, alpha);
      const V md = integration::local_damping(m, wp, alpha);
      if constexpr (Ledger) {
        const S e = S(-0.5) *
                    (dot(vecs_at<S>(fd_io + p) + fd, vp) + dot(vecs_at<S>(md_io + p) + md, wp)) *
                    S(dt);
        dissipated += e;
      }
      put_vecs<S>(fd_io + p, fd);
      put_vecs<S>(md_io + p, md);
      f_total = force + fd;
      m_total = m + md;
    }
    if constexpr (Ledger && Gravity) {
      const S e = dot(V{S(g.x), S(g.y), S(g.z)} * values_at<S>(mass + p), vp) * S(dt);
      gravity += e;
    }
    if (kick) {
      V vk = vp, wk = wp;
      integration::kick_one(vk, wk, f_total, m_total, values_at<S>(inv_mass + p),
                            values_at<S>(inv_inertia + p), S(h));
      put_vecs<S>(v + p, vk);
      put_vecs<S>(w + p, wk);
    }
  };
  DampingWork sum;
  const std::size_t begin = b * kParticleBlock, end = std::min(n, begin + kParticleBlock);
  for (std::size_t p = begin; p < end; ++p) {
    Vec3 f, m;
    sum_contact_forces(p, f, m);
    force_out[p] = Gravity ? f + g * mass[p] : f;
    torque_out[p] = m;
  }
  // then the rest of the block kPackWidth particles at a time on packs (W = 1: one by one)
  constexpr std::size_t W = kPackWidth;
  static_assert(kParticleBlock % W == 0, "blocks of whole packs (but the last)");
  std::size_t p = begin;
  auto packs = [&]<int P>() {  // (a template: a build without packs, W = 1, has no Pack<1>)
    Pack<P> dissipated(0.0), gravity(0.0);
    for (; p + P <= end; p += P) finish.template operator()<Pack<P>>(p, dissipated, gravity);
    for (int l = 0; l < P; ++l) {
      sum.dissipated += lane(dissipated, l);
      sum.gravity += lane(gravity, l);
    }
  };
  if constexpr (W > 1) packs.template operator()<static_cast<int>(W)>();
  for (; p < end; ++p) finish.template operator()<double>(p, sum.dissipated, sum.gravity);
  if constexpr (Ledger) damping_work_[b] = sum;
}

// Thread me's particles: its domain (PairTable::arrange), or an equal share of the packs.
Share Simulation::particle_share(const int threads, const int me) const {
  const std::size_t n = P_.size();
  if (threads <= 1) return {0, n};
  const Domains& d = pairs_.domains();
  if (d.threads == threads)
    return {std::min(n, d.particle_block[me] * kParticleBlock),
            std::min(n, d.particle_block[me + 1] * kParticleBlock)};
  const std::size_t packs = n / kPackWidth;
  const auto at = [&](int t) {
    return t == threads ? n : packs * static_cast<std::size_t>(t) / threads * kPackWidth;
  };
  return {at(me), at(me + 1)};
}

// The domains for a team of `team` threads: equal shares of the particle blocks at first,
// then the boundaries of domain_split_, which every kDomainPeriod steps moves them towards
// equal busy times (thread_split.hpp). The busy times are summed across neighbour rebuilds
// (they change the table, not the domains), and start again when the team changes. An
// arrangement costs a pass over the table and a copy of the mirrored entries, so it is made
// only when the team changed, after a neighbour rebuild (a new table has none) or when a
// boundary is a whole block or more from where it is.
void Simulation::arrange_domains(const int team) {
  const std::size_t blocks = (P_.size() + kParticleBlock - 1) / kParticleBlock;
  const Domains& d = pairs_.domains();
  if (team != domain_team_) {  // a new team: its busy times from now on
    domain_split_.prepare(team);
    domain_team_ = team;
    domain_steps_ = 0;
  }
  bool due = team != d.threads;  // a new team, or a new table
  if (team > 1 && domain_steps_ >= kDomainPeriod) {
    domain_split_.update();
    domain_split_.prepare(team);
    domain_steps_ = 0;
    due = true;
  }
  if (!due) return;
  std::vector<std::size_t> cut(team + 1, blocks);
  for (int t = 0; t < team; ++t) cut[t] = domain_split_.share(blocks, team, t).begin;
  // Kept unless a boundary is a whole block off (ThreadSplit::moved_from).
  if (team > 1 && d.threads == team &&
      (cut == d.particle_block || !domain_split_.moved_from(d.particle_block, blocks)))
    return;
  pairs_.arrange(team, cut);
}

namespace {
// Waits until `count` reaches `target` (release increments by the other threads): a short
// spin, then the processor is given up between looks (a shared machine may have preempted the
// thread waited for).
void wait_until(const std::atomic<int>& count, const int target) {
  for (int spins = 0; count.load(std::memory_order_acquire) < target; ++spins) {
    if (spins < 4096) spin_pause();
    else std::this_thread::yield();
  }
}
// The seconds since `t0` (omp_get_wtime).
double since(const double t0) { return omp_get_wtime() - t0; }
}  // namespace

// Every wall contact and candidate pair through the contact law, then the force phase of
// every particle (force_block), in one parallel region. With more than one thread each thread
// takes its domain (PairTable::arrange): the wall contacts of its particles, its blocks of the
// pair table and its mirrors, then its particles' sums and kicks. A thread's sums read only
// outputs it wrote itself, and the pair passes read the particles only in their records
// (inputs_), which no kick writes: so no thread waits for another's pairs. The first thread
// also takes the walls' sums (sum_wall_contacts), once every thread's wall pass is done, while
// the others finish their own work. Any arrangement gives the same bits.
double Simulation::contacts_and_forces(const double dt_eval, const bool kick) {
  const std::size_t np = P_.size(), npairs = pairs_.size();
  const std::size_t pair_blocks = (npairs + kReductionBlock - 1) / kReductionBlock;
  const std::size_t particle_blocks = (np + kParticleBlock - 1) / kParticleBlock;
  if (cfg_.ledger) pair_dissipation_blocks_.assign(pair_blocks, contact::Dissipation{});
  damping_work_.assign(cfg_.ledger ? particle_blocks : 0, DampingWork{});
  // α = 0 with damping terms left from earlier steps: one damped pass (it writes ±0, and the
  // ledger's trapezoid takes the old terms' half); from then on the terms are skipped.
  const ForceMode mode{cfg_.local_damping != 0.0 || !damping_zero_, kick,
                       cfg_.gravity.x != 0.0 || cfg_.gravity.y != 0.0 || cfg_.gravity.z != 0.0};
  // Worth sharing among threads (core/parallel.hpp)?
  const bool parallel = npairs >= parallel_min_items() || np >= parallel_min_items();
  const int team = parallel ? std::max(1, omp_get_max_threads()) : 1;
  // The pair pass's records of the particles: the first half-kick's, unless something moved
  // or reordered the particles since (a neighbour rebuild) or there was no first half (the
  // evaluation of a new configuration).
  const bool fresh = std::exchange(inputs_fresh_, false);
  if (!fresh) inputs_.assign(P_.x, P_.radius, P_.v, P_.w);
  // How far a candidate's gap can have closed since the neighbour build: twice the largest
  // displacement since then (that of the first half-kick's drift when the records are its
  // own, no rebuild since), in the box of the build (the same periodic lengths: the same
  // images); unknown, +inf, every candidate is evaluated (pair_share_on).
  bool same_box = true;
  for (int a = 0; a < 3; ++a)
    same_box = same_box && box_.periodic[a] == box_at_build_.periodic[a] &&
               (!box_.periodic[a] || box_.length(a) == box_at_build_.length(a));
  const double moved = fresh ? moved_since_build_
                       : tracker_.reference().size() == np ? tracker_.max_displacement(P_.x, box_)
                                                           : -1.0;
  gap_closed_ = same_box && moved >= 0.0 ? 2.0 * moved * (1.0 + 1e-9)
                                         : std::numeric_limits<double>::infinity();
  arrange_domains(team);
  const Domains& d = pairs_.domains();
  std::atomic<int> walls_done{0};
  double law_s = 0.0;  // the first thread's time in the contact law
  int bad = 0;  // an overlap exceeded the blow-up limit
#pragma omp parallel num_threads(team) reduction(| : bad) if (team > 1)
  {
    const int threads = omp_get_num_threads(), me = omp_get_thread_num();
    // The domains' shares; a team other than the one arranged for (an OpenMP runtime that
    // gave fewer threads) leaves all of it to the first thread.
    const bool arranged = threads > 1 && threads == d.threads;
    const bool all = !arranged && me == 0;
    const Share none{0, 0};
    const Share particles = arranged ? particle_share(threads, me) : all ? Share{0, np} : none;
    const Share blocks = arranged ? Share{d.pair_block[me], d.pair_block[me + 1]}
                         : all    ? Share{0, pair_blocks}
                                  : none;
    const Share mirrors = arranged ? Share{d.mirror[me], d.mirror_end[me]} : none;
    const Share particle_blocks_mine = arranged ? Share{d.particle_block[me], d.particle_block[me + 1]}
                                       : all      ? Share{0, particle_blocks}
                                                  : none;
    const double t0 = omp_get_wtime();
    bad |= wall_share(particles, dt_eval, threads > 1) ? 1 : 0;
    if (threads > 1) streaming_fence();  // the rows streamed, before the first thread reads them
    walls_done.fetch_add(1, std::memory_order_release);
    bad |= pair_share(blocks, mirrors, particles, dt_eval) ? 1 : 0;
    if (me == 0) law_s = since(t0);
    for (std::size_t b = particle_blocks_mine.begin; b < particle_blocks_mine.end; ++b)
      force_block(b, mode);
    double waited = 0.0;
    if (me == 0) {  // the walls' sums, while the other threads may still be at work
      const double t1 = omp_get_wtime();
      wait_until(walls_done, threads);
      waited = since(t1);
      sum_wall_contacts();
    }
    if (arranged) domain_split_.record(threads, me, since(t0) - waited);
  }
  if (d.threads > 1) ++domain_steps_;
  if (bad) report_overlap_blow_up();
  damping_zero_ = cfg_.local_damping == 0.0;
  if (cfg_.ledger && step_ > 0) {  // the setup evaluation moves nothing
    DampingWork total;
    for (const DampingWork& part : damping_work_) {
      total.dissipated += part.dissipated;
      total.gravity += part.gravity;
    }
    ledger_.D_damp += total.dissipated;
    ledger_.W_g += total.gravity;
  }
  return law_s;
}

Simulation::AffineMap Simulation::move_walls() {
  const int aff = affine_axis_;
  const double lo0 = aff >= 0 ? walls_[2 * aff].position : 0.0;
  const double hi0 = aff >= 0 ? walls_[2 * aff + 1].position : 0.0;
  for (int w = 0; w < walls::kWallCount; ++w) {
    walls::Wall& wall = walls_[w];
    wall_force_old_[w] = wall.force;
    wall_step_du_[w] = 0.0;
    if (box_.periodic[walls::axis_of(static_cast<walls::WallId>(w))]) continue;
    const double v = wall_velocity_for_step(w);  // from the stress at the end of last step
    if (wall.mode == walls::WallMode::servo) wall.velocity = v;
    wall_step_du_[w] = v * cfg_.dt;
    wall.position += wall_step_du_[w];
  }
  update_box_from_walls();
  // Affine following (set_affine_axis): applied to the particles after their drift, in the
  // integration pass.
  if (aff >= 0) {
    const double lo1 = walls_[2 * aff].position, hi1 = walls_[2 * aff + 1].position;
    if (lo1 != lo0 || hi1 != hi0) return {true, aff, lo0, lo1, (hi1 - lo1) / (hi0 - lo0)};
  }
  return {};
}

void Simulation::update_neighbours() {
  const double d_p =
      moved_since_build_ >= 0.0 ? moved_since_build_ : tracker_.max_displacement(P_.x, box_);
  double d_w = 0.0;
  for (int w = 0; w < walls::kWallCount; ++w)
    d_w = std::max(d_w, std::abs(walls_[w].position - wall_pos_at_build_[w]));
  // A pair's gap shrinks by at most 2 d_p, a wall contact's by d_p + d_w: both stay < skin.
  if (2.0 * d_p > skin_ || d_p + d_w > skin_) {
    rebuild_neighbours(true);
    check_time_step();  // with the contacts carried over (cheap: rebuilds are rare)
  }
}

void Simulation::book_keeping() {
  for (int w = 0; w < walls::kWallCount; ++w) {
    // W += ½(F⁰ + F¹)·Δu, Δu along the wall's axis (trapezoidal, like the contact springs).
    const int a = walls::axis_of(static_cast<walls::WallId>(w));
    const double dW = 0.5 * (wall_force_old_[w][a] + walls_[w].force[a]) * wall_step_du_[w];
    walls_[w].work += dW;
    ledger_.W += dW;
    // The response stiffness (walls/wall.hpp): normal force change per inward displacement.
    walls::Wall& wall = walls_[w];
    const Vec3 n = walls::inward_normal(static_cast<walls::WallId>(w));
    const double inward = wall_step_du_[w] * n[a];
    if (inward != 0.0) {
      const double k = std::max(0.0, (dot(wall.force, n) - dot(wall_force_old_[w], n)) / inward);
      wall.response_stiffness =
          k > wall.response_stiffness ? k : 0.9 * wall.response_stiffness + 0.1 * k;
    }
  }
  if (cfg_.ledger) accumulate_dissipation();  // the stored energies are read on demand (ledger())
}

}  // namespace granlab::engine
