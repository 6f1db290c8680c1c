// A campaign killed while its workers run — the parent alone by SIGKILL (its workers must die
// with it: PR_SET_PDEATHSIG), the parent by SIGTERM (it stops and reaps them), or the whole
// process group by SIGKILL — leaves no worker behind, and the same command then finishes it,
// continuing each interrupted run from its checkpoint, with the results of a campaign that was
// never stopped: every run's outputs byte for byte (summary.json less its wall clock).

#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "support/run_granlab.hpp"
#include "support/run_outputs.hpp"
#include "support/tiny_lab.hpp"

namespace fs = std::filesystem;
using granlab::testing::read_file;
using granlab::testing::run_command;
using granlab::testing::write_file;

namespace {

// Two runs of a shear long enough to be killed while running: at a third of the tiny test's
// usual rate, about 4 s each on one core of the project's machines (at its usual rate they
// took 1–2 s, too close to the 1.5 s the test waits before its signal).
void write_campaign(const fs::path& dir) {
  write_file(dir / "tiny.toml",
             granlab::testing::tiny_lab_config("ctc", "0.3", "snapshot_strains = []\nfigures = false\n",
                                               "1.5e-4"));
  write_file(dir / "c.toml",
             "[campaign]\nname = \"kill\"\njobs = 2\n[base]\nfile = \"tiny.toml\"\n"
             "[matrix]\n\"model.beta\" = [0.0, 0.3]\n");
}

std::string campaign(const fs::path& dir) {
  return std::string(GRANLAB_BINARY) + " campaign " + (dir / "c.toml").string() + " --out " +
         (dir / "out").string() + " --quiet --no-figures";
}

// Whether any process still has `needle` in its command line.
bool any_process_with(const std::string& needle) {
  for (const auto& p : fs::directory_iterator("/proc")) {
    const std::string name = p.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::ifstream in(p.path() / "cmdline", std::ios::binary);
    std::string cmd((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (cmd.find(needle) != std::string::npos && std::to_string(::getpid()) != name) return true;
  }
  return false;
}

void expect_resume_equals_uninterrupted(const char* signal, const std::string& tag) {
  const fs::path ref = granlab::testing::scratch_dir("campaign_kill_ref_" + tag);
  write_campaign(ref);
  ASSERT_EQ(run_command(campaign(ref), ref).status, 0);

  const fs::path d = granlab::testing::scratch_dir("campaign_kill_" + tag);
  write_campaign(d);
  // The campaign in the background, in a session (and process group) of its own; the parent
  // alone, or its whole group, is signalled once both runs are going.
  const std::string start = "setsid " + campaign(d) + " & echo $! > " + (d / "pid").string();
  ASSERT_EQ(std::system(("(" + start + ") > /dev/null 2>&1").c_str()), 0);
  const auto t0 = std::chrono::steady_clock::now();
  while (read_file(d / "out" / "campaign.log").find("start run") == std::string::npos &&
         std::chrono::steady_clock::now() - t0 < std::chrono::seconds(60))
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  ASSERT_EQ(read_file(d / "out" / "campaign.log").find("finished run"), std::string::npos)
      << "the runs ended before the signal: make the shear longer";
  const pid_t parent = std::stoi(read_file(d / "pid"));
  const std::string how(signal);
  if (how == "GROUP")
    ASSERT_EQ(::kill(-parent, SIGKILL), 0);
  else
    ASSERT_EQ(::kill(parent, how == "KILL" ? SIGKILL : SIGTERM), 0);
  // No worker of this campaign survives its parent for long.
  const std::string folder = (d / "out").string();
  bool gone = false;
  for (int k = 0; k < 100 && !gone; ++k) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    gone = !any_process_with(folder);
  }
  EXPECT_TRUE(gone) << "a worker of " << folder << " outlived its campaign (" << signal << ")";
  EXPECT_EQ(read_file(d / "out" / "campaign.log").find("finished run"), std::string::npos)
      << "a run finished after its campaign was stopped";

  // The same command finishes it, with the uninterrupted campaign's results.
  const auto again = run_command(campaign(d), d);
  ASSERT_EQ(again.status, 0) << again.err;
  for (const char* run : {"beta0", "beta0.3"}) {
    const fs::path a = ref / "out" / "runs" / run, b = d / "out" / "runs" / run;
    ASSERT_TRUE(fs::exists(a / "summary.json")) << run;
    ASSERT_TRUE(fs::exists(b / "summary.json")) << run;
    EXPECT_EQ(granlab::testing::differing_outputs(a, b, (ref / "out").string(), (d / "out").string()),
              std::vector<std::string>{})
        << run;
  }
  const std::string log = read_file(d / "out" / "campaign.log");
  EXPECT_NE(log.find("resume run"), std::string::npos)
      << "the interrupted runs continue from their checkpoints:\n" << log;
}

}  // namespace

namespace {
TEST(CampaignKill, ParentKilledAloneLeavesNoWorkerAndResumesToTheSameResults) {
  expect_resume_equals_uninterrupted("KILL", "kill");
}

TEST(CampaignKill, ParentTerminatedReapsItsWorkersAndResumesToTheSameResults) {
  expect_resume_equals_uninterrupted("TERM", "term");
}

TEST(CampaignKill, WholeGroupKilledResumesFromTheCheckpointsToTheSameResults) {
  expect_resume_equals_uninterrupted("GROUP", "group");
}

}  // namespace
