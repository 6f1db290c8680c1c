// The lab benchmark's thread comparison (runs/lab_bench.hpp, compare_threads): each
// one-thread stretch against the mean of its two all-thread neighbours, whole stretches only.
#include <gtest/gtest.h>

#include <vector>

#include "runs/lab_bench.hpp"

namespace granlab::runs {
namespace {

using Stretch = engine::ThreadGovernor::Stretch;

TEST(CompareThreads, SetsEachOneThreadStretchAgainstItsNeighbours) {
  // 5-step stretches, all (2 threads) first; the last one-thread stretch is unfinished.
  const std::vector<Stretch> s = {{2, 5, 3.0}, {1, 5, 5.0}, {2, 5, 3.5},
                                  {1, 5, 5.5}, {2, 5, 3.0}, {1, 3, 0.1}};
  const ThreadComparison c = compare_threads(s);
  EXPECT_EQ(c.threads, 2);
  ASSERT_EQ(c.pairs, 2);
  // by hand: 5 / ((3 + 3.5)/2) and 5.5 / ((3.5 + 3)/2)
  EXPECT_DOUBLE_EQ(c.gains[0], 5.0 / 3.25);
  EXPECT_DOUBLE_EQ(c.gains[1], 5.5 / 3.25);
  EXPECT_DOUBLE_EQ(c.gain_median, 0.5 * (5.0 + 5.5) / 3.25);
  EXPECT_DOUBLE_EQ(c.gain_min, 5.0 / 3.25);
  EXPECT_DOUBLE_EQ(c.gain_max, 5.5 / 3.25);
  EXPECT_DOUBLE_EQ(c.one_s_per_step, 0.5 * (1.0 + 1.1));  // the whole ones only
  EXPECT_DOUBLE_EQ(c.all_s_per_step, (0.6 + 0.7 + 0.6) / 3.0);
  EXPECT_TRUE(c.tenth_medians.empty()) << "fewer than 10 gains: no tenths";
}

TEST(CompareThreads, GivesTheMedianOfEachTenthOfTheGains) {
  // 20 one-thread stretches of 2 steps, each between two all-thread ones of 1 s a step:
  // gain k is (k + 1) (k = 0..19), so tenth t holds 2t + 1 and 2t + 2, median 2t + 1.5.
  std::vector<Stretch> s = {{2, 2, 2.0}};
  for (int k = 0; k < 20; ++k) {
    s.push_back({1, 2, 2.0 * (k + 1)});
    s.push_back({2, 2, 2.0});
  }
  const ThreadComparison c = compare_threads(s);
  ASSERT_EQ(c.pairs, 20);
  ASSERT_EQ(c.tenth_medians.size(), 10u);
  for (int t = 0; t < 10; ++t) EXPECT_DOUBLE_EQ(c.tenth_medians[t], 2.0 * t + 1.5) << t;
  EXPECT_DOUBLE_EQ(c.gain_median, 10.5);
  EXPECT_DOUBLE_EQ(c.gain_min, 1.0);
  EXPECT_DOUBLE_EQ(c.gain_max, 20.0);
}

TEST(CompareThreads, NeedsAWholeNeighbourOnEachSide) {
  // The one-thread stretch has an unfinished all-thread stretch after it: no pair.
  const std::vector<Stretch> s = {{2, 4, 2.0}, {1, 4, 4.0}, {2, 1, 0.5}};
  const ThreadComparison c = compare_threads(s);
  EXPECT_EQ(c.pairs, 0);
  EXPECT_EQ(c.gain_median, 0.0);
  EXPECT_DOUBLE_EQ(c.one_s_per_step, 1.0);
  EXPECT_DOUBLE_EQ(c.all_s_per_step, 0.5);
  EXPECT_EQ(compare_threads({}).pairs, 0);
}

}  // namespace
}  // namespace granlab::runs
