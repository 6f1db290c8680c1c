#pragma once
// The persistent contact tables. Storage is aligned with the candidate lists of the last
// neighbour build (so the force loop runs over plain arrays, no hashing), but a contact is
// identified by the stable ids of its bodies: at every rebuild (and particle re-sort) the
// history of each active contact is carried over to the new candidate with the same ids.

#include <cstdint>
#include <span>
#include <vector>

#include "contact/law.hpp"
#include "contact/params.hpp"
#include "contact/state.hpp"
#include "core/vec3.hpp"
#include "engine/particles.hpp"
#include "neighbour/pair_search.hpp"

namespace granlab::engine {

// Flags of the last evaluation (bit set).
enum ContactFlag : std::uint8_t { kSliding = 1, kRolling = 2, kTwisting = 4 };

// What the last evaluation of a contact gave, about the centres (for the per-particle sums
// and for measurements between steps). For a wall contact torque_j is unused.
struct ContactForces {
  Vec3 force_i;   // total force on i [N]
  Vec3 torque_i;  // moment about i's centre [N m]
  Vec3 torque_j;  // moment about j's centre [N m]
};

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

// The springs and limits the law reads at every step (contact::for_each_spring_param), in one
// cache line: a hot copy of part of a pair's ContactParams (PairTable::set_params keeps both).
// The rest (r̄, R, the dashpots) is read where a contact forms, is measured, or has dashpots.
struct alignas(64) HotParams {
  double K_n = 0.0, K_s = 0.0, K_r = 0.0, K_t = 0.0;  // [N/m], [N/m], [N m/rad], [N m/rad]
  double mu = 0.0, roll_cap_per_Fn = 0.0, twist_cap_per_Fn = 0.0;  // [-], [m], [m]
};
static_assert(sizeof(HotParams) == 64);
inline HotParams hot_params(const contact::ContactParams& p) {
  HotParams h;
  contact::for_each_spring_param([&](auto field) { field(h) = field(p); });
  return h;
}

// Sphere–sphere contacts. Pair k joins particles i[k] and j[k] (indices) with id[i] < id[j];
// the normal points from j to i (docs/contact-model.md, "Kinematics").
class PairTable {
 public:
  std::size_t size() const { return i.size(); }

  // The active contacts as records sorted by (id_a, id_b).
  std::vector<ContactRecord> records(std::span<const ParticleId> ids) const;
  // Replace the candidates by `pairs` (indices into the current particle order) and give each
  // candidate whose ids match a record that record's history (records must be sorted).
  void rebuild(std::span<const neighbour::Pair> pairs, std::span<const ParticleId> ids,
               std::span<const ContactRecord> history);

  std::vector<std::uint32_t> i, j;             // particle indices
  std::vector<std::uint8_t> active;            // touching at the last evaluation
  std::vector<std::uint8_t> flags;             // ContactFlag bits of the last evaluation
  std::vector<contact::ContactParams> params;  // valid while active (write with set_params)
  std::vector<HotParams> hot;                  // the law's part of params (set_params)
  std::vector<contact::ContactState> state;    // valid while active
  std::vector<ContactForces> out;              // last evaluation (valid while active)
  std::vector<contact::Dissipation> dissipation;  // last step's (ledger on) [J]
  void set_params(std::size_t k, const contact::ContactParams& p) {
    params[k] = p;
    hot[k] = hot_params(p);
  }
  // Per particle p, its pairs k sorted by partner id: inc[inc_start[p] .. inc_start[p+1]).
  // As i is the lower id, the partners of lower id (p is j) come first: p is j of the pairs
  // in [inc_start[p], inc_mid[p]) and i of those in [inc_mid[p], inc_start[p+1]). A pair
  // that is not touching has out[k] = 0, so the per-particle sums need no test.
  std::vector<std::uint32_t> inc_start, inc_mid, inc;
};

// Sphere–wall contacts, sorted by (particle id, wall). The normal is the wall's inward normal.
class WallContactTable {
 public:
  std::size_t size() const { return p.size(); }
  std::vector<ContactRecord> records(std::span<const ParticleId> ids) const;
  // Candidates (particle index, wall index) in any order; sorted here by (id, wall).
  void rebuild(std::vector<std::pair<std::uint32_t, std::uint8_t>> candidates,
               std::span<const ParticleId> ids, std::span<const ContactRecord> history);

  std::vector<std::uint32_t> p;                // particle index
  std::vector<std::uint8_t> wall;              // wall index 0..5
  std::vector<std::uint8_t> active, flags;
  std::vector<contact::ContactParams> params;
  std::vector<contact::ContactState> state;
  std::vector<ContactForces> out;              // on the particle (torque_j unused)
  std::vector<contact::Dissipation> dissipation;
  void set_params(std::size_t k, const contact::ContactParams& q) { params[k] = q; }
  // Per particle index, its wall contacts are entries [first[p], first[p] + count[p]).
  std::vector<std::uint32_t> first;
  std::vector<std::uint8_t> count;
};

}  // namespace granlab::engine
