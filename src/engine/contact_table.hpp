#pragma once
// The persistent contact tables. Storage is aligned with the candidate lists of the last
// neighbour build (so the force loop runs over plain arrays, no hashing), but a contact is
// identified by the stable ids of its bodies: at every rebuild (and particle re-sort) the
// history of each active contact is carried over to the new candidate with the same ids.

#include <cstddef>
#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include "contact/law.hpp"
#include "contact/params.hpp"
#include "contact/state.hpp"
#include "core/pack.hpp"
#include "core/vec3.hpp"
#include "engine/lane_columns.hpp"
#include "engine/particles.hpp"
#include "neighbour/pair_search.hpp"

namespace granlab::engine {

// Flags of the last evaluation (bit set).
enum ContactFlag : std::uint8_t { kSliding = 1, kRolling = 2, kTwisting = 4 };

// What the last evaluation of a contact gave, about the centres (for the per-particle sums
// and for measurements between steps). For a wall contact torque_j is unused. V: Vec3 for one
// contact, VecPack<W> for W of them.
template <class V>
struct BasicContactForces {
  V force_i;   // total force on i [N]
  V torque_i;  // moment about i's centre [N m]
  V torque_j;  // moment about j's centre [N m]
};
using ContactForces = BasicContactForces<Vec3>;

// One active contact, by ids: what survives rebuilds and goes into checkpoints — the history
// and everything a measurement reads (the last forces and flags), so that a restored or
// rebuilt table reads the same as before.
// For a sphere–sphere contact a < b are particle ids; for a wall contact a is the particle id
// and b the wall index (0..5).
struct ContactRecord {
  ParticleId a = 0;
  std::uint64_t b = 0;
  contact::ContactParams params;
  contact::ContactState state;
  ContactForces forces;
  std::uint8_t flags = 0;
  std::uint8_t unused[7]{};  // the padding made explicit and zero: a saved record's bytes are
                             // all its values (checkpoints of one state are byte-identical)
  friend bool operator<(const ContactRecord& l, const ContactRecord& r) {
    return l.a != r.a ? l.a < r.a : l.b < r.b;
  }
};
static_assert(sizeof(ContactRecord) == 2 * 8 + sizeof(contact::ContactParams) +
                                           sizeof(contact::ContactState) + sizeof(ContactForces) + 8,
              "ContactRecord has hidden padding");

// What the pair table keeps value by value (lane_columns.hpp), each list named once: the
// history (contact::for_each_state_value). The springs and limits the law
// reads are not among them: the pair pass derives them from the two radii
// (contact::sphere_sphere_springs), as when the contact formed.
struct StateValues {
  template <class S>
  using Of = contact::BasicContactState<S>;
  static constexpr int count = contact::kStateValues;
  template <class X, class F>
  [[gnu::always_inline]] static void each(X& x, F&& f) { contact::for_each_state_value(x, f); }
};
// The last forces of one pair as the per-particle sums read them (Simulation::sum_contact_forces):
// each particle's side, its moment and the force on it, in 48 contiguous bytes — i reads
// [torque_i, force_i], j reads [force_i, torque_j] (and negates the force) — so that a side
// spans one cache line or two, wherever the pair is in memory.
struct PairForces {
  Vec3 torque_i;  // moment about i's centre [N m]
  Vec3 force_i;   // total force on i [N]
  Vec3 torque_j;  // moment about j's centre [N m]
  static constexpr int count = 9;  // doubles
  PairForces() = default;
  explicit PairForces(const ContactForces& f)
      : torque_i(f.torque_i), force_i(f.force_i), torque_j(f.torque_j) {}
  ContactForces forces() const { return {force_i, torque_i, torque_j}; }
  // The moment about the centre of the pair's i (as_j = 0) or j (as_j = 1), without a branch.
  const Vec3& torque_on(std::uint32_t as_j) const { return (&torque_i)[2 * as_j]; }
  const double* values() const { return &torque_i.x; }
  double* values() { return &torque_i.x; }
};
static_assert(sizeof(PairForces) == PairForces::count * sizeof(double) &&
                  offsetof(PairForces, torque_j) == 2 * sizeof(Vec3),
              "PairForces is nine doubles in a row");
// The width of the pair table's blocks: that of the engine's packs.
template <int W>
struct PairColumns {
  LaneColumns<StateValues, W> state;  // valid while active
  std::vector<PairForces> out;        // last evaluation (zero while not active)
  void assign(std::size_t n) {
    state.assign(n);
    out.assign(n, PairForces{});
  }
  void resize(std::size_t n) {  // the first entries keep their values
    state.resize(n);
    out.resize(n, PairForces{});
  }
  void reserve(std::size_t n) {  // room for n entries (no value changes)
    state.reserve(n);
    out.reserve(n);
  }
  // What one entry takes in the two [bytes].
  static constexpr std::size_t bytes_per_entry() {
    return sizeof(double) * StateValues::count + sizeof(PairForces);
  }
};

class PairTable;

// Where the contacts of a rebuilt pair table take their history from: either records sorted by
// ids (a checkpoint), or the table before the rebuild, `before`, whose particle of index o is
// now at index new_index[o] (empty: the particles kept their order).
struct PairHistory {
  std::span<const ContactRecord> records;
  const PairTable* before = nullptr;
  std::span<const std::uint32_t> new_index;
};

// How the particles and the pairs are shared among the threads of a team (PairTable::arrange;
// docs/engine.md, "Threads"). Not part of the state: any arrangement gives the same bits.
struct Domains {
  int threads = 1;  // the team arranged for; 1: no domains, no mirrors
  // Thread t's domain: the particle blocks (kParticleBlock) [particle_block[t],
  // particle_block[t + 1]); it evaluates the wall contacts of these particles and takes their
  // sums and kicks.
  std::vector<std::size_t> particle_block;
  // Thread t's pairs: the pair blocks (kReductionBlock) [pair_block[t], pair_block[t + 1]),
  // those whose lower particle indices lie about in its domain (the table is in (a, b) order).
  std::vector<std::size_t> pair_block;
  // Thread t's mirrors: the entries [mirror[t], mirror_end[t]) past the candidates.
  std::vector<std::size_t> mirror, mirror_end;
};

// Sphere–sphere contacts. Pair k joins particles i[k] and j[k] (indices) with id[i] < id[j];
// the normal points from j to i (docs/contact-model.md, "Kinematics").
class PairTable {
 public:
  // The candidates: entries [0, size()). With domains (arrange), mirrors follow them.
  std::size_t size() const { return n_; }

  // The active contacts as records sorted by (id_a, id_b).
  std::vector<ContactRecord> records(std::span<const ParticleId> ids) const;
  // Replace the candidates by `pairs` (indices into the current particle order) and give each
  // candidate whose particles are those of a contact of `history` that contact's history
  // (params, state, last forces, flags; the same values either way).
  void rebuild(std::span<const neighbour::Pair> pairs, std::span<const ParticleId> ids,
               const PairHistory& history);
  // The candidate joining particle indices a and b (either order), or size() if none.
  std::size_t find(std::uint32_t a, std::uint32_t b, std::span<const ParticleId> ids) const;

  // Per entry (candidates, then mirrors):
  std::vector<std::uint32_t> i, j;             // particle indices
  std::vector<std::uint8_t> active;            // touching at the last evaluation
  std::vector<std::uint8_t> flags;             // ContactFlag bits of the last evaluation
  // Valid while active: sphere_sphere_params of the model and the two radii, the springs of
  // which the pair pass derives again from the radii (read here by the one-contact law, by
  // the dashpots and by measurements).
  std::vector<contact::ContactParams> params;
  // The history, in blocks of the engine's pack width, and the last forces, pair by pair: the
  // pair pass streams them (pair_pass.hpp).
  PairColumns<kPackWidth> columns;
  void set_params(std::size_t k, const contact::ContactParams& p) { params[k] = p; }
  contact::ContactState state_of(std::size_t k) const { return columns.state.get(k); }
  void set_state(std::size_t k, const contact::ContactState& s) { columns.state.set(k, s); }
  ContactForces out_of(std::size_t k) const { return columns.out[k].forces(); }
  void set_out(std::size_t k, const ContactForces& o) { columns.out[k] = PairForces(o); }
  // Per particle p, its pairs k sorted by partner id: inc[inc_start[p] .. inc_start[p+1]).
  // As i is the lower id, the partners of lower id (p is j) come first: p is j of the pairs
  // in [inc_start[p], inc_mid[p]) and i of those in [inc_mid[p], inc_start[p+1]).
  // read[e]: the entry whose outputs p's sums read for pair inc[e]: the pair itself, or its
  // mirror in p's domain (arrange).
  std::vector<std::uint32_t> inc_start, inc_mid, inc, read;
  // The same lists with only the touching entries of `read`, in the same places:
  // act[inc_start[p] .. act_mid[p]) where p is j, act[act_mid[p] .. act_end[p]) where p is i.
  // The per-particle sums read these: a pair not touching has out_of(k) = 0 exactly, so
  // leaving it out gives the same bits, and it is a third of the candidates. When a pair opens
  // or closes, the pair pass marks both its particles `stale`; refresh_touching(p) filters p's
  // lists again (each particle by the thread of its domain; rebuild() marks every particle,
  // arrange() those that read a mirror before or after).
  std::vector<std::uint32_t> act, act_mid, act_end;
  std::vector<std::uint8_t> stale;
  // Per candidate: its surface gap at the neighbour build less 1e-9 of the radii's sum (a
  // margin far above the rounding) [m], or −1 where the pair overlapped then. In each block
  // of kReductionBlock candidates the overlapping ones come first, then the others by
  // increasing gap (Simulation::rebuild_tables): the pair pass evaluates a block only up to
  // the gaps that the particles' displacements since the build can have closed
  // (Simulation::pair_share_on).
  std::vector<double> gap_at_build;
  // Per block of kReductionBlock candidates: the end of the entries that the pair pass has
  // evaluated since the build, or of those active at the build; past it every entry is
  // inactive (zero history and outputs), so that leaving it out changes nothing.
  std::vector<std::uint32_t> reach;
  void refresh_touching(std::size_t p);

  // Arranges the table for a team of `threads` (1: no domains): thread t's domain is the
  // particle blocks [cut[t], cut[t + 1]) (cut: threads + 1 values, from 0 to the number of
  // particle blocks); its pairs are the pair blocks whose pairs' lower indices lie in its
  // domain, the boundary block going to the nearer side. A pair evaluated by one thread with a
  // particle in another thread's domain gets a mirror there: a copy of the entry (particles,
  // parameters, history, outputs) past the candidates, which that thread evaluates at every
  // step from the same inputs, so that it holds the same bits, and which its particle's sums
  // read (`read`). So no thread reads outputs that another wrote in the same step. What
  // crosses between the threads is the pair pass's records of the particles (pair_inputs.hpp),
  // which the first half-kick writes before any pair pass reads them. Mirrors take no part in
  // the ledger (their primaries do) and are not among the candidates (size(), records()).
  void arrange(int threads, std::span<const std::size_t> cut);
  const Domains& domains() const { return domains_; }

 private:
  // The per-entry arrays (i, j, active, flags, params, columns) at n entries: the first keep
  // their values, new ones are zero (inactive, particles 0 and 0); or room for n of them.
  void resize_entries(std::size_t n);
  void reserve_entries(std::size_t n);
  void copy_contact(std::size_t k, const PairTable& from, std::size_t kf);
  void copy_entry(std::size_t to, std::size_t from);
  std::size_t n_ = 0;
  Domains domains_;
};

// What the walls' sums (Simulation::sum_wall_contacts) read of one wall contact, written by
// the wall pass: one cache line per contact, where the table's arrays would be four or five.
// The sums run on the first thread; so on two threads they read no line of the table that
// the other thread keeps in its cache from one step to the next (their reads of the table's
// lines made the other thread's wall pass take over twice as long, docs/benchmark.md), and
// the wall pass streams the rows past its caches (store_line_streaming). Whether the contact
// touches, and its wall, the sums read from the table (active, wall).
struct alignas(64) WallSumRow {
  Vec3 force;                       // on the particle [N]
  double K_n = 0.0;                 // normal stiffness [N/m]
  contact::Dissipation dissipated;  // this step's (with the ledger; else zero) [J]
};
static_assert(sizeof(WallSumRow) == 64, "a row is one cache line");
static_assert(offsetof(WallSumRow, K_n) == 3 * sizeof(double) &&
                  offsetof(WallSumRow, dissipated) == 4 * sizeof(double) &&
                  offsetof(contact::Dissipation, D_visc) == 3 * sizeof(double),
              "a row is force, K_n, D_s, D_r, D_t, D_visc: eight doubles in a row (WallPass::set_row)");

// Sphere–wall contacts, stored by (particle index, wall): the contacts of a range of particles
// (a thread's domain) are a range of the table. Every sum over them runs in (particle id,
// wall) order, `by_id`, which does not depend on the particles' order in memory. The normal is
// the wall's inward normal.
class WallContactTable {
 public:
  std::size_t size() const { return p.size(); }
  std::vector<ContactRecord> records(std::span<const ParticleId> ids) const;
  // Candidates (particle index, wall index) in any order; sorted here by (index, wall).
  void rebuild(std::vector<std::pair<std::uint32_t, std::uint8_t>> candidates,
               std::span<const ParticleId> ids, std::span<const ContactRecord> history);

  std::vector<std::uint32_t> p;                // particle index
  std::vector<std::uint8_t> wall;              // wall index 0..5
  std::vector<std::uint8_t> active, flags;
  std::vector<contact::ContactParams> params;
  std::vector<contact::ContactState> state;
  std::vector<ContactForces> out;              // on the particle (torque_j unused)
  void set_params(std::size_t k, const contact::ContactParams& q) { params[k] = q; }
  contact::ContactState state_of(std::size_t k) const { return state[k]; }
  void set_state(std::size_t k, const contact::ContactState& s) { state[k] = s; }
  void set_out(std::size_t k, const ContactForces& o) { out[k] = o; }
  // Per particle index, its wall contacts are entries [first[p], first[p] + count[p]).
  std::vector<std::uint32_t> first;
  std::vector<std::uint8_t> count;
  // The entries in (particle id, wall) order: the order of the sums over them (the walls'
  // forces, the ledger, the measurements).
  std::vector<std::uint32_t> by_id;
  // Per entry, the walls' sums' row: whole for the touching entries after each wall pass.
  std::vector<WallSumRow> sum_rows;
  // The entries [begin, end) whose particles lie in [p_begin, p_end).
  std::pair<std::size_t, std::size_t> entries_of(std::uint32_t p_begin, std::uint32_t p_end) const;
};

}  // namespace granlab::engine
