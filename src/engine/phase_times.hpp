#pragma once
// Wall-clock time spent in each phase of the time step (step.cpp), for benchmarks and
// profiles. Off by default: then a step reads no clock.

#include <algorithm>
#include <chrono>

namespace granlab::engine {

struct PhaseTimes {
  double integrate = 0.0;   // first half kick and drift [s]
  double walls = 0.0;       // wall motion and servo [s]
  double neighbours = 0.0;  // displacement check and Verlet rebuilds [s]
  double contacts = 0.0;    // the contact law on every pair and wall contact [s]
  double forces = 0.0;      // per-particle gather, damping, second half kick (and FIRE) [s]
  double book_keeping = 0.0;  // boundary work, wall response stiffness, the ledger's dissipation [s]
  double total() const { return integrate + walls + neighbours + contacts + forces + book_keeping; }
};

// Adds the time since the last lap to one field of a PhaseTimes; does nothing without one.
class PhaseClock {
 public:
  explicit PhaseClock(PhaseTimes* t) : t_(t) {
    if (t_) last_ = std::chrono::steady_clock::now();
  }
  void lap(double PhaseTimes::*field) {
    if (!t_) return;
    const auto now = std::chrono::steady_clock::now();
    t_->*field += std::chrono::duration<double>(now - last_).count();
    last_ = now;
  }
  // The time since the last lap split in two: `first_seconds` of it (at most all of it) to
  // one field, the rest to another — for a parallel region that holds two phases, split as
  // its first thread spent it.
  void lap_split(double PhaseTimes::*first, double first_seconds, double PhaseTimes::*second) {
    if (!t_) return;
    const auto now = std::chrono::steady_clock::now();
    const double all = std::chrono::duration<double>(now - last_).count();
    const double a = std::min(first_seconds, all);
    t_->*first += a;
    t_->*second += all - a;
    last_ = now;
  }

 private:
  PhaseTimes* t_;
  std::chrono::steady_clock::time_point last_;
};

}  // namespace granlab::engine
