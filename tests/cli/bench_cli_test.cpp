// `granlab bench --compare-threads` (cli/cmd_bench.cpp): stretches alternately at all threads
// and at one, and the COMPARE line after the BENCH line.
#include <gtest/gtest.h>

#include <string>

#include "support/run_granlab.hpp"

namespace {

using granlab::testing::run_granlab;
using granlab::testing::scratch_dir;
using granlab::testing::write_file;

TEST(BenchCli, CompareThreadsPrintsTheComparisonOfItsWholeStretches) {
  const auto d = scratch_dir("bench_compare");
  // two spheres in a periodic millimetre box
  write_file(d / "p.txt", "1e-3 1e-3 1e-3\n5e-4 5e-4 5e-4 1e-4\n2e-4 2e-4 2e-4 1e-4\n");
  // 40 steps in stretches of 10: all, one, all, one. Only the first one-thread stretch has a
  // whole all-thread stretch on each side: one pair.
  const auto r = run_granlab("bench --packing " + (d / "p.txt").string() +
                                 " --steps 40 --threads 2 --compare-threads 10",
                             d);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("BENCH code=granlab N=2 steps=40 "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("COMPARE stretch_steps=10 threads=2 pairs=1 "), std::string::npos) << r.out;
  EXPECT_NE(r.err.find("(20 of the steps with 1)"), std::string::npos) << r.err;
}

}  // namespace
