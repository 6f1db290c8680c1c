#include "engine/thread_governor.hpp"

#include <algorithm>

namespace granlab::engine {

namespace {
double median(std::vector<double> t) {
  const std::size_t h = t.size() / 2;
  std::nth_element(t.begin(), t.begin() + static_cast<std::ptrdiff_t>(h), t.end());
  return t[h];
}
}  // namespace

ThreadGovernor::ThreadGovernor(int max_threads, Settings s)
    : max_(max_threads < 1 ? 1 : max_threads), s_(s) {
  s_.trial_steps = std::max(1, s_.trial_steps);
  s_.verdict_steps = std::clamp(s_.verdict_steps, 1, s_.trial_steps);
  s_.watch_steps = std::max(1, s_.watch_steps);
  times_.reserve(static_cast<std::size_t>(std::max(s_.trial_steps, s_.watch_steps)));
}

int ThreadGovernor::threads() const {
  if (max_ == 1) return 1;
  if (s_.compare_steps > 0) return compare_one_ ? 1 : max_;
  switch (phase_) {
    case Phase::trial_all: return max_;
    case Phase::trial_one: return 1;
    case Phase::run: return chosen_;
  }
  return max_;
}

void ThreadGovernor::start(Phase p) {
  phase_ = p;
  times_.clear();
  if (p == Phase::run) run_left_ = s_.period_steps;
}

void ThreadGovernor::choose(const double median_one) {
  median_one_ = median_one;
  chosen_ = median_one_ <= median_all_ ? 1 : max_;
  start(Phase::run);
}

void ThreadGovernor::record(double seconds) {
  (threads() == 1 ? steps_one_ : steps_all_) += 1;
  if (max_ == 1) return;
  if (s_.compare_steps > 0) {  // the comparison: the step's time to its stretch
    if (stretches_.empty() || stretches_.back().steps == s_.compare_steps)
      stretches_.push_back({threads(), 0, 0.0});
    Stretch& now = stretches_.back();
    ++now.steps;
    now.seconds += seconds;
    if (now.steps == s_.compare_steps) compare_one_ = !compare_one_;
    return;
  }
  times_.push_back(seconds);
  switch (phase_) {
    case Phase::trial_all:
      if (static_cast<int>(times_.size()) < s_.trial_steps) return;
      median_all_ = median(times_);
      start(Phase::trial_one);
      return;
    case Phase::trial_one: {
      const int n = static_cast<int>(times_.size());
      if (n < s_.verdict_steps) return;
      const double m = median(times_);
      const bool clear = m > s_.clear_factor * median_all_ || s_.clear_factor * m < median_all_;
      if (clear || n >= s_.trial_steps) choose(m);
      return;
    }
    case Phase::run: {
      --run_left_;
      if (static_cast<int>(times_.size()) >= s_.watch_steps) {
        const double chosen_median = chosen_ == 1 ? median_one_ : median_all_;
        const bool slowed = median(times_) > s_.slower_factor * chosen_median;
        times_.clear();
        if (slowed) {
          ++early_;
          start(Phase::trial_all);
          return;
        }
      }
      if (run_left_ <= 0) start(Phase::trial_all);
      return;
    }
  }
}

}  // namespace granlab::engine
