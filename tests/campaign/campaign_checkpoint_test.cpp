// A campaign never deletes a run's checkpoint (docs/campaigns.md, "Resume"): an unfinished run
// whose checkpoint was made with another config than the campaign now gives it is refused,
// naming the run, and its folder is left as it is.

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "support/run_granlab.hpp"
#include "support/tiny_lab.hpp"

namespace fs = std::filesystem;
using namespace granlab::testing;

TEST(CampaignCheckpoint, ACheckpointOfAnotherConfigIsRefusedAndKept) {
  const fs::path d = scratch_dir("campaign_checkpoint");
  write_file(d / "tiny.toml", tiny_lab_config("ctc", "0.05", "snapshot_strains = []\nfigures = false\n"));
  write_file(d / "c.toml",
             "[campaign]\nname = \"ck\"\n[base]\nfile = \"tiny.toml\"\n"
             "[matrix]\n\"model.beta\" = [0.0, 0.3]\n");
  const fs::path run = d / "out" / "runs" / "beta0";
  fs::create_directories(run);
  write_file(run / "config.toml", "# the config of an earlier campaign file\n");
  write_file(run / "checkpoint.state", "hours of work");
  const auto r = run_granlab("campaign " + (d / "c.toml").string() + " --out " +
                                 (d / "out").string() + " --dry-run",
                             d);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("run beta0 stopped with a checkpoint of a different config"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(read_file(run / "checkpoint.state"), "hours of work");
}
