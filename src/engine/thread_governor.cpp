#include "engine/thread_governor.hpp"

#include <algorithm>

namespace granlab::engine {

ThreadGovernor::Chunk ThreadGovernor::next(std::int64_t wanted) const {
  Chunk c;
  if (max_ == 1) return Chunk{1, wanted};
  const std::int64_t left = left_ > 0 ? left_ : (phase_ == Phase::run ? period_ : trial_);
  c.steps = std::min(wanted, left);
  c.threads = phase_ == Phase::trial_one ? 1 : phase_ == Phase::trial_all ? max_ : chosen_;
  return c;
}

void ThreadGovernor::done(const Chunk& c, double seconds) {
  if (max_ == 1) return;
  if (left_ == 0) left_ = phase_ == Phase::run ? period_ : trial_;
  left_ -= c.steps;
  time_ += seconds;
  if (left_ > 0) return;
  // the phase is complete
  if (phase_ == Phase::trial_all) {
    per_step_all_ = time_ / static_cast<double>(trial_);
    phase_ = Phase::trial_one;
  } else if (phase_ == Phase::trial_one) {
    per_step_one_ = time_ / static_cast<double>(trial_);
    chosen_ = per_step_one_ <= per_step_all_ ? 1 : max_;
    phase_ = Phase::run;
  } else {
    phase_ = Phase::trial_all;
  }
  time_ = 0.0;
}

}  // namespace granlab::engine
