#include "engine/contact_table.hpp"

#include <algorithm>
#include <numeric>

#include "core/parallel.hpp"
#include "engine/reduction.hpp"

namespace granlab::engine {

namespace {

// Give candidate slots whose key matches a record that record's history. keys[k] is the key
// of candidate k; history is sorted. Walks both in key order (merge, no hashing).
template <class Table>
void adopt_history(Table& t, const std::vector<std::pair<std::uint64_t, std::uint64_t>>& keys,
                   std::span<const ContactRecord> history) {
  std::vector<std::uint32_t> by_key(keys.size());
  std::iota(by_key.begin(), by_key.end(), 0u);
  std::sort(by_key.begin(), by_key.end(),
            [&](std::uint32_t x, std::uint32_t y) { return keys[x] < keys[y]; });
  std::size_t h = 0;
  for (std::uint32_t k : by_key) {
    const auto key = keys[k];
    while (h < history.size() && std::pair{history[h].a, history[h].b} < key) ++h;
    if (h < history.size() && history[h].a == key.first && history[h].b == key.second) {
      t.active[k] = 1;
      t.flags[k] = history[h].flags;
      t.set_params(k, history[h].params);
      t.set_state(k, history[h].state);
      t.set_out(k, history[h].forces);
    }
  }
}

}  // namespace

std::vector<ContactRecord> PairTable::records(std::span<const ParticleId> ids) const {
  std::vector<ContactRecord> recs;
  for (std::size_t k = 0; k < size(); ++k) {
    if (!active[k]) continue;
    recs.push_back({ids[i[k]], ids[j[k]], params[k], state_of(k), out_of(k), flags[k], {}});
  }
  std::sort(recs.begin(), recs.end());
  return recs;
}

void PairTable::rebuild(std::span<const neighbour::Pair> pairs, std::span<const ParticleId> ids,
                        const PairHistory& history) {
  const std::size_t n = pairs.size();
  n_ = n;
  domains_ = {};
  // Room for the mirrors that arrange() adds past the candidates (a few per cent of them on
  // two threads): added, they then fit without moving the table (a move touches new pages,
  // core/memory_policy.hpp).
  reserve_entries(n + n / 4);
  i.resize(n);
  j.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    std::uint32_t a = pairs[k].a, b = pairs[k].b;
    if (ids[a] > ids[b]) std::swap(a, b);  // i is the lower id: physics independent of order
    i[k] = a;
    j[k] = b;
  }
  active.assign(n, 0);
  flags.assign(n, 0);
  params.assign(n, {});
  columns.assign(n);

  // Incidence lists, each particle's pairs in increasing partner id (a fixed summation order).
  const std::size_t np = ids.size();
  inc_start.assign(np + 1, 0);
  for (std::size_t k = 0; k < n; ++k) {
    ++inc_start[i[k] + 1];
    ++inc_start[j[k] + 1];
  }
  for (std::size_t p = 0; p < np; ++p) inc_start[p + 1] += inc_start[p];
  inc.resize(2 * n);
  std::vector<std::uint32_t> fill(inc_start.begin(), inc_start.end() - 1);
  for (std::size_t k = 0; k < n; ++k) {
    const auto kk = static_cast<std::uint32_t>(k);
    inc[fill[i[k]]++] = kk << 1;
    inc[fill[j[k]]++] = (kk << 1) | 1u;
  }
  inc_mid.assign(np, 0);
  // Each particle's own list: any thread, the same lists.
#pragma omp parallel for schedule(static) if (np >= parallel_min_items())
  for (std::size_t p = 0; p < np; ++p) {
    auto partner = [&](std::uint32_t e) { return (e & 1u) ? ids[i[e >> 1]] : ids[j[e >> 1]]; };
    const auto first = inc.begin() + inc_start[p], last = inc.begin() + inc_start[p + 1];
    std::sort(first, last,
              [&](std::uint32_t x, std::uint32_t y) { return partner(x) < partner(y); });
    // Partners of lower id (p is j, bit set) first, then of higher id (p is i).
    std::uint32_t mid = inc_start[p];
    while (mid < inc_start[p + 1] && (inc[mid] & 1u)) ++mid;
    inc_mid[p] = mid;
    for (auto e = first; e != last; ++e) *e >>= 1;  // keep the pair index only
  }
  read = inc;
  act.assign(inc.size(), 0);
  act_mid.assign(np, 0);
  act_end.assign(np, 0);
  stale.assign(np, 1);
  gap_at_build.assign(n, -1.0);
  reach.assign((n + kReductionBlock - 1) / kReductionBlock, 0);

  if (history.before) {
    // Every contact of the table before, to the candidate of the same two particles: a lookup
    // in the short list of its lower-id particle. Each contact writes its own candidate.
    const PairTable& old = *history.before;
    const std::span<const std::uint32_t> moved = history.new_index;
    auto now = [&](std::uint32_t o) { return moved.empty() ? o : moved[o]; };
    const std::size_t m = old.size();
#pragma omp parallel for schedule(static) if (m >= parallel_min_items())
    for (std::size_t ko = 0; ko < m; ++ko) {
      if (!old.active[ko]) continue;
      const std::size_t k = find(now(old.i[ko]), now(old.j[ko]), ids);
      if (k < n) copy_contact(k, old, ko);
    }
  } else {
    std::vector<std::pair<std::uint64_t, std::uint64_t>> keys(n);
    for (std::size_t k = 0; k < n; ++k) keys[k] = {ids[i[k]], ids[j[k]]};
    adopt_history(*this, keys, history.records);
  }
  // A contact carried over may lie past the pairs that overlap now, if it opened since it was
  // last evaluated: the pair pass evaluates it at least once.
  for (std::size_t k = 0; k < n; ++k)
    if (active[k]) reach[k / kReductionBlock] = static_cast<std::uint32_t>(k + 1);
}

std::size_t PairTable::find(std::uint32_t a, std::uint32_t b,
                            std::span<const ParticleId> ids) const {
  if (ids[a] > ids[b]) std::swap(a, b);  // a is i, b is j: a's pairs of higher-id partners
  for (std::uint32_t e = inc_mid[a]; e < inc_start[a + 1]; ++e)
    if (j[inc[e]] == b) return inc[e];
  return size();
}

void PairTable::resize_entries(const std::size_t n) {
  i.resize(n, 0);
  j.resize(n, 0);
  active.resize(n, 0);
  flags.resize(n, 0);
  params.resize(n, {});
  columns.resize(n);
}

void PairTable::reserve_entries(const std::size_t n) {
  i.reserve(n);
  j.reserve(n);
  active.reserve(n);
  flags.reserve(n);
  params.reserve(n);
  columns.reserve(n);
}

void PairTable::copy_contact(std::size_t k, const PairTable& from, std::size_t kf) {
  active[k] = 1;
  flags[k] = from.flags[kf];
  set_params(k, from.params[kf]);
  set_state(k, from.state_of(kf));
  set_out(k, from.out_of(kf));
}

void PairTable::copy_entry(std::size_t to, std::size_t from) {
  i[to] = i[from];
  j[to] = j[from];
  active[to] = active[from];
  flags[to] = flags[from];
  params[to] = params[from];
  set_state(to, state_of(from));
  set_out(to, out_of(from));
}

void PairTable::refresh_touching(std::size_t p) {
  std::uint32_t o = inc_start[p];
  for (std::uint32_t e = inc_start[p]; e < inc_mid[p]; ++e)
    if (active[read[e]]) act[o++] = read[e];
  act_mid[p] = o;
  for (std::uint32_t e = inc_mid[p]; e < inc_start[p + 1]; ++e)
    if (active[read[e]]) act[o++] = read[e];
  act_end[p] = o;
  stale[p] = 0;
}

void PairTable::arrange(const int threads, const std::span<const std::size_t> cut) {
  const std::size_t n = n_, np = inc_start.size() - 1;
  const std::size_t particle_blocks = (np + kParticleBlock - 1) / kParticleBlock;
  const std::size_t pair_blocks = (n + kReductionBlock - 1) / kReductionBlock;
  // The mirrors of an earlier arrangement go; the candidates keep their entries.
  resize_entries(n);
  // The particles that read a mirror, before or after, have their lists filtered again.
  for (std::size_t p = 0; p < np; ++p)
    for (std::uint32_t e = inc_start[p]; e < inc_start[p + 1]; ++e)
      if (read[e] != inc[e]) {
        stale[p] = 1;
        read[e] = inc[e];
      }
  domains_ = {};
  if (threads <= 1) return;
  Domains& d = domains_;
  d.threads = threads;
  d.particle_block.assign(cut.begin(), cut.end());
  std::vector<int> domain_of_block(particle_blocks, 0);
  for (int t = 0; t < threads; ++t)
    for (std::size_t b = cut[t]; b < cut[t + 1]; ++b) domain_of_block[b] = t;
  auto domain = [&](std::uint32_t p) { return domain_of_block[p / kParticleBlock]; };
  // The pair blocks: the table is in (a, b) order by blocks (a < b the particle indices), so
  // the pairs whose a lies in the domains before thread t's are the first `before[t]`.
  std::vector<std::size_t> before(threads + 1, 0);
  for (std::size_t k = 0; k < n; ++k) ++before[domain(std::min(i[k], j[k])) + 1];
  d.pair_block.assign(threads + 1, 0);
  for (int t = 1; t <= threads; ++t) {
    before[t] += before[t - 1];
    const std::size_t nearest = (before[t] + kReductionBlock / 2) / kReductionBlock;
    d.pair_block[t] = std::clamp(nearest, d.pair_block[t - 1], pair_blocks);
  }
  d.pair_block[threads] = pair_blocks;
  std::vector<int> owner_of_block(pair_blocks, 0);
  for (int t = 0; t < threads; ++t)
    for (std::size_t b = d.pair_block[t]; b < d.pair_block[t + 1]; ++b) owner_of_block[b] = t;
  // Each thread's mirrors: the pairs another thread evaluates with a particle in its domain,
  // in table order, the touching ones first (whole packs of them, as in the candidates'
  // blocks).
  std::vector<std::vector<std::uint32_t>> mirrored(threads);
  for (std::size_t k = 0; k < n; ++k) {
    const int owner = owner_of_block[k / kReductionBlock], di = domain(i[k]), dj = domain(j[k]);
    if (di != owner) mirrored[di].push_back(static_cast<std::uint32_t>(k));
    if (dj != owner && dj != di) mirrored[dj].push_back(static_cast<std::uint32_t>(k));
  }
  // Each thread's mirrors start on a multiple of kMirrorAlign: whole packs of any width.
  constexpr std::size_t kMirrorAlign = 64;
  auto aligned = [](std::size_t e) { return (e + kMirrorAlign - 1) / kMirrorAlign * kMirrorAlign; };
  d.mirror.assign(threads, 0);
  d.mirror_end.assign(threads, 0);
  std::size_t end = n;
  for (int t = 0; t < threads; ++t) {
    std::stable_partition(mirrored[t].begin(), mirrored[t].end(),
                          [&](std::uint32_t k) { return active[k] != 0; });
    d.mirror[t] = mirrored[t].empty() ? end : aligned(end);
    d.mirror_end[t] = d.mirror[t] + mirrored[t].size();
    end = d.mirror_end[t];
  }
  // Entries between two threads' mirrors are never evaluated: inactive, particles 0 and 0.
  resize_entries(end);
  for (int t = 0; t < threads; ++t)
    for (std::size_t q = 0; q < mirrored[t].size(); ++q) {
      const std::uint32_t k = mirrored[t][q];
      const std::size_t m = d.mirror[t] + q;
      copy_entry(m, k);
      for (const std::uint32_t p : {i[k], j[k]}) {  // the endpoints in t's domain read m
        if (domain(p) != t) continue;
        stale[p] = 1;
        for (std::uint32_t e = inc_start[p]; e < inc_start[p + 1]; ++e)
          if (inc[e] == k) read[e] = static_cast<std::uint32_t>(m);
      }
    }
}

std::vector<ContactRecord> WallContactTable::records(std::span<const ParticleId> ids) const {
  std::vector<ContactRecord> recs;
  for (std::size_t k = 0; k < size(); ++k) {
    if (!active[k]) continue;
    recs.push_back({ids[p[k]], wall[k], params[k], state[k], out[k], flags[k], {}});
  }
  std::sort(recs.begin(), recs.end());
  return recs;
}

void WallContactTable::rebuild(std::vector<std::pair<std::uint32_t, std::uint8_t>> candidates,
                               std::span<const ParticleId> ids,
                               std::span<const ContactRecord> history) {
  std::sort(candidates.begin(), candidates.end());  // by (index, wall)
  const std::size_t n = candidates.size();
  p.resize(n);
  wall.resize(n);
  std::vector<std::pair<std::uint64_t, std::uint64_t>> keys(n);
  for (std::size_t k = 0; k < n; ++k) {
    p[k] = candidates[k].first;
    wall[k] = candidates[k].second;
    keys[k] = {ids[p[k]], wall[k]};
  }
  active.assign(n, 0);
  flags.assign(n, 0);
  params.assign(n, {});
  state.assign(n, {});
  out.assign(n, {});
  adopt_history(*this, keys, history);
  first.assign(ids.size(), 0);
  count.assign(ids.size(), 0);
  for (std::size_t k = n; k-- > 0;) {  // entries of one particle are contiguous
    first[p[k]] = static_cast<std::uint32_t>(k);
    ++count[p[k]];
  }
  by_id.resize(n);
  std::iota(by_id.begin(), by_id.end(), 0u);
  std::sort(by_id.begin(), by_id.end(),
            [&](std::uint32_t x, std::uint32_t y) { return keys[x] < keys[y]; });
  sum_rows.assign(n, {});
}

std::pair<std::size_t, std::size_t> WallContactTable::entries_of(std::uint32_t p_begin,
                                                                 std::uint32_t p_end) const {
  auto at = [&](std::uint32_t particle) {
    return static_cast<std::size_t>(std::lower_bound(p.begin(), p.end(), particle) - p.begin());
  };
  return {at(p_begin), at(p_end)};
}

}  // namespace granlab::engine
