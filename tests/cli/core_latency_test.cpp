// The cross-core transfer probe of `granlab bench` (cli/core_latency.hpp): a time only when two
// threads really ran, and one a line transfer can take (neither zero nor absurd).

#include <gtest/gtest.h>
#include <omp.h>

#include "cli/core_latency.hpp"

namespace {

TEST(CoreLatency, NeedsTwoThreads) {
  const int before = omp_get_max_threads();
  omp_set_num_threads(1);
  EXPECT_FALSE(granlab::cli::cross_thread_transfer_ns().has_value());
  omp_set_num_threads(before);
}

TEST(CoreLatency, RefusesNoRoundTrips) {
  EXPECT_FALSE(granlab::cli::cross_thread_transfer_ns(0).has_value());
}

TEST(CoreLatency, MeasuresAPlausibleTransferWithTwoThreads) {
  const int before = omp_get_max_threads();
  omp_set_num_threads(2);
  const auto ns = granlab::cli::cross_thread_transfer_ns(2000);
  omp_set_num_threads(before);
  // With two processors the second thread answers (the 0.5 s limit is for a machine too busy
  // to run it at all); the time must be a real transfer time: more than a cycle, less than the
  // limit spread over the round trips.
  if (omp_get_num_procs() < 2) GTEST_SKIP() << "one processor: no second core to measure";
  ASSERT_TRUE(ns.has_value());
  EXPECT_GT(*ns, 0.2);
  EXPECT_LT(*ns, 0.5e9 / 2000.0);
}

}  // namespace
