// report.md's run table: the target and the reached void ratio before shearing side by side,
// the off-target marker only beyond 0.01.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "analysis/report.hpp"
#include "analysis/run_folder.hpp"

using namespace granlab::analysis;

namespace {

// A sheared run (two shear rows) at target 0.65 that reached e0 before shearing.
RunInfo sheared_run(const std::string& name, double e0) {
  RunInfo r;
  r.name = name;
  r.test = "ctc";
  r.sample = "dense";
  r.e_ini_target = 0.65;
  r.e_before_shear = e0;
  r.beta = 0.3;
  r.zeta_c = 2.1;
  r.sigma3_Pa = 100e3;
  r.shear.columns = {"eps_1", "phi_m_deg"};
  r.shear.rows = {{"0", "0"}, {"0.01", "30"}};
  return r;
}

// The table row of the run `name`.
std::string row_of(const std::string& md, const std::string& name) {
  const auto at = md.find("| " + name + " |");
  if (at == std::string::npos) return "";
  return md.substr(at, md.find('\n', at) - at);
}

}  // namespace

TEST(ReportRunTable, TargetAndReachedVoidRatioSideBySide) {
  const std::vector<RunInfo> runs{sheared_run("near", 0.655), sheared_run("loose_off", 0.672),
                                  sheared_run("dense_off", 0.635),
                                  sheared_run("unknown", std::nan(""))};
  const std::string md = friction_table(runs);
  EXPECT_NE(md.find("| e target | e before shear |"), std::string::npos) << md;
  // within 0.01: both values, no marker
  const std::string near = row_of(md, "near");
  EXPECT_NE(near.find("| 0.65 | 0.6550 |"), std::string::npos) << near;
  EXPECT_EQ(near.find(kOffTargetMarker), std::string::npos) << near;
  // beyond 0.01 (either side): the marker and the signed difference
  const std::string off = row_of(md, "loose_off");
  EXPECT_NE(off.find(std::string("| 0.65 | 0.6720 ") + kOffTargetMarker + " (+0.0220) |"),
            std::string::npos)
      << off;
  const std::string below = row_of(md, "dense_off");
  EXPECT_NE(below.find(std::string("| 0.6350 ") + kOffTargetMarker + " (-0.0150) |"),
            std::string::npos)
      << below;
  // no reached value: a dash, no marker
  const std::string unknown = row_of(md, "unknown");
  EXPECT_NE(unknown.find("| 0.65 | – |"), std::string::npos) << unknown;
  EXPECT_EQ(unknown.find(kOffTargetMarker), std::string::npos) << unknown;
  // the strength columns follow
  EXPECT_NE(near.find("| 30.00 |"), std::string::npos) << near;
  EXPECT_NE(md.find(": 2 run(s)."), std::string::npos) << md;
}

TEST(ReportRunTable, RunsWithoutShearRowsAreLeftOut) {
  RunInfo prepared = sheared_run("prepared_only", 0.7);
  prepared.shear.rows.clear();
  const std::string md = friction_table({prepared});
  EXPECT_EQ(row_of(md, "prepared_only"), "");
  EXPECT_NE(md.find(": 0 run(s)."), std::string::npos) << md;
}
