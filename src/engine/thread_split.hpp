#pragma once
// How a parallel pass shares its blocks among the threads: one contiguous range each, whose
// boundaries move towards equal busy times. The work of a block is not the same on every
// thread: a thread's blocks near another's domain cost it mirrors and reads of what the other
// core wrote (docs/engine.md, "Threads"), and a lab sample's walls and shear bands put more
// contacts on one side. Any split gives the same bits, so this changes only the speed. The
// engine's domains use it (step.cpp, arrange_domains): prepare, record each thread's busy
// time at every step, update after many steps, then share.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <span>
#include <vector>

namespace granlab::engine {

// A thread's contiguous share [begin, end) of a pass's items (blocks).
struct Share {
  std::size_t begin, end;
};

class ThreadSplit {
 public:
  // gain: the part of a boundary's imbalance corrected per update (kGain, for an update
  // after every pass; more for updates from busy times summed over many passes).
  explicit ThreadSplit(double gain = kGain) : gain_(gain) {}
  // Thread `me` of `threads`: its blocks of `blocks`. The boundaries are fractions of the
  // blocks; equal shares until the first update for this team size.
  Share share(std::size_t blocks, int threads, int me) const {
    if (threads <= 1) return {0, blocks};
    const bool learned = static_cast<int>(cut_.size()) == threads - 1;
    auto at = [&](int t) -> std::size_t {  // the first block of thread t
      if (t <= 0) return 0;
      if (t >= threads) return blocks;
      const double f = learned ? cut_[t - 1] : static_cast<double>(t) / threads;
      return std::min(blocks, static_cast<std::size_t>(f * static_cast<double>(blocks) + 0.5));
    };
    return {at(me), at(me + 1)};
  }
  // Inside the pass, by thread `me` of `threads` once its share is done: its busy time [s],
  // added to what it recorded since prepare (the busy times of many passes may be summed
  // before one update).
  void record(int threads, int me, double seconds) {
    if (threads <= 1) return;
    if (static_cast<int>(busy_.size()) != threads) return;  // a team size not prepared for
    busy_[me].seconds = std::max(busy_[me].seconds, 0.0) + seconds;
  }
  // Before a pass (or the first of the passes summed) with `threads` threads (one thread,
  // outside the region): the busy times are reset, and the boundaries too if the team size
  // changed. A pass on one thread leaves the boundaries as they are (none of the threads
  // reports).
  void prepare(int threads) {
    if (threads > 1 && static_cast<int>(busy_.size()) != threads) {
      busy_.assign(threads, {});
      cut_.clear();
      for (int t = 1; t < threads; ++t) cut_.push_back(static_cast<double>(t) / threads);
    }
    for (Busy& b : busy_) b.seconds = -1.0;
  }
  // After the pass, or the passes summed (one thread): each boundary moves by a part of the
  // difference of its two threads' busy times, in proportion to their blocks, within [0, 1]
  // and in order. Passes whose threads did not all report leave the boundaries as they are.
  void update() {
    const int threads = static_cast<int>(busy_.size());
    if (threads <= 1) return;
    for (const Busy& b : busy_)
      if (b.seconds < 0.0) return;
    for (int t = 0; t + 1 < threads; ++t) {
      const double lo = t == 0 ? 0.0 : cut_[t - 1];
      const double hi = t + 2 == threads ? 1.0 : cut_[t + 1];
      const double a = busy_[t].seconds, b = busy_[t + 1].seconds;
      if (a + b <= 0.0) continue;
      // The busier side gives away a share of its range: gain of the relative difference.
      const double width = hi - lo;
      const double shift = gain_ * (b - a) / (a + b) * 0.5 * width;
      cut_[t] = std::clamp(cut_[t] + shift, lo, hi);
    }
  }
  // Whether a boundary lies a whole block or more from where the blocks are split now:
  // first[t] is the first block of thread t (first.size() = threads + 1). A new split costs
  // its pass (the engine's arrangement of its domains); a boundary that lies between two
  // blocks would otherwise swing from one to the other with the noise of the clock, each
  // swing for a gain of less than a block.
  bool moved_from(std::span<const std::size_t> first, std::size_t blocks) const {
    const int threads = static_cast<int>(first.size()) - 1;
    if (threads <= 1) return false;
    const bool learned = static_cast<int>(cut_.size()) == threads - 1;
    for (int t = 1; t < threads; ++t) {
      const double f = learned ? cut_[t - 1] : static_cast<double>(t) / threads;
      const double at = f * static_cast<double>(blocks);
      if (std::abs(at - static_cast<double>(first[t])) >= 1.0) return true;
    }
    return false;
  }
  // The boundaries as fractions of the blocks (for tests and reports).
  const std::vector<double>& cuts() const { return cut_; }

  // The part of a boundary's imbalance corrected per pass: small enough that the noise of one
  // pass's clock does not make the boundary swing, large enough to settle within about a
  // hundred passes.
  static constexpr double kGain = 0.1;

 private:
  double gain_;
  struct alignas(64) Busy {  // one cache line per thread: no false sharing
    double seconds = -1.0;
  };
  std::vector<double> cut_;  // cut_[t − 1]: first block of thread t, as a fraction
  std::vector<Busy> busy_;
};

}  // namespace granlab::engine
