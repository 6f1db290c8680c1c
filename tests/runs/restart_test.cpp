// Honest restarts (runs/saved_state.hpp): `--from STATE` with a config that disagrees with the
// state is either refused, naming the key and both values, before anything is written, or
// applied and then visible in the physics and the summary. The stage comes from the state file
// itself, so a renamed file cannot mislabel it.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "core/error.hpp"
#include "io/run_summary.hpp"
#include "lab/lab_config.hpp"
#include "runs/lab_run.hpp"
#include "runs/saved_state.hpp"
#include "support/run_granlab.hpp"
#include "support/tiny_lab.hpp"

using namespace granlab;
using namespace granlab::lab;
using namespace granlab::runs;
namespace fs = std::filesystem;

namespace {

// The tiny lab (shear to 0.4 %), with the first occurrence of `edit_from` replaced by `edit_to`.
std::string tiny(const std::string& edit_from = "", const std::string& edit_to = "") {
  std::string t = granlab::testing::tiny_lab_config(
      "ctc", "0.004", "snapshot_strains = []\nhistory_strain_interval = 0.001\nfigures = false\n");
  if (!edit_from.empty()) t.replace(t.find(edit_from), edit_from.size(), edit_to);
  return t;
}

void run_to(const std::string& config_text, const fs::path& out, const std::string& from,
            const std::string& stop_after = "") {
  RunOptions o;
  o.out_dir = out.string();
  o.from_state = from;
  o.progress = false;
  o.stop_after = stop_after;
  run_lab(read_lab_config_text(config_text, "tiny.toml"), o);
}

std::string refusal(const std::string& config_text, const fs::path& out, const std::string& from) {
  try {
    run_to(config_text, out, from);
  } catch (const Error& e) {
    EXPECT_FALSE(fs::exists(out / "history.csv")) << "nothing is written before the check";
    return e.what();
  }
  ADD_FAILURE() << "the restart was not refused";
  return "";
}

std::string read(const fs::path& p) { return granlab::testing::read_file(p); }

// One tiny preparation (β = 0.3 by default) to isotropic, shared by the checks below.
class RestartFrom : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    // one per process: ctest runs each test of the suite in its own process, in parallel
    dir_ = granlab::testing::scratch_dir("restart_base_" + std::to_string(::getpid()));
    run_to(tiny(), dir_, "", "isotropic");
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }
  static fs::path dir_;
};
fs::path RestartFrom::dir_;

TEST_F(RestartFrom, TheStageIsReadFromTheStateItself) {
  EXPECT_EQ(saved_state_stage((dir_ / "prepared.state").string()), "prepared");
  EXPECT_EQ(saved_state_stage((dir_ / "isotropic.state").string()), "isotropic");
  EXPECT_FALSE(fs::exists(dir_ / "prepared.state.stage"));  // no side file to disagree with it
  // A prepared state renamed to look like an isotropic one is still compressed first.
  const fs::path d = granlab::testing::scratch_dir("restart_renamed");
  fs::copy_file(dir_ / "prepared.state", d / "isotropic.state");
  run_to(tiny(), d / "run", (d / "isotropic.state").string());
  const io::RunSummary s = io::read_run_summary((d / "run" / "summary.json").string());
  bool compressed = false;
  for (const auto& st : s.stages) compressed = compressed || st.name == "isotropic";
  EXPECT_TRUE(compressed) << "the renamed prepared state was sheared without isotropic compression";
}

TEST_F(RestartFrom, ADifferentSigma3IsRefusedByName) {
  const std::string m = refusal(tiny("[isotropic]\n", "[isotropic]\nsigma3 = 200e3\n"),
                                granlab::testing::scratch_dir("restart_sigma3"),
                                (dir_ / "isotropic.state").string());
  EXPECT_NE(m.find("isotropic.sigma3 = 1e+05"), std::string::npos) << m;
  EXPECT_NE(m.find("isotropic.sigma3 = 2e+05"), std::string::npos) << m;
}

TEST_F(RestartFrom, ADifferentNumberOfSpheresIsRefusedByName) {
  for (const char* state : {"prepared.state", "isotropic.state"}) {
    const std::string m = refusal(tiny("n_particles = 300", "n_particles = 200"),
                                  granlab::testing::scratch_dir("restart_n"), (dir_ / state).string());
    EXPECT_NE(m.find("assembly.n_particles = 300"), std::string::npos) << m;
    EXPECT_NE(m.find("assembly.n_particles = 200"), std::string::npos) << m;
  }
}

TEST_F(RestartFrom, ADifferentPreparationIsRefusedByName) {
  const std::string m = refusal(tiny("seed = 3", "seed = 4"),
                                granlab::testing::scratch_dir("restart_seed"),
                                (dir_ / "prepared.state").string());
  EXPECT_NE(m.find("seed = 3"), std::string::npos) << m;
  EXPECT_NE(m.find("seed = 4"), std::string::npos) << m;
}

TEST_F(RestartFrom, ADifferentModelIsAppliedToEveryContactAndSaidSo) {
  // From the β = 0.3, μ = 0.5 isotropic state with β = 0, μ = 0 in the config: the config's law
  // acts in the shear (no rolling or twisting resistance, no friction), and the summary says
  // where each part came from.
  const fs::path d = granlab::testing::scratch_dir("restart_model");
  run_to(tiny("[shear]\n", "[model]\nbeta = 0.0\nmu = 0.0\n[shear]\n"), d,
         (dir_ / "isotropic.state").string());
  const io::RunSummary s = io::read_run_summary((d / "summary.json").string());
  std::string restored, alternation;
  for (const auto& st : s.stages) {
    if (st.name == "restored") restored = st.detail;
    if (st.name == "alternation") alternation = st.detail;
  }
  EXPECT_NE(restored.find("model.beta: 0.3 -> 0"), std::string::npos) << restored;
  EXPECT_NE(restored.find("model.mu: 0.5 -> 0"), std::string::npos) << restored;
  EXPECT_NE(alternation.find("beta = 0, mu = 0"), std::string::npos) << alternation;
  // the physics of the shear is the config's: no stored rolling, twisting or tangential energy
  // and no plastic dissipation of any kind (frictionless, β = 0)
  const std::string h = read(d / "history.csv");
  std::istringstream in(h);
  std::string header, line, last;
  std::getline(in, header);
  while (std::getline(in, line)) last = line;
  auto column = [&](const std::string& name) {
    std::istringstream hs(header), ls(last);
    std::string hn, v;
    while (std::getline(hs, hn, ',')) {
      std::getline(ls, v, ',');
      if (hn == name) return std::stod(v);
    }
    ADD_FAILURE() << "no column " << name;
    return -1.0;
  };
  for (const char* c : {"E_s", "E_r", "E_t", "D_s", "D_r", "D_t"}) EXPECT_EQ(column(c), 0.0) << c;
  EXPECT_GT(column("E_n"), 0.0);
  // and the summary reports the model that acted
  EXPECT_NE(read(d / "summary.json").find("\"beta\": 0.0"), std::string::npos);
}

TEST_F(RestartFrom, TheSameConfigRestartsWithNothingApplied) {
  const runs::Restart r = check_restart((dir_ / "isotropic.state").string(),
                                   read_lab_config_text(tiny(), "tiny.toml"));
  EXPECT_EQ(r.stage, "isotropic");
  EXPECT_TRUE(r.applied.empty());
}

TEST_F(RestartFrom, AForcedRerunClearsTheOldRunsOutputsButNotItsStartingState) {
  // A folder holding an old run's outputs, rerun with --force from the isotropic state inside
  // it: the old summary, warnings and snapshots are gone before the new run writes, the state
  // it starts from stays.
  const fs::path d = granlab::testing::scratch_dir("restart_force");
  fs::copy_file(dir_ / "isotropic.state", d / "isotropic.state");
  fs::create_directories(d / "snapshots");
  granlab::testing::write_file(d / "snapshots" / "particles_007.vtu", "old");
  granlab::testing::write_file(d / "summary.json", "{\"title\": \"old\"}");
  granlab::testing::write_file(d / "warnings.txt", "old warning\n");
  granlab::testing::write_file(d / "history.csv", "old\n");
  RunOptions o;
  o.out_dir = d.string();
  o.from_state = (d / "isotropic.state").string();
  o.force = true;
  o.progress = false;
  o.stop_after = "";
  run_lab(read_lab_config_text(tiny(), "tiny.toml"), o);
  EXPECT_FALSE(fs::exists(d / "snapshots" / "particles_007.vtu"));
  EXPECT_TRUE(fs::exists(d / "isotropic.state"));
  EXPECT_EQ(read(d / "summary.json").find("\"old\""), std::string::npos);
  EXPECT_EQ(read(d / "history.csv").rfind("old\n", 0), std::string::npos);
}

TEST(RestartState, AnEngineCheckpointWithoutALabLabelIsNoLabState) {
  const fs::path d = granlab::testing::scratch_dir("restart_foreign");
  granlab::testing::write_file(d / "x.state", "GRNLCKPT but not really");
  try {
    saved_state_stage((d / "x.state").string());
    ADD_FAILURE() << "accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("not a saved lab state"), std::string::npos) << e.what();
  }
}

}  // namespace
