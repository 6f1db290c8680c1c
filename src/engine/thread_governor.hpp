#pragma once
// Threads that never make a run slower. Every result of the engine has the same bits at any
// thread count, so the count can change between any two steps. The governor times short
// trials, one thread against all of them, and runs each stretch between trials with the
// faster: on an idle machine that is all threads, on one shared with other busy processes
// (where a thread waiting at a barrier may wait a whole scheduler slice) often one.

#include <cstdint>

namespace granlab::engine {

class ThreadGovernor {
 public:
  // max_threads: the most threads to use (≥ 1); trial_steps: steps timed per candidate;
  // period_steps: steps between the ends of two trials.
  ThreadGovernor(int max_threads, std::int64_t trial_steps = 40, std::int64_t period_steps = 4000)
      : max_(max_threads < 1 ? 1 : max_threads), trial_(trial_steps), period_(period_steps) {}

  // The thread count for the next chunk of steps, and how many steps that chunk may have
  // (at most `wanted`). Call done() after running it.
  struct Chunk {
    int threads = 1;
    std::int64_t steps = 0;
  };
  Chunk next(std::int64_t wanted) const;
  void done(const Chunk& c, double seconds);

  int chosen() const { return chosen_; }
  int max_threads() const { return max_; }

 private:
  enum class Phase { trial_one, trial_all, run };
  int max_;
  std::int64_t trial_, period_;
  Phase phase_ = Phase::trial_all;
  std::int64_t left_ = 0;       // steps left in the current phase (0: phase not started)
  double time_ = 0.0;           // seconds of the current trial so far
  double per_step_one_ = 0.0, per_step_all_ = 0.0;
  int chosen_ = 0;              // 0 until the first trials have been timed
};

}  // namespace granlab::engine
