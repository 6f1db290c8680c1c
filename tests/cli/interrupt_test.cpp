// SIGTERM (a scheduler's) and SIGINT (Ctrl-C) stop a run cleanly: exit status 128 + the signal,
// a message saying where it stopped, and every file written so far complete (docs/cli.md,
// "Interruption").

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "support/run_granlab.hpp"
#include "support/tiny_lab.hpp"

namespace fs = std::filesystem;

namespace {

void expect_clean_stop(const char* signal, int status) {
  const fs::path d = granlab::testing::scratch_dir(std::string("interrupt_") + signal);
  // a shear long enough to be running when the signal comes at 3 s: at a tenth of the tiny
  // test's rate, about 25 s uninterrupted (its preparation takes about 1 s)
  granlab::testing::write_file(
      d / "c.toml", granlab::testing::tiny_lab_config("ctc", "0.3", "snapshot_strains = []\nfigures = false\n",
                                                      "5e-5"));
  const auto r = granlab::testing::run_command(
      std::string("timeout --preserve-status -s ") + signal + " 3 " + GRANLAB_BINARY + " run " +
          (d / "c.toml").string() + " --out " + (d / "out").string() +
          " --quiet --no-figures --threads 1",
      d);
  EXPECT_EQ(r.status, status) << r.err;
  EXPECT_NE(r.err.find(std::string("interrupted by SIG") + signal + " at step"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("the files written so far are complete"), std::string::npos) << r.err;
  const std::string history = granlab::testing::read_file(d / "out" / "history.csv");
  ASSERT_FALSE(history.empty());
  EXPECT_EQ(history.back(), '\n') << "the last row of history.csv is whole";
  EXPECT_FALSE(fs::exists(d / "out" / "summary.json")) << "an interrupted run has no summary";
}

TEST(Interrupt, SigtermStopsARunCleanly) { expect_clean_stop("TERM", 143); }
TEST(Interrupt, SigintStopsARunCleanly) { expect_clean_stop("INT", 130); }

}  // namespace
