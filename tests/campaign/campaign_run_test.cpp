// A tiny campaign through the real binary: two β sharing one prepared sample, a run that fails
// (a --from file that is no saved state) without stopping the others, campaign.csv, resume
// (finished runs skipped, a half-finished run re-run) and a changed config refused.

#include <filesystem>
#include <gtest/gtest.h>
#include <sstream>
#include <string>
#include <vector>

#include "support/run_granlab.hpp"
#include "support/tiny_lab.hpp"

namespace fs = std::filesystem;
using granlab::testing::read_file;
using granlab::testing::run_granlab;
using granlab::testing::write_file;

namespace {

// The tiny lab test at 0.5 % strain: about 10 s for preparation and 1 s per run.
const std::string tiny_test =
    "title = \"tiny campaign test\"\n" +
    granlab::testing::tiny_lab_config("ctc", "0.005",
                                      "snapshots = false\nsnapshot_strains = []\nfigures = false\n");

std::string campaign_text(double final_strain) {
  return "[campaign]\nname = \"tiny\"\njobs = 2\n"
         "[base]\nfile = \"tiny.toml\"\n[base.shear]\nfinal_strain = " + std::to_string(final_strain) + "\n"
         "[matrix]\n\"model.beta\" = [0.0, 0.3]\n"
         "[[variant]]\nname = \"bad_from\"\nfrom_state = \"not_a.state\"\n";
}

std::vector<std::vector<std::string>> read_csv(const fs::path& p) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(read_file(p));
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> row;
    std::string cell;
    bool quoted = false;
    for (char c : line) {
      if (c == '"') quoted = !quoted;
      else if (c == ',' && !quoted) { row.push_back(cell); cell.clear(); }
      else cell += c;
    }
    row.push_back(cell);
    rows.push_back(row);
  }
  return rows;
}

std::size_t column(const std::vector<std::string>& header, const std::string& name) {
  for (std::size_t k = 0; k < header.size(); ++k)
    if (header[k] == name) return k;
  ADD_FAILURE() << "no column " << name;
  return 0;
}

}  // namespace

TEST(CampaignRun, TinyCampaignSharesPreparationReportsFailureAndResumes) {
  const auto dir = granlab::testing::scratch_dir("campaign_run");
  write_file(dir / "tiny.toml", tiny_test);
  write_file(dir / "not_a.state", "this is no engine state\n");
  write_file(dir / "c.toml", campaign_text(0.005));
  const fs::path out = dir / "out";
  const std::string args = (dir / "c.toml").string() + " --out " + out.string();

  // Dry run: the plan, nothing written.
  const auto dry = run_granlab("campaign " + args + " --dry-run", dir);
  ASSERT_EQ(dry.status, 0) << dry.err;
  EXPECT_NE(dry.out.find("3 runs (0 finished, 3 to run), 1 preparations to make"), std::string::npos) << dry.out;
  EXPECT_FALSE(fs::exists(out));

  // The campaign: the failing run does not stop the others; the exit status reports it.
  const auto first = run_granlab("campaign " + args, dir);
  EXPECT_EQ(first.status, 1) << first.err;
  EXPECT_NE(first.err.find("run bad_from failed"), std::string::npos) << first.err;
  EXPECT_NE(first.err.find("2 done now, 0 finished earlier, 1 failed; 1 preparations made"),
            std::string::npos) << first.err;

  // One shared preparation, and both runs started from it.
  std::vector<fs::path> preps;
  for (const auto& e : fs::directory_iterator(out / "prepared")) preps.push_back(e.path());
  ASSERT_EQ(preps.size(), 1u);
  const fs::path state = preps[0] / "prepared.state";
  EXPECT_TRUE(fs::exists(state));
  for (const char* run : {"beta0", "beta0.3"}) {
    const fs::path r = out / "runs" / run;
    EXPECT_TRUE(fs::exists(r / "summary.json")) << run;
    EXPECT_TRUE(fs::exists(r / "config.toml")) << run;
    EXPECT_TRUE(fs::exists(r / "run.log")) << run;
    EXPECT_FALSE(fs::exists(r / "prepared.state")) << run << " did not prepare its own sample";
    EXPECT_NE(read_file(r / "config.resolved.toml").find("started from " + state.string()),
              std::string::npos) << run;
  }
  EXPECT_NE(read_file(out / "runs/beta0.3/summary.json").find("\"beta\": 0.3"), std::string::npos);
  EXPECT_TRUE(fs::exists(out / "campaign.resolved.toml"));
  EXPECT_NE(read_file(out / "campaign.log").find("FAILED run bad_from"), std::string::npos);

  // campaign.csv: a row per run with status, varied value and the summary numbers.
  auto rows = read_csv(out / "campaign.csv");
  ASSERT_EQ(rows.size(), 4u);
  const auto& h = rows[0];
  const std::size_t name = column(h, "name"), status = column(h, "status"),
                    beta = column(h, "model.beta"), peak = column(h, "peak_phi_deg"),
                    e_cs = column(h, "e_cs"), message = column(h, "message");
  EXPECT_EQ(rows[1][name], "beta0");
  EXPECT_EQ(rows[1][status], "done");
  EXPECT_EQ(rows[2][beta], "0.3");
  EXPECT_GT(std::stod(rows[2][peak]), 0.0);
  EXPECT_GT(std::stod(rows[1][e_cs]), 0.3);
  EXPECT_EQ(rows[3][name], "bad_from");
  EXPECT_EQ(rows[3][status], "failed");
  EXPECT_TRUE(rows[3][peak].empty());
  EXPECT_NE(rows[3][message].find("not a saved lab state"), std::string::npos) << rows[3][message];

  // Resume: finished runs and the preparation are reused; nothing of theirs is rewritten.
  const auto summary_time = fs::last_write_time(out / "runs/beta0/summary.json");
  const auto state_time = fs::last_write_time(state);
  const auto again = run_granlab("campaign " + args, dir);
  EXPECT_EQ(again.status, 1) << "bad_from still fails";
  EXPECT_NE(again.err.find("0 done now, 2 finished earlier, 1 failed; 0 preparations made"),
            std::string::npos) << again.err;
  EXPECT_EQ(fs::last_write_time(out / "runs/beta0/summary.json"), summary_time);
  EXPECT_EQ(fs::last_write_time(state), state_time);

  // A half-finished run folder (no summary.json) is cleared and re-run from the shared state.
  fs::remove(out / "runs/beta0.3/summary.json");
  write_file(out / "runs/beta0.3/history.csv", "torn");
  const auto redo = run_granlab("campaign " + args + " --only beta0.3", dir);
  EXPECT_EQ(redo.status, 0) << redo.err;
  EXPECT_NE(redo.err.find("1 done now, 0 finished earlier, 0 failed; 0 preparations made, 1 reused"),
            std::string::npos) << redo.err;
  EXPECT_TRUE(fs::exists(out / "runs/beta0.3/summary.json"));
  rows = read_csv(out / "campaign.csv");
  EXPECT_EQ(rows[2][status], "done");

  // A finished run whose config changed is refused, naming it, before any work.
  write_file(dir / "c.toml", campaign_text(0.004));
  const auto changed = run_granlab("campaign " + args + " --dry-run", dir);
  EXPECT_EQ(changed.status, 2);
  EXPECT_NE(changed.err.find("run beta0 finished with a different config"), std::string::npos)
      << changed.err;
}
