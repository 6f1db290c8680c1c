// The cross-core transfer probe of `granlab bench` (cli/core_latency.hpp): a time only when two
// threads really ran, and one a line transfer can take (neither zero nor absurd).

#include <gtest/gtest.h>
#include <omp.h>

#include <optional>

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
  if (omp_get_num_procs() < 2) GTEST_SKIP() << "one processor: no second core to measure";
  const int before = omp_get_max_threads();
  omp_set_num_threads(2);
  // The probe gives up (no value) when the second thread does not keep answering for 0.5 s,
  // which happens when other processes hold both cores (the tests run two at a time): a few
  // tries, each a measurement of its own.
  std::optional<double> ns;
  for (int attempt = 0; attempt < 20 && !ns; ++attempt) ns = granlab::cli::cross_thread_transfer_ns(2000);
  omp_set_num_threads(before);
  if (!ns) GTEST_SKIP() << "the second thread never kept up for 0.5 s in 20 tries: both cores busy";
  // A real transfer time: more than a cycle, less than the limit spread over the round trips.
  EXPECT_GT(*ns, 0.2);
  EXPECT_LT(*ns, 0.5e9 / 2000.0);
}

}  // namespace
