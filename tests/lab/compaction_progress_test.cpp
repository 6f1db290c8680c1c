// The progress of a layer's compaction: the share of its steps, not of its distance.

#include <gtest/gtest.h>

#include <cmath>

#include "lab/compaction_progress.hpp"

using granlab::lab::compaction_fraction;

// A wall that moved 99 % of its way in 1000 steps but now creeps at 1e-7 m per step, with
// 1e-4 m left: 1000 more steps, so it is half done — not 99 % done with "0 s" left.
TEST(CompactionProgress, CreepingWallIsFarFromDone) {
  const double f = compaction_fraction(1000, 1e-4, 1e-7);
  EXPECT_DOUBLE_EQ(f, 0.5);
  // The time left the progress line prints, t_done (1 − f)/f, is the time of 1000 steps.
  const double seconds_per_step = 2e-3;
  EXPECT_NEAR(1000 * seconds_per_step * (1 - f) / f, 1000 * seconds_per_step, 1e-9);
}

TEST(CompactionProgress, SteadyWallGivesTheShareOfSteps) {
  // 300 steps at 2e-6 m/step, 1.4e-3 m left: 700 steps left, 30 % done.
  EXPECT_NEAR(compaction_fraction(300, 1.4e-3, 2e-6), 0.3, 1e-12);
}

TEST(CompactionProgress, UnknownWhileTheWallStandsAndDoneOnTheTarget) {
  EXPECT_TRUE(std::isnan(compaction_fraction(500, 1e-4, 0.0)));
  EXPECT_TRUE(std::isnan(compaction_fraction(500, 1e-4, -1e-9)));  // pushed back
  EXPECT_TRUE(std::isnan(compaction_fraction(0, 1e-4, 1e-6)));
  EXPECT_EQ(compaction_fraction(500, 0.0, 0.0), 1.0);
}
