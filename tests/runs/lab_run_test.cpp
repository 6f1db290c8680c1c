// The virtual laboratory end to end on a small sample: UCM targets, isotropic state, CTC and
// PSC boundary conditions, energy balance, restart from a saved state, run-folder outputs.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "io/run_summary.hpp"
#include "lab/lab_config.hpp"
#include "runs/lab_run.hpp"
#include "support/run_granlab.hpp"
#include "support/tiny_lab.hpp"

using namespace granlab;
using namespace granlab::lab;
using namespace granlab::runs;
namespace fs = std::filesystem;

namespace {

// The tiny lab test; a short CTC (or PSC) to 1 % strain with two snapshots.
LabConfig small_config(const std::string& test) {
  return read_lab_config_text(
      granlab::testing::tiny_lab_config(
          test, "0.01",
          "snapshot_strains = [0.0, 0.01]\nhistory_strain_interval = 0.001\nfigures = false\n"),
      "small.toml");
}

struct History {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::vector<std::string> lines;  // raw data lines
  std::size_t col(const std::string& name) const {
    for (std::size_t k = 0; k < header.size(); ++k)
      if (header[k] == name) return k;
    throw std::runtime_error("no column " + name);
  }
  double num(std::size_t row, const std::string& name) const {
    return std::stod(rows[row][col(name)]);
  }
  std::vector<std::size_t> stage(const std::string& s) const {
    std::vector<std::size_t> out;
    for (std::size_t k = 0; k < rows.size(); ++k)
      if (rows[k][col("stage")] == s) out.push_back(k);
    return out;
  }
};

History read_history(const fs::path& file) {
  History h;
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);
  std::stringstream hs(line);
  for (std::string c; std::getline(hs, c, ',');) h.header.push_back(c);
  while (std::getline(in, line)) {
    h.lines.push_back(line);
    std::vector<std::string> cells;
    std::stringstream ls(line);
    for (std::string c; std::getline(ls, c, ',');) cells.push_back(c);
    h.rows.push_back(cells);
  }
  return h;
}

// One preparation serves every check: ctest runs each TEST in its own process, so the checks
// of the one run are sections of one test (a per-process fixture would prepare it 7 times).
void check_run_folder(const fs::path& dir) {
  SCOPED_TRACE("run folder");
  for (const char* f : {"config.resolved.toml", "history.csv", "summary.json", "prepared.state",
                        "isotropic.state",
                        "snapshots.pvd", "snapshots/particles_000.vtu",
                        "snapshots/particles_001.vtu", "snapshots/box_000.vtu", "fabric.csv",
                        "psd.csv"})
    EXPECT_TRUE(fs::exists(dir / f)) << f;
  const std::string summary = granlab::testing::read_file(dir / "summary.json");
  for (const char* key : {"peak_phi_deg", "strain_at_peak", "residual_phi_deg", "q_cs", "p_cs",
                          "e_cs", "CN_cs", "share_D_s", "share_D_r", "share_D_t", "share_D_damp",
                          "share_D_visc", "share_elastic", "max_balance_error", "max_servo_error",
                          "inertial_number_min", "inertial_number_max", "wall_clock_s", "steps"})
    EXPECT_NE(summary.find(std::string("\"") + key + "\""), std::string::npos) << key;
  const io::RunSummary sum = io::read_run_summary((dir / "summary.json").string());
  // every stage says why it ended and by which criteria
  for (const char* stage : {"layer1", "layer2", "layer3", "vertical", "isotropic", "shear"}) {
    const auto at = std::find_if(sum.stages.begin(), sum.stages.end(),
                                 [&](const io::StageSummary& s) { return s.name == stage; });
    ASSERT_NE(at, sum.stages.end()) << stage;
    EXPECT_TRUE(at->ended.has_value()) << stage;
    EXPECT_TRUE(at->criteria.has_value()) << stage;
    EXPECT_NE(at->ended.value_or(""), "step limit") << stage;
    if (std::string(stage).rfind("layer", 0) == 0) {
      EXPECT_EQ(at->compaction_ended.value_or(""), "target") << stage;
    }
  }
  // the resolved config reads back as a config
  EXPECT_NO_THROW(read_lab_config_file((dir / "config.resolved.toml").string()));
  // the void ratio before shearing beside its target; the warning exactly when off by > 0.01
  const double e0 = sum.e_before_shear;
  const double target = sum.e_ini_target;
  EXPECT_DOUBLE_EQ(target, 0.9);  // the last layer of the tiny lab
  EXPECT_NEAR(sum.e_before_shear_deviation, e0 - target, 1e-12);
  const std::string warnings =
      fs::exists(dir / "warnings.txt") ? granlab::testing::read_file(dir / "warnings.txt") : "";
  EXPECT_EQ(warnings.find("void ratio before shearing") != std::string::npos,
            std::abs(e0 - target) > 0.01)
      << "e_before_shear = " << e0 << "\n" << warnings;
}

void check_ucm_targets(const History& h) {
  SCOPED_TRACE("UCM reaches each layer target");
  const std::vector<double> targets{1.0, 0.95, 0.9};
  for (std::size_t k = 0; k < targets.size(); ++k) {
    const auto rows = h.stage("layer" + std::to_string(k + 1));
    ASSERT_FALSE(rows.empty()) << k;
    // the last row of a layer is taken after its equilibrium, with the top wall at the target
    EXPECT_NEAR(h.num(rows.back(), "e"), targets[k], 1e-6) << "layer " << k + 1;
  }
}

void check_isotropic(const History& h) {
  SCOPED_TRACE("isotropic state holds sigma3");
  const auto rows = h.stage("isotropic");
  ASSERT_FALSE(rows.empty());
  // isotropic.stress_tolerance = 1 % on every wall (the stage's criterion)
  for (const char* s : {"sigma_1", "sigma_2", "sigma_3"})
    EXPECT_NEAR(h.num(rows.back(), s), 100e3, 1e3) << s;
  EXPECT_LT(h.num(rows.back(), "unbalanced_ratio"), 1e-2);
}

void check_ctc(const History& h) {
  SCOPED_TRACE("CTC keeps the lateral stress and closes the energy balance");
  const auto rows = h.stage("shear");
  ASSERT_GE(rows.size(), 10u);
  // the test ends at the whole step nearest to 1 % (one step is 6.6e-6 of strain here)
  EXPECT_NEAR(h.num(rows.back(), "eps_1"), 0.01, 5e-4 * 1.32e-2);
  for (std::size_t r : rows) {
    // lateral servo walls: σ2 = σ3 = 100 kPa within 5 % at this fast rate (reported each row)
    EXPECT_NEAR(h.num(r, "sigma_3"), 100e3, 5e3);
    EXPECT_NEAR(h.num(r, "sigma_2"), 100e3, 5e3);
    EXPECT_LT(h.num(r, "servo_error"), 0.05);
    EXPECT_LT(h.num(r, "balance_error"), 0.01);
  }
  // loading: the deviator grows
  EXPECT_GT(h.num(rows.back(), "q"), 50e3);
}

void check_resume(const fs::path& dir) {
  SCOPED_TRACE("resumed from the saved state gives the same shearing curve");
  const fs::path again = granlab::testing::scratch_dir("lab_resume");
  RunOptions o;
  o.out_dir = again.string();
  o.from_state = (dir / "isotropic.state").string();
  o.progress = false;
  run_lab(small_config("ctc"), o);
  const History a = read_history(dir / "history.csv");
  const History b = read_history(again / "history.csv");
  const auto ra = a.stage("shear"), rb = b.stage("shear");
  ASSERT_EQ(ra.size(), rb.size());
  for (std::size_t k = 0; k < ra.size(); ++k) EXPECT_EQ(a.lines[ra[k]], b.lines[rb[k]]) << k;
}

void check_psc(const fs::path& dir) {
  SCOPED_TRACE("PSC keeps the intermediate strain zero");
  const fs::path psc = granlab::testing::scratch_dir("lab_psc");
  RunOptions o;
  o.out_dir = psc.string();
  o.from_state = (dir / "isotropic.state").string();
  o.progress = false;
  run_lab(small_config("psc"), o);
  const History h = read_history(psc / "history.csv");
  const auto rows = h.stage("shear");
  ASSERT_GE(rows.size(), 10u);
  for (std::size_t r : rows) {
    EXPECT_EQ(h.num(r, "eps_2"), 0.0);  // y walls fixed
    EXPECT_NEAR(h.num(r, "sigma_3"), 100e3, 5e3);
  }
  // plane strain: the intermediate stress rises above σ3
  EXPECT_GT(h.num(rows.back(), "sigma_2"), 100e3);
}

void check_refuses_overwrite(const fs::path& dir) {
  SCOPED_TRACE("refuses to overwrite a run");
  RunOptions o;
  o.out_dir = dir.string();
  o.progress = false;
  try {
    run_lab(small_config("ctc"), o);
    ADD_FAILURE() << "expected a refusal";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("already holds a run"), std::string::npos);
  }
}

}  // namespace

TEST(SmallLab, PrepareShearRestartAndPlaneStrain) {
  const fs::path dir = granlab::testing::scratch_dir("lab_ctc");
  RunOptions o;
  o.out_dir = dir.string();
  o.progress = false;
  run_lab(small_config("ctc"), o);
  check_run_folder(dir);
  const History h = read_history(dir / "history.csv");
  check_ucm_targets(h);
  check_isotropic(h);
  check_ctc(h);
  check_resume(dir);
  check_psc(dir);
  check_refuses_overwrite(dir);
}

// The last history row of a stage.
std::size_t last_row(const History& h, const std::string& stage) {
  const auto rows = h.stage(stage);
  if (rows.empty()) throw std::runtime_error("no rows of stage " + stage);
  return rows.back();
}

TEST(SmallLab, FireReachesTheStateOfTheDampedDynamicsItReplaces) {
  // The tiny lab prepared twice, relaxed by FIRE (the default) and by the local damping of the
  // test, both given room to meet the criteria: after the 50 kPa stage both have the same void
  // ratio, coordination number and wall stresses within the stated tolerances. The layers end
  // on the same targets, so the packings differ only by how they relaxed. The 50 kPa stage
  // compacts these loose layers to their jamming point, and the jamming point of frictionless
  // spheres depends on the protocol by about 1 % in solid fraction (0.03 in e); measured:
  // e 0.796 (FIRE) and 0.822 (damped), CN 4.65 and 4.67, lateral stresses within 17 %.
  auto prepare = [](const std::string& relaxation) {
    std::string text = granlab::testing::tiny_lab_config("ctc", "0.01", "snapshot_strains = []\nfigures = false\n");
    text.replace(text.find("[preparation]\n"), 14, "[preparation]\nrelaxation = \"" + relaxation + "\"\n");
    // room for the damped dynamics to reach the criteria too
    text.replace(text.find("equilibrium_max_steps = 20000"), 29, "equilibrium_max_steps = 150000");
    const fs::path dir = granlab::testing::scratch_dir("lab_relax_" + relaxation);
    RunOptions o;
    o.out_dir = dir.string();
    o.progress = false;
    o.stop_after = "prepared";
    run_lab(read_lab_config_text(text, relaxation + ".toml"), o);
    return read_history(dir / "history.csv");
  };
  const History fire = prepare("fire"), damped = prepare("damping");
  const std::size_t f = last_row(fire, "vertical"), d = last_row(damped, "vertical");
  EXPECT_NEAR(fire.num(f, "e"), damped.num(d, "e"), 0.03);
  EXPECT_NEAR(fire.num(f, "CN"), damped.num(d, "CN"), 0.2);
  // the vertical stage holds 50 kPa within isotropic.stress_tolerance (1 %) either way
  EXPECT_NEAR(fire.num(f, "sigma_1"), 50e3, 500.0);
  EXPECT_NEAR(damped.num(d, "sigma_1"), 50e3, 500.0);
  // the lateral stresses of the fixed walls (K0 about 1 for frictionless spheres) within 20 %
  for (const char* s : {"sigma_2", "sigma_3"})
    EXPECT_NEAR(fire.num(f, s), damped.num(d, s), 0.2 * damped.num(d, s)) << s;
  // and FIRE gets there in fewer steps
  EXPECT_LT(std::stod(fire.rows[f][fire.col("step")]), std::stod(damped.rows[d][damped.col("step")]));
}

TEST(VoidRatioWarning, OnlyBeyondTheToleranceAndNamingBothValues) {
  // 0.672 against 0.65: off by +0.022 > 0.01
  const auto w = void_ratio_warning(0.672, 0.65);
  ASSERT_TRUE(w.has_value());
  EXPECT_NE(w->find("e = 0.6720"), std::string::npos) << *w;
  EXPECT_NE(w->find("target e_ini = 0.65"), std::string::npos) << *w;
  EXPECT_NE(w->find("+0.0220"), std::string::npos) << *w;
  EXPECT_NE(w->find("measured state"), std::string::npos) << *w;
  // below the target counts the same
  const auto below = void_ratio_warning(0.635, 0.65);
  ASSERT_TRUE(below.has_value());
  EXPECT_NE(below->find("-0.0150"), std::string::npos) << *below;
  // within 0.01: no warning
  EXPECT_FALSE(void_ratio_warning(0.655, 0.65).has_value());
  EXPECT_FALSE(void_ratio_warning(0.645, 0.65).has_value());
  EXPECT_FALSE(void_ratio_warning(0.65, 0.65).has_value());
  // an unmeasured value: nothing to compare
  EXPECT_FALSE(void_ratio_warning(std::nan(""), 0.65).has_value());
}

TEST(LabCli, BadConfigIsRefusedBeforeAnyWork) {
  const fs::path d = granlab::testing::scratch_dir("lab_cli_bad");
  granlab::testing::write_file(d / "bad.toml", "[shear]\nfinal_strain = 2.0\n");
  const auto r = granlab::testing::run_granlab(
      "run " + (d / "bad.toml").string() + " --out " + (d / "out").string(), d);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("shear.final_strain = 2"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(d / "out"));  // nothing written
}

TEST(LabCli, PrintDefaultsIsAValidConfig) {
  const fs::path d = granlab::testing::scratch_dir("lab_cli_defaults");
  const auto r = granlab::testing::run_granlab("config --print-defaults", d);
  ASSERT_EQ(r.status, 0) << r.err;
  granlab::testing::write_file(d / "defaults.toml", r.out);
  const LabConfig c = read_lab_config_file((d / "defaults.toml").string());
  EXPECT_EQ(c.resolved.to_toml(""), default_lab_config().resolved.to_toml(""));
  EXPECT_NE(r.out.find("[model]"), std::string::npos);
  EXPECT_NE(r.out.find("# [Pa]"), std::string::npos);
}
