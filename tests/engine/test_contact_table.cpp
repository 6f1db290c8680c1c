// The pair table's rebuild: each contact's history goes to the new candidate of the same two
// particles, whether it comes from the table before the rebuild (the particles re-sorted or
// not) or from the records of a checkpoint, and the incidence lists keep their fixed order.

#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <numeric>
#include <random>
#include <set>
#include <cstring>

#include "core/parallel.hpp"
#include "engine/contact_table.hpp"
#include "engine/reduction.hpp"

namespace granlab::engine {
namespace {

using neighbour::Pair;

// A contact's values, all different from any other's: its two ids in every field.
contact::ContactParams params_for(ParticleId a, ParticleId b) {
  contact::ContactParams p;
  const double s = static_cast<double>(a) * 1000.0 + static_cast<double>(b);
  p.r_bar = s + 0.1;
  p.R = s + 0.2;
  p.K_n = s + 0.3;
  p.K_s = s + 0.4;
  p.K_r = s + 0.5;
  p.K_t = s + 0.6;
  p.mu = s + 0.7;
  p.roll_cap_per_Fn = s + 0.8;
  p.twist_cap_per_Fn = s + 0.9;
  p.c_n = s + 1.1;
  return p;
}
contact::ContactState state_for(ParticleId a, ParticleId b) {
  const double s = static_cast<double>(a) * 1000.0 + static_cast<double>(b);
  return {{s, -s, 2 * s}, {3 * s, s + 1, -s - 1}, -4 * s, {0.6, 0.0, 0.8}};
}
ContactForces forces_for(ParticleId a, ParticleId b) {
  const double s = static_cast<double>(a) * 1000.0 + static_cast<double>(b);
  return {{s + 0.5, 0, 1}, {0, s + 0.25, 2}, {3, 0, s + 0.125}};
}
std::uint8_t flags_for(ParticleId a, ParticleId b) {
  return static_cast<std::uint8_t>((a + b) % 8);
}

// The candidates among `count` particles: every pair (a, b) with a < b and a + b not a
// multiple of 3, in the (a, b) order of a pair search.
std::vector<Pair> candidates(std::uint32_t count) {
  std::vector<Pair> pairs;
  for (std::uint32_t a = 0; a < count; ++a)
    for (std::uint32_t b = a + 1; b < std::min(count, a + 9); ++b)
      if ((a + b) % 3 != 0) pairs.push_back({a, b});
  return pairs;
}

// A table whose contacts are the candidates with (id_i + 2 id_j) % 5 < 2, each with its values.
PairTable table_with_contacts(const std::vector<Pair>& pairs, const std::vector<ParticleId>& ids) {
  PairTable t;
  t.rebuild(pairs, ids, PairHistory{{}, nullptr, {}});
  for (std::size_t k = 0; k < t.size(); ++k) {
    const ParticleId a = ids[t.i[k]], b = ids[t.j[k]];
    if ((a + 2 * b) % 5 >= 2) continue;
    t.active[k] = 1;
    t.flags[k] = flags_for(a, b);
    t.set_params(k, params_for(a, b));
    t.set_state(k, state_for(a, b));
    t.set_out(k, forces_for(a, b));
  }
  return t;
}

bool same_bits(const auto& x, const auto& y) { return std::memcmp(&x, &y, sizeof x) == 0; }

using IdPairs = std::set<std::pair<ParticleId, ParticleId>>;

// The contacts of table t, by ids.
IdPairs contacts_of(const PairTable& t, const std::vector<ParticleId>& ids) {
  IdPairs c;
  for (std::size_t k = 0; k < t.size(); ++k)
    if (t.active[k]) c.insert({ids[t.i[k]], ids[t.j[k]]});
  return c;
}

// Every candidate of t holds the values of its ids' contact if it is one of `contacts`, and
// none otherwise.
void expect_history_by_ids(const PairTable& t, const std::vector<ParticleId>& ids,
                           const IdPairs& contacts) {
  std::size_t carried = 0;
  for (std::size_t k = 0; k < t.size(); ++k) {
    const ParticleId a = ids[t.i[k]], b = ids[t.j[k]];
    ASSERT_LT(a, b);
    const bool had = contacts.count({a, b}) == 1;
    ASSERT_EQ(t.active[k] != 0, had) << a << "-" << b;
    if (!had) {
      EXPECT_EQ(t.flags[k], 0);
      EXPECT_TRUE(same_bits(t.state_of(k), contact::ContactState{}));
      continue;
    }
    ++carried;
    EXPECT_EQ(t.flags[k], flags_for(a, b));
    EXPECT_TRUE(same_bits(t.params[k], params_for(a, b)));
    EXPECT_TRUE(same_bits(t.state_of(k), state_for(a, b)));
    EXPECT_TRUE(same_bits(t.out_of(k), forces_for(a, b)));
  }
  EXPECT_GT(carried, t.size() / 5);
}

// The incidence lists of every particle: its pairs by increasing partner id, lower ids first.
void expect_incidence_in_partner_order(const PairTable& t, const std::vector<ParticleId>& ids) {
  for (std::size_t p = 0; p + 1 < t.inc_start.size(); ++p) {
    ParticleId last = 0;
    bool first = true;
    for (std::uint32_t e = t.inc_start[p]; e < t.inc_start[p + 1]; ++e) {
      const std::uint32_t k = t.inc[e];
      const bool p_is_j = e < t.inc_mid[p];
      ASSERT_EQ(p_is_j ? t.j[k] : t.i[k], p);
      const ParticleId partner = ids[p_is_j ? t.i[k] : t.j[k]];
      if (!first) {
        EXPECT_LT(last, partner);
      }
      last = partner;
      first = false;
    }
  }
}

class PairTableRebuild : public ::testing::TestWithParam<int> {  // threads
 protected:
  void SetUp() override {
    omp_set_num_threads(GetParam());
    parallel_min_items() = 0;  // parallel loops even for these few pairs
  }
  void TearDown() override {
    omp_set_num_threads(2);
    parallel_min_items() = 4096;
  }
};

TEST_P(PairTableRebuild, CarriesEachContactToTheCandidateOfItsParticlesAfterAReSort) {
  constexpr std::uint32_t n = 300;
  std::vector<ParticleId> ids(n);
  std::iota(ids.begin(), ids.end(), 0);
  const std::vector<Pair> pairs = candidates(n);
  const PairTable before = table_with_contacts(pairs, ids);
  const IdPairs contacts = contacts_of(before, ids);
  EXPECT_GT(contacts.size(), pairs.size() / 3);

  // The particles re-sorted: order[k] = the old index of the particle now at k.
  std::vector<std::uint32_t> order(n), new_index(n);
  std::iota(order.begin(), order.end(), 0u);
  std::shuffle(order.begin(), order.end(), std::mt19937(7));
  std::vector<ParticleId> ids_now(n);
  for (std::uint32_t k = 0; k < n; ++k) {
    ids_now[k] = ids[order[k]];
    new_index[order[k]] = k;
  }
  // The same candidates in the new indices, in another order, some lost and some new: the
  // (a, b) order of the search in the new indices, less the pairs of id sum ≡ 0 (mod 7), plus
  // pairs that were no candidates.
  std::vector<Pair> now;
  for (const Pair& p : pairs) {
    if ((ids[p.a] + ids[p.b]) % 7 == 0) continue;
    const std::uint32_t a = new_index[p.a], b = new_index[p.b];
    now.push_back({std::min(a, b), std::max(a, b)});
  }
  for (std::uint32_t a = 0; a + 40 < n; a += 13) now.push_back({new_index[a], new_index[a + 40]});
  std::sort(now.begin(), now.end(), [](const Pair& x, const Pair& y) {
    return x.a != y.a ? x.a < y.a : x.b < y.b;
  });

  PairTable carried;
  carried.rebuild(now, ids_now, PairHistory{{}, &before, new_index});
  IdPairs kept;  // the contacts whose pair is still a candidate
  for (const auto& c : contacts)
    if ((c.first + c.second) % 7 != 0) kept.insert(c);
  EXPECT_LT(kept.size(), contacts.size());
  expect_history_by_ids(carried, ids_now, kept);
  expect_incidence_in_partner_order(carried, ids_now);

  // The same from the records of the table before (a checkpoint): the same table, bit for bit.
  const std::vector<ContactRecord> records = before.records(ids);
  PairTable restored;
  restored.rebuild(now, ids_now, PairHistory{records, nullptr, {}});
  ASSERT_EQ(restored.size(), carried.size());
  for (std::size_t k = 0; k < carried.size(); ++k) {
    EXPECT_EQ(restored.active[k], carried.active[k]);
    EXPECT_EQ(restored.flags[k], carried.flags[k]);
    EXPECT_TRUE(same_bits(restored.params[k], carried.params[k]));
    EXPECT_TRUE(same_bits(restored.state_of(k), carried.state_of(k)));
    EXPECT_TRUE(same_bits(restored.out_of(k), carried.out_of(k)));
  }
  EXPECT_EQ(restored.inc, carried.inc);
  EXPECT_EQ(restored.inc_mid, carried.inc_mid);
}

TEST_P(PairTableRebuild, KeepsEveryContactWhenNothingMoved) {
  constexpr std::uint32_t n = 120;
  std::vector<ParticleId> ids(n);
  for (std::uint32_t k = 0; k < n; ++k) ids[k] = (k * 37) % n;  // memory order ≠ id order
  const std::vector<Pair> pairs = candidates(n);
  const PairTable before = table_with_contacts(pairs, ids);
  PairTable again;
  again.rebuild(pairs, ids, PairHistory{{}, &before, {}});
  expect_history_by_ids(again, ids, contacts_of(before, ids));
  EXPECT_EQ(contacts_of(again, ids).size(), contacts_of(before, ids).size());
  EXPECT_EQ(again.inc, before.inc);
  EXPECT_EQ(again.find(again.j[5], again.i[5], ids), 5u);  // either order of the two
  EXPECT_EQ(again.find(0, 100, ids), again.size());        // no such candidate
}

// The domains of a team (PairTable::arrange), checked against their definition pair by pair:
// every (pair, endpoint) is read from an entry that the endpoint's own thread evaluates — the
// pair, or a mirror holding the pair's values — and no thread has a mirror it does not need.
void expect_arranged(const PairTable& t, const PairTable& plain, int threads,
                     const std::vector<std::size_t>& cut) {
  const Domains& d = t.domains();
  ASSERT_EQ(d.threads, threads);
  ASSERT_EQ(t.size(), plain.size());
  const std::size_t n = t.size(), pair_blocks = (n + kReductionBlock - 1) / kReductionBlock;
  ASSERT_EQ(d.pair_block.size(), static_cast<std::size_t>(threads) + 1);
  EXPECT_EQ(d.pair_block.front(), 0u);
  EXPECT_EQ(d.pair_block.back(), pair_blocks);
  auto domain = [&](std::uint32_t p) {
    const std::size_t b = p / kParticleBlock;
    for (int u = 0; u < threads; ++u)
      if (b >= cut[u] && b < cut[u + 1]) return u;
    ADD_FAILURE() << "particle " << p << " in no domain";
    return 0;
  };
  auto owner = [&](std::size_t k) {
    for (int u = 0; u < threads; ++u)
      if (k / kReductionBlock >= d.pair_block[u] && k / kReductionBlock < d.pair_block[u + 1]) return u;
    ADD_FAILURE() << "pair " << k << " of no thread";
    return 0;
  };
  auto thread_of_entry = [&](std::size_t m) {
    if (m < n) return owner(m);
    for (int u = 0; u < threads; ++u)
      if (m >= d.mirror[u] && m < d.mirror_end[u]) return u;
    ADD_FAILURE() << "entry " << m << " evaluated by no thread";
    return 0;
  };
  for (int u = 0; u < threads; ++u) {
    EXPECT_LE(d.pair_block[u], d.pair_block[u + 1]);
    if (d.mirror[u] < d.mirror_end[u]) {
      EXPECT_EQ(d.mirror[u] % 64, 0u);  // whole packs
    }
    EXPECT_GE(d.mirror[u], u == 0 ? n : d.mirror_end[u - 1]);
  }
  std::vector<std::size_t> readers(t.i.size(), 0);
  std::size_t mirrored = 0;
  for (std::size_t p = 0; p + 1 < t.inc_start.size(); ++p) {
    const auto pp = static_cast<std::uint32_t>(p);
    for (std::uint32_t e = t.inc_start[p]; e < t.inc_start[p + 1]; ++e) {
      const std::uint32_t k = t.inc[e], m = t.read[e];
      ASSERT_EQ(t.inc[e], plain.inc[e]);
      EXPECT_EQ(thread_of_entry(m), domain(pp)) << "particle " << p << ", pair " << k;
      EXPECT_EQ(m == k, owner(k) == domain(pp));
      ++readers[m];
      if (m != k) {  // a mirror: the pair's entry, value for value
        ++mirrored;
        EXPECT_EQ(t.i[m], t.i[k]);
        EXPECT_EQ(t.j[m], t.j[k]);
        EXPECT_EQ(t.active[m], t.active[k]);
        EXPECT_EQ(t.flags[m], t.flags[k]);
        EXPECT_TRUE(same_bits(t.params[m], t.params[k]));
        EXPECT_TRUE(same_bits(t.state_of(m), t.state_of(k)));
        EXPECT_TRUE(same_bits(t.out_of(m), t.out_of(k)));
      }
    }
  }
  EXPECT_GT(mirrored, 0u);
  for (int u = 0; u < threads; ++u)
    for (std::size_t m = d.mirror[u]; m < d.mirror_end[u]; ++m)
      EXPECT_GE(readers[m], 1u) << "mirror " << m << " that no particle reads";
  // The candidates and their records are those of the table without domains.
  for (std::size_t k = 0; k < n; ++k) {
    EXPECT_EQ(t.i[k], plain.i[k]);
    EXPECT_EQ(t.active[k], plain.active[k]);
    EXPECT_TRUE(same_bits(t.state_of(k), plain.state_of(k)));
  }
}

TEST_P(PairTableRebuild, ArrangesDomainsWhoseThreadsReadOnlyWhatTheyEvaluate) {
  // Enough particles and pairs for several blocks of each (kParticleBlock, kReductionBlock),
  // partners up to 8 indices apart, so that pairs join neighbouring domains.
  constexpr std::uint32_t n = 1800;
  std::vector<ParticleId> ids(n);
  for (std::uint32_t k = 0; k < n; ++k) ids[k] = (k * 389) % n;  // memory order ≠ id order
  const std::vector<Pair> pairs = candidates(n);
  const PairTable plain = table_with_contacts(pairs, ids);
  const std::size_t blocks = (n + kParticleBlock - 1) / kParticleBlock;  // 8
  ASSERT_GE(plain.size(), 3 * kReductionBlock);
  PairTable t = plain;
  for (const std::vector<std::size_t>& cut :
       {std::vector<std::size_t>{0, 4, blocks}, {0, 1, blocks}, {0, 3, 5, blocks}, {0, 2, 3, 6, blocks}}) {
    const int threads = static_cast<int>(cut.size()) - 1;
    t.arrange(threads, cut);
    SCOPED_TRACE(threads);
    expect_arranged(t, plain, threads, cut);
    EXPECT_EQ(t.records(ids).size(), plain.records(ids).size());  // mirrors are not contacts
    // The touching lists hold for each particle the touching entries its thread evaluates:
    // filtered again where the particle reads a mirror (stale), kept where nothing changed.
    for (std::size_t p = 0; p < n; ++p) {
      bool reads_mirror = false;
      for (std::uint32_t e = t.inc_start[p]; e < t.inc_start[p + 1]; ++e)
        reads_mirror |= t.read[e] != t.inc[e];
      if (reads_mirror) {
        EXPECT_EQ(t.stale[p], 1) << "particle " << p;
      }
      if (t.stale[p]) t.refresh_touching(p);
      std::vector<std::uint32_t> want;
      for (std::uint32_t e = t.inc_start[p]; e < t.inc_mid[p]; ++e)
        if (t.active[t.read[e]]) want.push_back(t.read[e]);
      const std::size_t as_j = want.size();
      for (std::uint32_t e = t.inc_mid[p]; e < t.inc_start[p + 1]; ++e)
        if (t.active[t.read[e]]) want.push_back(t.read[e]);
      EXPECT_EQ(std::vector<std::uint32_t>(t.act.begin() + t.inc_start[p], t.act.begin() + t.act_end[p]), want)
          << "particle " << p;
      EXPECT_EQ(t.act_mid[p] - t.inc_start[p], as_j);
    }
  }
  t.arrange(1, std::vector<std::size_t>{0, blocks});  // no domains: no mirrors
  EXPECT_EQ(t.domains().threads, 1);
  EXPECT_EQ(t.i.size(), t.size());
  EXPECT_EQ(t.read, t.inc);
}

// The wall table is stored by (particle index, wall), so that the entries of each range of
// particles (a thread's domain) are a range of it (entries_of); by_id lists the same entries
// in (particle id, wall) order, the order of every sum over them.
TEST(WallContactTableRebuild, StoresByIndexAndListsTheSameEntriesById) {
  const std::uint32_t n = 600;
  std::vector<ParticleId> ids(n);
  std::iota(ids.begin(), ids.end(), ParticleId{0});
  std::mt19937 rng(7);
  std::shuffle(ids.begin(), ids.end(), rng);  // ids in no relation to indices
  std::vector<std::pair<std::uint32_t, std::uint8_t>> candidates;
  for (std::uint32_t p = n; p-- > 0;)  // in no particular order
    for (std::uint8_t q = 6; q-- > 0;)
      if ((p * 7 + q * 3) % 11 < 2) candidates.emplace_back(p, q);  // 0 to 2 walls each
  WallContactTable t;
  t.rebuild(candidates, ids, {});
  ASSERT_EQ(t.size(), candidates.size());
  for (std::size_t k = 1; k < t.size(); ++k)  // by index, then wall
    ASSERT_TRUE(t.p[k - 1] < t.p[k] || (t.p[k - 1] == t.p[k] && t.wall[k - 1] < t.wall[k]));
  ASSERT_EQ(t.by_id.size(), t.size());
  EXPECT_EQ(std::set<std::uint32_t>(t.by_id.begin(), t.by_id.end()).size(), t.size());
  for (std::size_t e = 1; e < t.by_id.size(); ++e) {  // by id, then wall
    const std::uint32_t a = t.by_id[e - 1], b = t.by_id[e];
    ASSERT_TRUE(ids[t.p[a]] < ids[t.p[b]] || (t.p[a] == t.p[b] && t.wall[a] < t.wall[b]));
  }
  for (const auto& [lo, hi] : {std::pair<std::uint32_t, std::uint32_t>{0, n}, {0, 256}, {256, 512},
                              {512, n}, {100, 100}, {599, 600}}) {
    const auto [begin, end] = t.entries_of(lo, hi);
    std::size_t want = 0;
    for (std::uint32_t k = 0; k < t.size(); ++k) {
      const bool inside = t.p[k] >= lo && t.p[k] < hi;
      want += inside;
      EXPECT_EQ(inside, k >= begin && k < end) << "entry " << k << ", particles " << lo << " .. " << hi;
    }
    EXPECT_EQ(end - begin, want);
  }
  for (std::uint32_t q = 0; q < n; ++q)  // each particle's entries: first[q] .. + count[q]
    for (std::uint32_t k = t.first[q]; k < t.first[q] + t.count[q]; ++k) EXPECT_EQ(t.p[k], q);
}

INSTANTIATE_TEST_SUITE_P(Threads, PairTableRebuild, ::testing::Values(1, 2));

}  // namespace
}  // namespace granlab::engine
