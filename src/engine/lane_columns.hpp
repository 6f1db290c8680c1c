#pragma once
// Per-entry values of a table stored in blocks of W entries, value by value within a block
// (an "array of structures of arrays"): value f of entry k is lane k % W of row f of block
// k / W. The W entries of a block then load and store as whole packs (core/pack.hpp) with plain
// vector moves — no transposes — and one entry reads and writes lane by lane. The pair table
// keeps the law's per-step state this way (contact_table.hpp, pair_pass.hpp).

#include <algorithm>
#include <cstddef>
#include <vector>

#include "core/lanes.hpp"
#include "core/pack.hpp"

namespace granlab::engine {

// Values: what one entry holds, as a traits struct —
//   template <class S> using Of = ...;   the struct on a lane type S (double, or Pack<W>)
//   static constexpr int count;          how many doubles it lists
//   static void each(X& x, F&& f);       f(value) for each of them, in a fixed order
template <class Values, int W>
class LaneColumns {
 public:
  using One = typename Values::template Of<double>;

  // n entries, all values zero.
  void assign(std::size_t n) {
    n_ = n;
    blocks_.assign((n + W - 1) / W, Block{});
  }
  // n entries: the first min(n, size()) keep their values (a block's place does not move),
  // the others are zero.
  void resize(std::size_t n) {
    if (n < n_)  // the cut block's entries past n zeroed, as assign would leave them
      for (std::size_t k = n; k < std::min(n_, (n + W - 1) / W * W); ++k)
        for (int f = 0; f < Values::count; ++f) value(k, f) = 0.0;
    n_ = n;
    blocks_.resize((n + W - 1) / W, Block{});
  }
  std::size_t size() const { return n_; }
  // Room for n entries without a new allocation (no value changes).
  void reserve(std::size_t n) { blocks_.reserve((n + W - 1) / W); }

  One get(std::size_t k) const {
    One x{};
    int f = 0;
    Values::each(x, [&](double& v) { v = value(k, f++); });
    return x;
  }
  void set(std::size_t k, const One& x) {
    int f = 0;
    Values::each(x, [&](const double& v) { value(k, f++) = v; });
  }
  // Entries k .. k + P − 1 as packs of P lanes, k a multiple of W: the block of k (P = W), or
  // it and the next one (P = 2W, joined lane by lane: packs of 8 over blocks of 4).
  template <int P = W>
  [[gnu::always_inline]] typename Values::template Of<Pack<P>> load(std::size_t k) const {
    static_assert(P == W || P == 2 * W, "one block or two");
    typename Values::template Of<Pack<P>> x{};
    int f = 0;
    Values::each(x, [&](Pack<P>& v) {
      if constexpr (P == W) v = granlab::load<W>(row(k, f));
      else v = join(granlab::load<W>(row(k, f)), granlab::load<W>(row(k + W, f)));
      ++f;
    });
    return x;
  }
  // Stores entries k .. k + P − 1 (as load) for the lanes of `on` only: the others keep their
  // values.
  template <int P = W>
  [[gnu::always_inline]] void store_where(std::size_t k, const typename Values::template Of<Pack<P>>& x,
                                          const Mask<P>& on) {
    static_assert(P == W || P == 2 * W, "one block or two");
    int f = 0;
    Values::each(x, [&](const Pack<P>& v) {
      double* const p = row(k, f);
      if constexpr (P == W) {
        granlab::store<W>(p, select(on, v, granlab::load<W>(p)));
      } else {
        double* const q = row(k + W, f);
        const Pack<P> kept = select(on, v, join(granlab::load<W>(p), granlab::load<W>(q)));
        granlab::store<W>(p, low_half(kept));
        granlab::store<W>(q, high_half(kept));
      }
      ++f;
    });
  }

  // Starts fetching the block that holds entry k, a cache line every 64 bytes from its start
  // (a line it shares with the next block comes with that block's first): ForWrite for values
  // about to be stored, else for values read once (non-temporal: the caches need not keep
  // them).
  template <bool ForWrite>
  [[gnu::always_inline]] void prefetch_block(std::size_t k) const {
    const char* const first = reinterpret_cast<const char*>(blocks_[k / W].v);
    for (std::size_t at = 0; at < sizeof(Block); at += kLine)
      __builtin_prefetch(first + at, ForWrite ? 1 : 0, ForWrite ? 3 : 0);
  }
  double& value(std::size_t k, int f) { return blocks_[k / W].v[f * W + k % W]; }
  double value(std::size_t k, int f) const { return blocks_[k / W].v[f * W + k % W]; }

 private:
  double* row(std::size_t k, int f) { return blocks_[k / W].v + f * W; }
  const double* row(std::size_t k, int f) const { return blocks_[k / W].v + f * W; }
  static constexpr std::size_t kLine = 64;  // bytes of a cache line
  struct alignas(8 * W) Block {
    double v[Values::count * W]{};
  };
  std::vector<Block> blocks_;
  std::size_t n_ = 0;
};

}  // namespace granlab::engine
