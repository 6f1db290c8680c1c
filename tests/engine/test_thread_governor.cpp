// The thread-count governor (engine/thread_governor.hpp): trials of all threads and of one,
// then a stretch with the faster; and the engine's results with it on, bit for bit.
#include <gtest/gtest.h>
#include <omp.h>

#include "assembly.hpp"
#include "core/parallel.hpp"
#include "engine/thread_governor.hpp"

namespace granlab::engine {
namespace {

// Runs `steps` through the governor with a fake clock: seconds per step for 1 and for all
// threads. Returns the steps run with each count.
std::pair<std::int64_t, std::int64_t> drive(ThreadGovernor& g, std::int64_t steps, double t_one,
                                            double t_all) {
  std::int64_t one = 0, all = 0;
  while (steps > 0) {
    const auto c = g.next(steps);
    EXPECT_GT(c.steps, 0);
    (c.threads == 1 ? one : all) += c.steps;
    g.done(c, static_cast<double>(c.steps) * (c.threads == 1 ? t_one : t_all));
    steps -= c.steps;
  }
  return {one, all};
}

TEST(ThreadGovernor, RunsTheStretchWithTheFasterCount) {
  ThreadGovernor idle(2, 40, 4000);
  const auto [one, all] = drive(idle, 4080, 1.0, 0.55);  // two threads faster: idle machine
  EXPECT_EQ(idle.chosen(), 2);
  EXPECT_EQ(one, 40);  // only the trial of one thread
  EXPECT_EQ(all, 4040);

  ThreadGovernor loaded(2, 40, 4000);
  const auto [one2, all2] = drive(loaded, 4080, 1.0, 3.0);  // shared machine: one is faster
  EXPECT_EQ(loaded.chosen(), 1);
  EXPECT_EQ(all2, 40);  // only the trial of two
  EXPECT_EQ(one2, 4040);
}

TEST(ThreadGovernor, TrialsAgainAfterEachPeriodAndFollowsAChange) {
  ThreadGovernor g(2, 40, 4000);
  drive(g, 4080, 1.0, 3.0);
  EXPECT_EQ(g.chosen(), 1);
  drive(g, 4080, 1.0, 0.5);  // the other load has gone
  EXPECT_EQ(g.chosen(), 2);
  // chunks never exceed what is asked
  EXPECT_EQ(g.next(7).steps, 7);
}

TEST(ThreadGovernor, OneThreadAtMostIsNeverSplit) {
  ThreadGovernor g(1);
  const auto c = g.next(12345);
  EXPECT_EQ(c.threads, 1);
  EXPECT_EQ(c.steps, 12345);
}

TEST(ThreadGovernor, TheEngineGivesTheSameBitsWithItOn) {
  parallel_min_items() = 0;
  auto run = [](bool governed) {
    omp_set_num_threads(2);
    testing::Lattice L;
    L.speed = 5e-5;
    L.spin = 0.5;
    auto [ps, box] = testing::make_lattice(L);
    Simulation sim(std::move(ps), box, testing::lab_config());
    if (governed) sim.set_thread_governor(2);
    sim.step(300);
    return testing::snapshot(sim);
  };
  EXPECT_TRUE(testing::identical(run(false), run(true)));
  parallel_min_items() = 4096;
}

}  // namespace
}  // namespace granlab::engine
