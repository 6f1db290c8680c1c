// The thread-count governor (engine/thread_governor.hpp): trials of all threads and of one,
// then a stretch with the faster; and the engine's results with it on, bit for bit.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>

#include "assembly.hpp"
#include "core/parallel.hpp"
#include "engine/thread_governor.hpp"

namespace granlab::engine {
namespace {

// Runs `steps` through the governor with a fake clock: the wall time of a step with one
// thread and with all of them [s]. Returns the steps run with each count.
std::pair<std::int64_t, std::int64_t> drive(ThreadGovernor& g, std::int64_t steps, double t_one,
                                            double t_all) {
  std::int64_t one = 0, all = 0;
  for (std::int64_t s = 0; s < steps; ++s) {
    const int t = g.threads();
    (t == 1 ? one : all) += 1;
    g.record(t == 1 ? t_one : t_all);
  }
  return {one, all};
}

TEST(ThreadGovernor, RunsTheStretchWithTheFasterCount) {
  // Trials of 40 steps, stretches of 4000; a trial of one thread whose first 8 steps are
  // clearly (1.25×) slower or faster than all threads' ends there.
  ThreadGovernor idle(2);
  const auto [one, all] = drive(idle, 4048, 1.0, 0.55);  // two threads faster: idle machine
  EXPECT_EQ(idle.chosen(), 2);
  EXPECT_EQ(one, 8);  // only the trial of one thread, cut short
  EXPECT_EQ(all, 4040);
  EXPECT_EQ(idle.steps_with_one(), 8);
  EXPECT_EQ(idle.steps_with_all(), 4040);

  ThreadGovernor loaded(2);
  const auto [one2, all2] = drive(loaded, 4048, 1.0, 3.0);  // shared machine: one is faster
  EXPECT_EQ(loaded.chosen(), 1);
  EXPECT_EQ(all2, 40);  // only the trial of two
  EXPECT_EQ(one2, 4008);
  EXPECT_EQ(loaded.early_trials(), 0);
}

TEST(ThreadGovernor, ACloseTrialRunsItsWholeLength) {
  // Two threads only 1.1× faster: not clear after 8 steps, so all 40 are timed.
  ThreadGovernor g(2);
  const auto [one, all] = drive(g, 4080, 1.0, 0.91);
  EXPECT_EQ(g.chosen(), 2);
  EXPECT_EQ(one, 40);
  EXPECT_EQ(all, 4040);
  // Nor does one slow step among the first decide: 8 steps of which one is a rebuild's.
  ThreadGovernor h(2);
  drive(h, 40, 1.0, 0.6);
  for (int s = 0; s < 8; ++s) {
    ASSERT_EQ(h.threads(), 1);
    h.record(s == 2 ? 30.0 : 0.65);  // one thread as fast as two, but for one step
  }
  EXPECT_EQ(h.threads(), 1) << "a trial that is not clear goes on";
  EXPECT_EQ(h.chosen(), 0);
}

TEST(ThreadGovernor, TrialsAgainAfterEachPeriodAndFollowsAChange) {
  ThreadGovernor g(2);
  drive(g, 4080, 1.0, 3.0);
  EXPECT_EQ(g.chosen(), 1);
  drive(g, 4080, 1.0, 0.5);  // the other load has gone: found at the next trial
  EXPECT_EQ(g.chosen(), 2);
  EXPECT_EQ(g.early_trials(), 0);
}

TEST(ThreadGovernor, ASlowStepInATrialDoesNotDecide) {
  // A neighbour rebuild (here 30 steps' worth) in the trial of all threads: the median of the
  // trial's steps is that of the ordinary ones, and all threads stay the faster.
  ThreadGovernor g(2);
  for (int s = 0; s < 40; ++s) {
    ASSERT_EQ(g.threads(), 2);
    g.record(s == 7 ? 30.0 : 0.6);
  }
  drive(g, 40, 1.0, 0.6);
  EXPECT_EQ(g.chosen(), 2);
}

TEST(ThreadGovernor, TrialsAtOnceWhenTheStretchSlowsDown) {
  ThreadGovernor g(2);
  drive(g, 80, 1.0, 0.5);
  ASSERT_EQ(g.chosen(), 2);
  // Another process takes a core: all threads now take 3 s a step. Within a watch window
  // (100 steps) the governor trials again, and runs the rest of the stretch with one thread.
  const auto [one, all] = drive(g, 1000, 1.0, 3.0);
  EXPECT_EQ(g.chosen(), 1);
  EXPECT_EQ(g.early_trials(), 1);
  EXPECT_LE(all, 100 + 40);
  EXPECT_GE(one, 1000 - 140);
  // Steps slower by less than the factor (1.5) are no reason to trial again.
  ThreadGovernor h(2);
  drive(h, 80, 1.0, 0.5);
  drive(h, 1000, 1.0, 0.7);
  EXPECT_EQ(h.early_trials(), 0);
  EXPECT_EQ(h.chosen(), 2);
}

TEST(ThreadGovernor, OneThreadAtMostIsNeverSplit) {
  ThreadGovernor g(1);
  EXPECT_EQ(g.threads(), 1);
  drive(g, 12345, 1.0, 0.1);
  EXPECT_EQ(g.threads(), 1);
  EXPECT_EQ(g.steps_with_one(), 12345);
}

TEST(ThreadGovernor, AComparisonAlternatesStretchesAndKeepsTheirTimes) {
  // compare_steps (bench --compare-threads): no trials, no choice; stretches of 5
  // steps, all threads first, whatever the times say.
  ThreadGovernor::Settings s;
  s.compare_steps = 5;
  ThreadGovernor g(2, s);
  const auto [one, all] = drive(g, 23, 1.0, 3.0);  // one thread faster: no matter
  EXPECT_EQ(one, 10);
  EXPECT_EQ(all, 13);
  EXPECT_EQ(g.chosen(), 0);
  const auto& st = g.stretches();
  ASSERT_EQ(st.size(), 5u);
  for (std::size_t k = 0; k < st.size(); ++k) {
    EXPECT_EQ(st[k].threads, k % 2 == 0 ? 2 : 1) << k;
    EXPECT_EQ(st[k].steps, k + 1 < st.size() ? 5 : 3) << k;
    EXPECT_DOUBLE_EQ(st[k].seconds, static_cast<double>(st[k].steps) * (k % 2 == 0 ? 3.0 : 1.0)) << k;
  }
  EXPECT_EQ(g.threads(), 2) << "the unfinished fifth stretch is one of all threads";
}

TEST(ThreadGovernor, TheEngineGivesTheSameBitsWithItOn) {
  parallel_min_items() = 0;
  // 300 steps of a lattice at up to 2 threads: without a governor (compare < 0), with the
  // governor's policy (compare = 0), or with the comparison's schedule (a switch every
  // `compare` steps).
  auto run = [](int compare) {
    omp_set_num_threads(2);
    testing::Lattice L;
    L.speed = 5e-5;
    L.spin = 0.5;
    auto [ps, box] = testing::make_lattice(L);
    Simulation sim(std::move(ps), box, testing::lab_config());
    ThreadGovernor::Settings s;
    s.compare_steps = std::max(0, compare);
    if (compare >= 0) sim.set_thread_governor(2, s);
    sim.step(300);
    if (compare > 0) {
      EXPECT_EQ(sim.thread_governor()->steps_with_one(), 147);  // 21 stretches of 7
    }
    return testing::snapshot(sim);
  };
  const auto alone = run(-1);
  EXPECT_TRUE(testing::identical(alone, run(0)));
  EXPECT_TRUE(testing::identical(alone, run(7)));
  parallel_min_items() = 4096;
}

}  // namespace
}  // namespace granlab::engine
