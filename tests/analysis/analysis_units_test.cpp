// Unit tests of src/analysis on constructed inputs with known answers.
#include <gtest/gtest.h>

#include <cmath>

#include "analysis/energy_partition.hpp"
#include "analysis/fabric_rows.hpp"
#include "analysis/figure_select.hpp"
#include "analysis/particles.hpp"
#include "analysis/run_folder.hpp"
#include "analysis/run_results.hpp"
#include "analysis/trends.hpp"
#include "core/error.hpp"
#include "support/run_granlab.hpp"

using namespace granlab;
using namespace granlab::analysis;

// summary.json first, config.resolved.toml for what an older summary does not hold; a
// malformed summary is an error naming the file.
TEST(RunFolder, IdentityFromTheSummaryThenTheResolvedConfig) {
  const auto dir = granlab::testing::scratch_dir("analysis_run_folder");
  granlab::testing::write_file(
      dir / "summary.json",
      R"({"test": "psc", "beta": 0.2, "n": 300, "rolling": false, "q_cs": null,
          "stages": {"shear": {"steps": 12, "detail": "a \"b\""}}, "x": [{"k": 1}]})");
  granlab::testing::write_file(dir / "config.resolved.toml",
                               "[model]\nbeta = 0.5\nzeta_c = 1.3\n[isotropic]\nsigma3 = 5e4\n"
                               "[preparation]\nsample = \"loose\"\nvoid_ratios = [0.7, 0.66]\n");
  const RunInfo r = load_run(dir.string(), "a");
  EXPECT_EQ(r.test, "psc");
  EXPECT_DOUBLE_EQ(r.beta, 0.2);  // the summary wins
  EXPECT_DOUBLE_EQ(r.zeta_c, 1.3);
  EXPECT_FALSE(r.rolling);
  EXPECT_TRUE(r.twisting);
  EXPECT_EQ(r.sample, "loose");
  EXPECT_DOUBLE_EQ(r.sigma3_Pa, 5e4);
  EXPECT_DOUBLE_EQ(r.e_ini_target, 0.66);
  EXPECT_TRUE(std::isnan(r.summary.q_cs));
  ASSERT_EQ(r.summary.stages.size(), 1u);
  EXPECT_EQ(r.summary.stages[0].steps, 12);
  EXPECT_EQ(r.summary.stages[0].detail, "a \"b\"");
  granlab::testing::write_file(dir / "summary.json", R"({"a": 1,})");
  try {
    load_run(dir.string(), "a");
    ADD_FAILURE() << "expected granlab::Error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find((dir / "summary.json").string()), std::string::npos)
        << e.what();
  }
}

TEST(CriticalStateGroups, ExactLinesPerBetaAndTest) {
  // e = Γ − λ log10(p / 1 kPa) exactly, two β, three σ3 each; one PSC group with one σ3 only.
  std::vector<CsGroupPoint> pts;
  const double G[2] = {1.1, 1.3}, L[2] = {0.05, 0.12}, beta[2] = {0.3, 0.0};
  for (int b = 0; b < 2; ++b)
    for (double s3 : {50e3, 100e3, 200e3}) {
      const double p = 1.7 * s3;
      pts.push_back({"ctc", beta[b], s3, p, G[b] - L[b] * std::log10(p / 1000.0)});
    }
  pts.push_back({"psc", 0.2, 100e3, 1.9e5, 0.8});
  pts.push_back({"psc", 0.2, 100e3, 2.0e5, 0.79});
  const auto fits = fit_csl_groups(pts);
  ASSERT_EQ(fits.size(), 3u);
  EXPECT_EQ(fits[0].test, "ctc");
  EXPECT_DOUBLE_EQ(fits[0].beta, 0.0);  // sorted by β
  EXPECT_NEAR(fits[0].line.gamma, 1.3, 1e-12);
  EXPECT_NEAR(fits[0].line.lambda, 0.12, 1e-12);
  EXPECT_NEAR(fits[1].line.gamma, 1.1, 1e-12);
  EXPECT_NEAR(fits[1].line.lambda, 0.05, 1e-12);
  EXPECT_NEAR(fits[1].line.r_squared, 1.0, 1e-12);
  EXPECT_EQ(fits[2].test, "psc");
  EXPECT_FALSE(fits[2].fitted);  // two points but one σ3
  EXPECT_EQ(fits[2].points, 2u);
}

namespace {
FabricRow rose_row(long step, double eps, const std::string& plane, const std::string& set,
                   std::size_t bin) {
  FabricRow r;
  r.step = step;
  r.eps_1 = eps;
  r.plane = plane;
  r.set = set;
  r.contacts = 10;
  r.bins[bin] = 0.5;
  r.bins[(bin + 36) % 72] = 0.5;  // symmetric rose
  return r;
}
}  // namespace

TEST(FabricSelection, RowsOfTheInstantNearestThePeak) {
  // Three output instants; the normals point along 0°, 45°, 90° (bins 0, 9, 18) in x–z.
  std::vector<FabricRow> rows;
  const double eps[3] = {0.0, 0.02, 0.04};
  const std::size_t bin[3] = {0, 9, 18};
  for (int k = 0; k < 3; ++k) {
    rows.push_back(rose_row(100 * k, eps[k], "xz", "all", bin[k]));
    rows.push_back(rose_row(100 * k, eps[k], "xy", "all", bin[k]));
  }
  const auto at = fabric_at_strain(rows, 0.023);  // e.g. the peak of φ_m
  ASSERT_EQ(at.size(), 2u);
  EXPECT_EQ(at[0].step, 100);
  EXPECT_DOUBLE_EQ(at[0].bins[9], 0.5);
  EXPECT_DOUBLE_EQ(at[0].bins[45], 0.5);
  EXPECT_EQ(fabric_at_strain(rows, 0.01).front().step, 0);  // a tie: the earlier instant
  EXPECT_EQ(fabric_at_strain(rows, 1.0).front().step, 200);
  EXPECT_TRUE(fabric_at_strain({}, 0.0).empty());
}

TEST(EnergyPartition, KnownLedger) {
  // W = 1000 ε, D_s = 600 ε, D_r = 200 ε, D_t = 100 ε, D_damp = 50 ε; E_n = 5 + 50 ε (J/m³).
  TextTable t;
  t.source = "ledger";
  t.columns = {"eps_1", "W", "E_n", "E_s", "E_r", "E_t", "E_k", "D_s", "D_r", "D_t", "D_damp", "D_visc"};
  for (int k = 0; k <= 10; ++k) {
    const double e = 0.01 * k;
    std::vector<std::string> r;
    for (double v : {e, 1000 * e, 5 + 50 * e, 1.0, 0.0, 0.0, 0.0, 600 * e, 200 * e, 100 * e, 50 * e, 0.0})
      r.push_back(num(v));
    t.rows.push_back(r);
  }
  const auto rows = energy_partition(t);
  ASSERT_EQ(rows.size(), 11u);
  EXPECT_NEAR(rows.back().dE_n, 5.0, 1e-9);
  EXPECT_NEAR(rows.back().E_n, 10.0, 1e-9);
  EXPECT_NEAR(rows.back().dE_s, 0.0, 1e-12);
  const double wmax = rows.back().W;
  EXPECT_NEAR(energy_share(rows.back().D_s, rows.back().W, wmax), 0.6, 1e-12);
  EXPECT_NEAR(energy_share(rows[5].D_damp, rows[5].W, wmax), 0.05, 1e-12);
  const double sum = rows.back().D_s + rows.back().D_r + rows.back().D_t + rows.back().D_damp +
                     rows.back().dE_n;
  EXPECT_NEAR(sum / rows.back().W, 1.0, 1e-12);                 // the ledger balances
  EXPECT_TRUE(std::isnan(energy_share(rows[0].D_s, rows[0].W, wmax)));  // W = 0 at the start
}

TEST(Section, CutCircleRadius) {
  std::vector<Particle> p(3);
  p[0].x = {0, 1e-3, 0};
  p[0].radius_m = 1e-4;  // centred on the plane
  p[1].x = {0, 1e-3 + 0.6e-4, 0};
  p[1].radius_m = 1e-4;  // cut at 0.6 r: circle of 0.8 r
  p[1].u = {3e-6, 0, 4e-6};
  p[2].x = {0, 1.2e-3, 0};
  p[2].radius_m = 1e-4;  // misses the plane
  const auto c = vertical_section(p, 1e-3);
  ASSERT_EQ(c.size(), 2u);
  EXPECT_NEAR(c[0].r_m, 1e-4, 1e-18);
  EXPECT_NEAR(c[1].r_m, 0.8e-4, 1e-15);
  EXPECT_NEAR(c[1].displacement_m, 5e-6, 1e-18);
}

TEST(Selection, NearestValuesAndCommonZeta) {
  const auto v = nearest_values({0.1, 0.3, 0.3, 0.5}, {0.0, 0.12, 0.5});
  ASSERT_EQ(v.size(), 2u);  // 0.0 → 0.1, 0.12 → 0.1 (already taken), 0.5
  EXPECT_DOUBLE_EQ(v[0], 0.1);
  EXPECT_DOUBLE_EQ(v[1], 0.5);
  std::vector<RunInfo> runs(3);
  runs[0].zeta_c = 2.1;
  runs[1].zeta_c = 2.1;
  runs[2].zeta_c = 4.0;
  EXPECT_DOUBLE_EQ(common_zeta_c(runs), 2.1);
}

TEST(Trends, MonotoneCheck) {
  const std::vector<GroupSeries> up = {{"a", {0.0, 0.2, 0.1}, {20.0, 30.0, 25.0}},
                                       {"b", {0.0, 0.5}, {21.0, 35.0}}};
  EXPECT_EQ(monotone_check("c", "d", up, true).verdict, "yes");
  EXPECT_EQ(monotone_check("c", "d", up, false).verdict, "no");
  const std::vector<GroupSeries> mixed = {{"a", {0.0, 0.2}, {20.0, 30.0}}, {"b", {0.0, 0.5}, {21.0, 19.0}}};
  const auto m = monotone_check("c", "d", mixed, true);
  EXPECT_EQ(m.verdict, "partly");
  EXPECT_NE(m.evidence.find("not: b"), std::string::npos);
  EXPECT_EQ(monotone_check("c", "d", {{"a", {0.1}, {1.0}}}, true).verdict, "n/a");
}

// The energy trends compare local damping only with the plastic mechanisms a run has: at β = 0
// the rolling and twisting caps are zero, so D_r = D_t = 0 by construction and a damping of
// 5 % of the sliding is still "the least".
TEST(Trends, DampingLeastAmongTheMechanismsTheRunHas) {
  auto run = [](double beta, double Dr, double Dt) {
    RunInfo r;
    r.name = "r" + std::to_string(beta);
    r.test = "ctc";
    r.sample = "dense";
    r.beta = beta;
    r.zeta_c = 2.1;
    r.sigma3_Pa = 100e3;
    r.shear.columns = {"eps_1", "phi_m_deg", "q", "p", "e", "CN", "D_s", "D_r", "D_t",
                       "D_damp", "D_visc", "W"};
    const std::string dr = std::to_string(Dr), dt = std::to_string(Dt);
    r.shear.rows = {{"0", "0", "0", "1e5", "0.6", "4.5", "0", "0", "0", "0", "0", "0"},
                    {"0.3", "30", "2e5", "1.6e5", "0.7", "4.0", "100", dr, dt, "5", "1", "120"}};
    return r;
  };
  auto verdict = [](const std::vector<RunInfo>& runs, const std::string& claim) {
    for (const auto& t : trend_checks(runs))
      if (t.claim == claim) return t.verdict;
    return std::string("missing");
  };
  const std::vector<RunInfo> frictionless_shape{run(0.0, 0.0, 0.0)};
  EXPECT_EQ(verdict(frictionless_shape, "local damping dissipates the least"), "yes");
  EXPECT_EQ(verdict(frictionless_shape, "tangential sliding dissipates the most"), "yes");
  // With β > 0 the rolling and twisting terms count: damping above them is not the least.
  const std::vector<RunInfo> shaped{run(0.3, 2.0, 3.0)};
  EXPECT_EQ(verdict(shaped, "local damping dissipates the least"), "no");
  const std::vector<RunInfo> shaped_ok{run(0.3, 20.0, 8.0)};
  EXPECT_EQ(verdict(shaped_ok, "local damping dissipates the least"), "yes");
}
