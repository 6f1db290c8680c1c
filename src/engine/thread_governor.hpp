#pragma once
// Threads that never make a run slower. Every result of the engine has the same bits at any
// thread count, so the count can change between any two steps. The governor times short
// trials, all threads against one, and runs each stretch between trials with the faster: on
// an idle machine that is all threads, on one shared with other busy processes (where a
// thread waiting at a barrier may lose a whole scheduler slice) often one. It is told each
// step's wall time, and judges by medians, so a slow step of its own (a neighbour rebuild, a
// checkpoint) does not decide; and while it runs a stretch it watches the steps, and trials
// again at once when they have become much slower than the trial that chose the count (other
// work has come to the machine). A trial of one thread whose first steps already differ
// clearly from all threads' ends there: the trials cost little when the answer is plain.

#include <cstdint>
#include <vector>

namespace granlab::engine {

class ThreadGovernor {
 public:
  struct Settings {
    int trial_steps = 40;         // steps timed per candidate count
    int verdict_steps = 8;        // steps of the trial of one thread after which a clear
                                  // verdict ends it
    double clear_factor = 1.25;   // a median this much slower or faster than all threads' is clear
    int period_steps = 4000;      // steps of a stretch between two trials
    int watch_steps = 100;        // steps per window watched during a stretch
    double slower_factor = 1.5;   // a window this much slower (median) than the trial: trial again
    // A measurement instead of the policy above (`granlab bench --compare-threads`):
    // when > 0, no trials; the steps run in stretches of this many, alternately with all
    // threads and with one (all first), and each stretch's wall time is kept (stretches()).
    int compare_steps = 0;
  };
  // A stretch of the comparison: its thread count, its steps and their wall time [s].
  struct Stretch {
    int threads = 0;
    std::int64_t steps = 0;
    double seconds = 0.0;
  };
  // max_threads: the most threads to use (≥ 1).
  explicit ThreadGovernor(int max_threads) : ThreadGovernor(max_threads, Settings{}) {}
  ThreadGovernor(int max_threads, Settings s);

  // The thread count for the next step; then record() that step's wall time [s].
  int threads() const;
  void record(double seconds);

  int chosen() const { return chosen_; }  // 0 until the first trials are complete
  int max_threads() const { return max_; }
  std::int64_t steps_with_one() const { return steps_one_; }  // steps recorded at each count
  std::int64_t steps_with_all() const { return steps_all_; }
  int early_trials() const { return early_; }  // trials started by the watch
  // With compare_steps: the stretches so far, in order (the last one may be unfinished).
  const std::vector<Stretch>& stretches() const { return stretches_; }

 private:
  enum class Phase { trial_all, trial_one, run };
  void start(Phase p);
  void choose(double median_one);  // the count of the stretch, from the trial of one thread
  int max_;
  Settings s_;
  Phase phase_ = Phase::trial_all;
  std::int64_t run_left_ = 0;   // steps left in the stretch
  std::vector<double> times_;   // the current trial's or watch window's step times [s]
  double median_all_ = 0.0, median_one_ = 0.0;  // per step, of the last trials [s]
  int chosen_ = 0;
  std::int64_t steps_one_ = 0, steps_all_ = 0;
  int early_ = 0;
  std::vector<Stretch> stretches_;
  bool compare_one_ = false;  // with compare_steps: this stretch runs with one thread
};

}  // namespace granlab::engine
