// The contact probe: library-level runs and the `granlab contact` command end to end.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "contact/params.hpp"
#include "probe/builtin_paths.hpp"
#include "probe/contact_probe.hpp"
#include "support/run_granlab.hpp"

using namespace granlab;
using namespace granlab::probe;
namespace fs = std::filesystem;

namespace {

using granlab::testing::CommandResult;
using granlab::testing::read_file;
using granlab::testing::run_granlab;
using granlab::testing::write_file;
fs::path scratch(const std::string& name) { return granlab::testing::scratch_dir("probe_" + name); }

const char* kCase = R"(mode = "frame"
dt = 1.0e-2
path = "path.csv"
[model]
beta = 0.3
[pair]
r_i = 1.0e-4
r_j = 1.0e-4
)";

}  // namespace

TEST(Probe, FrameModeByHand) {
  const fs::path d = scratch("frame");
  write_file(d / "case.toml", kCase);
  // two steps of normal loading (0.5 µm each), then one tangential step of 0.1 µm
  write_file(d / "path.csv",
        "du_n,du_sx,du_sy,dtheta_rx,dtheta_ry,dtheta_t\n5e-7,0,0,0,0,0\n5e-7,0,0,0,0,0\n"
        "0,1e-7,0,0,0,0\n");
  const CommandResult r = run_granlab("contact " + (d / "case.toml").string(), d);
  ASSERT_EQ(r.status, 0) << r.err;
  std::istringstream lines(r.out);
  std::string header, l1, l2, l3;
  std::getline(lines, header);
  EXPECT_EQ(header,
            "step,u_n,F_n,F_sx,F_sy,M_rx,M_ry,M_t,E_n,E_s,E_r,E_t,D_s,D_r,D_t,sliding,rolling,"
            "twisting");
  std::getline(lines, l1);
  std::getline(lines, l2);
  std::getline(lines, l3);
  double step, un, fn, fsx;
  ASSERT_EQ(std::sscanf(l2.c_str(), "%lf,%lf,%lf", &step, &un, &fn), 3);
  EXPECT_DOUBLE_EQ(un, 1e-6);
  EXPECT_NEAR(fn, 0.02, 1e-15);  // K_n u_n = 2e4 × 1e-6
  ASSERT_EQ(std::sscanf(l3.c_str(), "%lf,%lf,%lf,%lf", &step, &un, &fn, &fsx), 4);
  EXPECT_NEAR(fsx, -2e4 / 1.5 * 1e-7, 1e-15);
}

TEST(Probe, HistoryIsDiscardedWhenTheContactOpens) {
  ProbeSetup s;
  s.model.beta = 0.3;
  std::vector<FrameIncrement> path = {
      {1e-6, {}, {}, 0}, {0, {1e-7, 0, 0}, {0, 1e-3, 0}, 1e-3},  // load, shear, roll, twist
      {-2e-6, {}, {}, 0},                                         // open
      {2e-6, {}, {}, 0}};                                         // close again
  const auto rows = run_frame(s, path);
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_NE(rows[1].result.F_s.x, 0.0);
  EXPECT_NE(rows[1].result.M_t, 0.0);
  EXPECT_EQ(rows[2].result.F_n, 0.0);
  EXPECT_EQ(norm(rows[3].result.F_s), 0.0);  // a new contact starts from zero
  EXPECT_EQ(norm(rows[3].result.M_r), 0.0);
  EXPECT_EQ(rows[3].result.M_t, 0.0);
  EXPECT_NEAR(rows[3].result.F_n, 2e4 * 1e-6, 1e-15);
}

namespace {
// i above j along +z, approaching at 1e-7 m/s for 10 steps, then spinning in place about
// +y (its contact point slides along −x and it rolls) or about +z (it twists): the normal
// stays +z, so frame mode with the same increments must give the same. (Spin about y and z
// at once would also turn the stored vectors about n by ½ ω_z Δt per step, which frame
// mode, with its fixed frame, does not do.)
void compare_kinematic_with_frame(double wy, double wz) {
  ProbeSetup s;
  s.model.beta = 0.3;
  s.r_i = 1e-4;
  s.r_j = 1.2e-4;
  const double dt = s.dt;
  std::vector<KinematicStep> kin;
  std::vector<FrameIncrement> frame;
  Vec3 xi{0, 0, 2.2e-4};
  double u_n = 0.0;
  for (int k = 0; k < 40; ++k) {
    KinematicStep st;
    const bool approach = k < 10;
    st.i.v = approach ? Vec3{0, 0, -1e-7} : Vec3{};
    st.i.w = approach ? Vec3{} : Vec3{0, wy, wz};
    xi += st.i.v * dt;
    st.i.x = xi;
    kin.push_back(st);
    if (approach) u_n += 1e-9;
    const double arm = s.r_i - 0.5 * u_n;
    frame.push_back(approach ? FrameIncrement{1e-9, {}, {}, 0.0}
                             : FrameIncrement{0.0, {-arm * wy * dt, 0, 0}, {0, wy * dt, 0},
                                              wz * dt});
  }
  const auto a = run_kinematic(s, kin);
  const auto b = run_frame(s, frame);
  // Positions near 2.2e-4 m carry a round-off of ~1e-20 m per step: agreement to ~1e-9 of
  // each quantity's scale.
  for (int k = 0; k < 40; ++k) {
    EXPECT_NEAR(a[k].u_n, b[k].u_n, 1e-17);
    EXPECT_NEAR(a[k].result.F_n, b[k].result.F_n, 1e-13);
    EXPECT_NEAR(a[k].result.F_s.x, b[k].result.F_s.x, 1e-13);
    EXPECT_NEAR(a[k].result.M_r.y, b[k].result.M_r.y, 1e-18);
    EXPECT_NEAR(a[k].result.M_t, b[k].result.M_t, 1e-18);
    // total torque on i: lever arm of F_s plus the moments
    EXPECT_NEAR(a[k].result.torque_i.y, b[k].result.torque_i.y, 1e-17);
  }
  if (wy > 0) {
    EXPECT_GT(a[39].result.F_s.x, 0.0);  // opposes the −x slip of i's contact point
    EXPECT_LT(a[39].result.M_r.y, 0.0);
  }
  if (wz > 0) {
    EXPECT_LT(a[39].result.M_t, 0.0);
  }
}
}  // namespace

TEST(Probe, KinematicModeAgreesWithFrameModeRolling) { compare_kinematic_with_frame(0.05, 0.0); }
TEST(Probe, KinematicModeAgreesWithFrameModeTwisting) { compare_kinematic_with_frame(0.0, 0.02); }

TEST(Probe, WallCaseUsesTheWallRule) {
  ProbeSetup s;
  s.wall = true;
  s.r_i = 1e-4;
  const auto rows = run_frame(s, {{1e-6, {1e-7, 0, 0}, {}, 0}});
  EXPECT_NEAR(rows[0].result.F_n, 4e4 * 1e-6, 1e-15);  // K_n = 2 (2 r_i) E
  EXPECT_EQ(rows[0].result.F_s.x, 0.0);                // frictionless wall
}

TEST(Probe, Fig7PathsReachEveryLimitBothWays) {
  ProbeSetup s;
  s.model.beta = 0.3;
  const auto paths = fig7_paths(s);
  ASSERT_EQ(paths.size(), 4u);
  for (const auto& np : paths) {
    const auto rows = run_frame(s, np.steps);
    bool pos = false, neg = false;
    for (const auto& r : rows) {
      const auto& c = r.result;
      const bool limit = np.name == "tangential" ? c.sliding
                         : np.name == "rolling"  ? c.rolling
                         : np.name == "twisting" ? c.twisting
                                                 : false;
      const double v = np.name == "tangential" ? c.F_s.x
                       : np.name == "rolling"  ? c.M_r.x
                                               : c.M_t;
      if (limit && v > 0) pos = true;
      if (limit && v < 0) neg = true;
    }
    if (np.name != "normal") {
      EXPECT_TRUE(pos && neg) << np.name;
    }
  }
}

namespace {
void expect_refused(const std::string& name, const std::string& case_text,
                    const std::string& path_text, const std::string& must_name) {
  const fs::path d = scratch(name);
  write_file(d / "case.toml", case_text);
  if (!path_text.empty()) write_file(d / "path.csv", path_text);
  const CommandResult r = run_granlab("contact " + (d / "case.toml").string(), d);
  EXPECT_NE(r.status, 0) << name;
  EXPECT_NE(r.err.find(must_name), std::string::npos) << name << ": " << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << name << ": " << r.err;
  EXPECT_TRUE(r.out.empty()) << name;
}
const char* kPath = "du_n,du_sx,du_sy,dtheta_rx,dtheta_ry,dtheta_t\n1e-6,0,0,0,0,0\n";
}  // namespace

TEST(Probe, BadCasesAreRefusedWithOneLine) {
  std::string c = kCase;
  expect_refused("unknown", c + "betta = 1\n", kPath, "unknown key 'pair.betta'");
  std::string neg = kCase;
  neg.replace(neg.find("r_i = 1.0e-4"), 12, "r_i = -1.0e-4");
  expect_refused("negradius", neg, kPath, "pair.r_i");
  std::string beta = kCase;
  beta.replace(beta.find("beta = 0.3"), 10, "beta = -0.1");
  expect_refused("beta", beta, kPath, "model.beta");
  std::string xi = kCase;
  xi.replace(xi.find("beta = 0.3"), 10, "xi = 0.0");
  expect_refused("xi", xi, kPath, "model.xi");
  expect_refused("columns", kCase,
                 "du_n,du_sx,du_sy,dtheta_rx,dtheta_ry,dtheta_t\n1e-6,0,0,0,0\n", "path.csv:2");
  expect_refused("missing", kCase, "", "path.csv: no such");
  std::string mode = kCase;
  mode.replace(mode.find("\"frame\""), 7, "\"sideways\"");
  expect_refused("mode", mode, kPath, "mode");
  std::string wall = kCase;
  wall += "wall = true\n";
  expect_refused("wall_and_rj", wall, kPath, "pair.r_j");
}

TEST(Probe, MissingCaseFileIsRefused) {
  const fs::path d = scratch("nocase");
  const CommandResult r = run_granlab("contact " + (d / "nope.toml").string(), d);
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("nope.toml: no such"), std::string::npos) << r.err;
}
