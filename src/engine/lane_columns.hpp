#pragma once
// Per-entry values of a table stored in blocks of W entries, value by value within a block
// (an "array of structures of arrays"): value f of entry k is lane k % W of row f of block
// k / W. The W entries of a block then load and store as whole packs (core/pack.hpp) with plain
// vector moves — no transposes — and one entry reads and writes lane by lane. The pair table
// keeps the law's per-step state this way (contact_table.hpp, pair_pass.hpp).

#include <cstddef>
#include <type_traits>
#include <vector>

#include "core/lanes.hpp"
#include "core/pack.hpp"
#include "core/vec3.hpp"

namespace granlab::engine {

// Values: what one entry holds, as a traits struct —
//   template <class S> using Of = ...;   the struct on a lane type S (double, or Pack<W>)
//   static constexpr int count;          how many doubles it lists
//   static void each(X& x, F&& f);       f(value) for each of them, in a fixed order
template <class Values, int W>
class LaneColumns {
 public:
  using One = typename Values::template Of<double>;
  // (W = 1: the entries one by one; there is no pack of one lane)
  using Packed = typename Values::template Of<std::conditional_t<(W > 1), Pack<W>, double>>;

  // n entries, all values zero.
  void assign(std::size_t n) {
    n_ = n;
    blocks_.assign((n + W - 1) / W, Block{});
  }
  std::size_t size() const { return n_; }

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
  // Entries k .. k + W − 1, k a multiple of W.
  [[gnu::always_inline]] Packed load(std::size_t k) const {
    Packed x{};
    int f = 0;
    Values::each(x, [&](Pack<W>& v) { v = granlab::load<W>(row(k, f++)); });
    return x;
  }
  // Stores entries k .. k + W − 1 for the lanes of `on` only: the others keep their values.
  [[gnu::always_inline]] void store_where(std::size_t k, const Packed& x, const Mask<W>& on) {
    int f = 0;
    Values::each(x, [&](const Pack<W>& v) {
      double* const p = row(k, f++);
      granlab::store<W>(p, select(on, v, granlab::load<W>(p)));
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
  // Where value f of entry k is (to prefetch it).
  const double* address(std::size_t k, int f) const { return blocks_[k / W].v + f * W + k % W; }
  // Values f, f + 1, f + 2 of entry k as a vector.
  Vec3 vec(std::size_t k, int f) const {
    const double* b = blocks_[k / W].v + k % W;
    return {b[f * W], b[(f + 1) * W], b[(f + 2) * W]};
  }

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
