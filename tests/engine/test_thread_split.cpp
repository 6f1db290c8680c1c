// The threads' shares of a pass's blocks: contiguous, covering every block once, equal at
// first, and moving towards equal busy times when blocks cost more on one thread.

#include <gtest/gtest.h>

#include <numeric>
#include <vector>

#include "engine/thread_split.hpp"

namespace granlab::engine {
namespace {

std::vector<Share> shares(const ThreadSplit& s, std::size_t blocks, int threads) {
  std::vector<Share> out;
  for (int t = 0; t < threads; ++t) out.push_back(s.share(blocks, threads, t));
  return out;
}

void expect_partition(const std::vector<Share>& sh, std::size_t blocks) {
  ASSERT_FALSE(sh.empty());
  EXPECT_EQ(sh.front().begin, 0u);
  EXPECT_EQ(sh.back().end, blocks);
  for (std::size_t t = 0; t < sh.size(); ++t) {
    EXPECT_LE(sh[t].begin, sh[t].end);
    if (t > 0) {
      EXPECT_EQ(sh[t].begin, sh[t - 1].end);
    }
  }
}

TEST(ThreadSplit, OneThreadTakesEveryBlock) {
  ThreadSplit s;
  s.prepare(1);
  const Share all = s.share(37, 1, 0);
  EXPECT_EQ(all.begin, 0u);
  EXPECT_EQ(all.end, 37u);
}

TEST(ThreadSplit, StartsWithEqualSharesOfEveryBlock) {
  ThreadSplit s;
  s.prepare(3);
  const auto sh = shares(s, 90, 3);
  expect_partition(sh, 90);
  for (const Share& x : sh) EXPECT_EQ(x.end - x.begin, 30u);
}

// A pass whose blocks cost `cost(block, thread)` seconds: each thread's busy time is the sum
// over its share.
template <class Cost>
void run_pass(ThreadSplit& s, std::size_t blocks, int threads, Cost cost) {
  s.prepare(threads);
  for (int t = 0; t < threads; ++t) {
    const Share x = s.share(blocks, threads, t);
    double busy = 0.0;
    for (std::size_t b = x.begin; b < x.end; ++b) busy += cost(b, t);
    s.record(threads, t, busy);
  }
  s.update();
}

TEST(ThreadSplit, MovesTowardsEqualBusyTimes) {
  // Thread 1 is 1.5 times slower per block: balanced, thread 0 takes 60 % of the blocks.
  ThreadSplit s;
  const std::size_t blocks = 400;
  auto cost = [](std::size_t, int t) { return t == 1 ? 1.5e-6 : 1e-6; };
  for (int pass = 0; pass < 300; ++pass) run_pass(s, blocks, 2, cost);
  const auto sh = shares(s, blocks, 2);
  expect_partition(sh, blocks);
  EXPECT_NEAR(static_cast<double>(sh[0].end), 240.0, 4.0);
  EXPECT_NEAR(s.cuts()[0], 0.6, 0.01);
}

TEST(ThreadSplit, BalancesWorkThatIsNotUniformOverTheBlocks) {
  // The last quarter of the blocks costs four times as much (the boundary region of a half
  // list); three threads of equal speed end with equal busy times, in order.
  ThreadSplit s;
  const std::size_t blocks = 800;
  auto cost = [&](std::size_t b, int) { return b >= 600 ? 4e-6 : 1e-6; };
  for (int pass = 0; pass < 600; ++pass) run_pass(s, blocks, 3, cost);
  const auto sh = shares(s, blocks, 3);
  expect_partition(sh, blocks);
  std::vector<double> busy;
  for (const Share& x : sh) {
    double t = 0.0;
    for (std::size_t b = x.begin; b < x.end; ++b) t += cost(b, 0);
    busy.push_back(t);
  }
  const double total = std::accumulate(busy.begin(), busy.end(), 0.0);
  for (double t : busy) EXPECT_NEAR(t, total / 3, 0.02 * total / 3);
}

TEST(ThreadSplit, SumsTheBusyTimesRecordedBetweenTwoUpdates) {
  // Many passes recorded before one update (the engine's domains) move the boundary as one
  // pass with the summed times would.
  ThreadSplit summed(0.5), once(0.5);
  summed.prepare(2);
  once.prepare(2);
  for (int pass = 0; pass < 10; ++pass) {
    summed.record(2, 0, 1.0);
    summed.record(2, 1, 3.0);
  }
  once.record(2, 0, 10.0);
  once.record(2, 1, 30.0);
  summed.update();
  once.update();
  EXPECT_EQ(summed.cuts(), once.cuts());
  // thread 1 three times busier: gain 0.5 of the relative difference 0.5, over half the width
  EXPECT_DOUBLE_EQ(summed.cuts()[0], 0.5 + 0.5 * 0.5 * 0.5);
}

TEST(ThreadSplit, KeepsItsBoundariesWhenAThreadDidNotReportOrOneThreadRanAndResetsForANewTeam) {
  ThreadSplit s;
  auto slow1 = [](std::size_t, int t) { return t == 1 ? 2e-6 : 1e-6; };
  for (int pass = 0; pass < 100; ++pass) run_pass(s, 100, 2, slow1);
  const double cut = s.cuts()[0];
  EXPECT_GT(cut, 0.55);
  for (int pass = 0; pass < 50; ++pass) {  // passes on one thread (the thread governor's trial)
    s.prepare(1);
    s.record(1, 0, 1.0);
    s.update();
  }
  EXPECT_EQ(s.cuts()[0], cut);
  s.prepare(2);
  s.record(2, 0, 1.0);  // thread 1 never reports
  s.update();
  EXPECT_EQ(s.cuts()[0], cut);
  s.prepare(4);  // another team size: equal shares again
  const auto sh = shares(s, 100, 4);
  expect_partition(sh, 100);
  for (const Share& x : sh) EXPECT_EQ(x.end - x.begin, 25u);
}

// A split is moved only when a boundary is a whole block or more from where it is: one that
// lies between two blocks does not swing from one to the other.
TEST(ThreadSplit, CallsASplitMovedOnlyWhenABoundaryIsAWholeBlockOff) {
  ThreadSplit s;
  s.prepare(2);  // equal shares: the boundary at 0.5 of 40 blocks, block 20
  const std::vector<std::size_t> at20{0, 20, 40}, at19{0, 19, 40}, at21{0, 21, 40};
  EXPECT_FALSE(s.moved_from(at20, 40));
  EXPECT_TRUE(s.moved_from(at19, 40));
  EXPECT_TRUE(s.moved_from(at21, 40));
  EXPECT_FALSE(s.moved_from(std::vector<std::size_t>{0, 40}, 40));  // one thread: nothing to move
  // thread 1 busier by 2 %: the boundary moves by 0.5 · 0.01 · 0.5 = 0.0025 of the blocks per
  // update, 0.1 block; after 6 updates it lies at 20.6 blocks, where rounding alone would take
  // block 20 to thread 0 and then swing back with the noise
  auto slower1 = [](std::size_t, int t) { return t == 1 ? 1.02e-6 : 1e-6; };
  ThreadSplit g(0.5);
  for (int pass = 0; pass < 6; ++pass) run_pass(g, 40, 2, slower1);
  const double at = g.cuts()[0] * 40.0;
  EXPECT_GT(at, 20.5);
  EXPECT_LT(at, 20.7);
  EXPECT_FALSE(g.moved_from(at20, 40));
  EXPECT_EQ(g.share(40, 2, 0).end, 21u);  // (what rounding gives)
  EXPECT_TRUE(g.moved_from(at19, 40));
}

}  // namespace
}  // namespace granlab::engine
