// python/run_figures.py on a synthetic history.csv written by HistoryWriter: the three PNGs
// appear, only the shear rows are read, and a missing/empty/unsuitable history exits 1.
// Skipped if /usr/bin/python3 lacks numpy or matplotlib.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "io/history_csv.hpp"
#include "io/shell_command.hpp"

namespace granlab::io {
namespace {

using granlab::testing::CommandResult;
using granlab::testing::run_command;
using granlab::testing::scratch_dir;

const std::string script = std::string(GRANLAB_SOURCE_DIR) + "/python/run_figures.py";

// The lab's history.csv columns (docs/outputs.md).
std::vector<Column> lab_columns() {
  std::vector<Column> cols = {{"step", ColumnKind::integer}, "time", {"stage", ColumnKind::text}};
  for (const char* name : {"eps_1", "eps_2", "eps_3", "eps_v", "sigma_1", "sigma_2", "sigma_3", "q",
                           "p", "stress_ratio", "phi_m_deg", "e", "CN"})
    cols.emplace_back(name);
  cols.emplace_back("n_contacts", ColumnKind::integer);
  for (const char* name : {"frac_sliding", "frac_rolling", "frac_twisting", "E_n", "E_s", "E_r",
                           "E_t", "E_k", "D_s", "D_r", "D_t", "D_damp", "D_visc", "W",
                           "balance_error", "unbalanced_ratio", "inertial_number", "servo_error"})
    cols.emplace_back(name);
  return cols;
}

// A plausible drained test: `iso` isotropic rows, then `shear` rows to 20 % axial strain.
void write_synthetic_history(const std::filesystem::path& path, int iso, int shear) {
  HistoryWriter w(path.string(), lab_columns());
  const double s3 = 100e3;  // Pa
  long step = 0;
  for (int k = 0; k < iso; ++k, step += 1000)
    w.row({step, 1e-3 * k, "isotropic", 0.0,  0.0,
           0.0,  0.0,      s3,          s3,   s3,
           0.0,  s3,       0.0,         0.0,  0.70 - 1e-3 * k,
           4.8,  9000L,    0.0,         0.0,  0.0,
           3e3,  0.0,      0.0,         0.0,  1.0,
           0.0,  0.0,      0.0,         0.0,  0.0,
           0.0,  0.0,      1e-4,        1e-4, 0.01});
  double w_j = 0.0, q_prev = 0.0, eps_prev = 0.0;
  for (int k = 0; k < shear; ++k, step += 1000) {
    const double eps1 = 0.2 * k / (shear - 1);
    const double q =
        2.0 * s3 * (1.0 - std::exp(-eps1 / 0.01)) * (1.0 + 0.3 * std::exp(-eps1 / 0.05));
    const double epsv = 0.003 * (1.0 - std::exp(-eps1 / 0.005)) - 0.1 * eps1 * eps1;
    const double s1 = s3 + q;
    w_j += 0.5 * (q + q_prev) * (eps1 - eps_prev);
    q_prev = q;
    eps_prev = eps1;
    const double e_el = 3e3 + 1e3 * (1.0 - std::exp(-eps1 / 0.01));  // J/m^3
    const double d = std::max(0.0, w_j - (e_el - 3e3));
    const double ratio = q / (s1 + s3);
    w.row({step,
           0.05 + 1e-3 * k,
           "shear",
           eps1,
           -eps1 / 2,
           -eps1 / 2,
           epsv,
           s1,
           s3,
           s3,
           q,
           (s1 + 2 * s3) / 3,
           ratio,
           std::asin(ratio) * 180.0 / std::numbers::pi,
           0.65 + 0.5 * eps1,
           4.6 - 0.5 * (1.0 - std::exp(-eps1 / 0.03)),
           9000L - k,
           0.1,
           0.05,
           0.01,
           0.6 * e_el,
           0.3 * e_el,
           0.08 * e_el,
           0.02 * e_el,
           1.0,
           0.7 * d,
           0.15 * d,
           0.03 * d,
           0.1 * d,
           0.02 * d,
           w_j,
           0.005,
           1e-4,
           1e-4,
           0.01});
  }
}

CommandResult run_figures(const std::filesystem::path& dir) {
  return run_command("/usr/bin/python3 " + script + " " + dir.string(), dir);
}

bool is_png(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  char sig[8] = {};
  in.read(sig, 8);
  return in && std::string(sig, 8) == "\x89PNG\r\n\x1a\n";
}

class RunFigures : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!granlab::testing::python_has("numpy, matplotlib"))
      GTEST_SKIP() << "/usr/bin/python3 lacks numpy or matplotlib";
  }
};

TEST_F(RunFigures, WritesTheThreeFigures) {
  const auto dir = scratch_dir("io_run_figures");
  write_synthetic_history(dir / "history.csv", 10, 200);
  const auto r = run_figures(dir);
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* name : {"fig_shear.png", "fig_energy.png", "fig_volumetric.png"}) {
    ASSERT_TRUE(std::filesystem::exists(dir / name)) << name;
    EXPECT_GT(std::filesystem::file_size(dir / name), 10000U) << name;
    EXPECT_TRUE(is_png(dir / name)) << name;
  }
}

TEST_F(RunFigures, ReadsOnlyTheShearRows) {
  const auto dir = scratch_dir("io_run_figures_rows");
  write_synthetic_history(dir / "history.csv", 7, 33);
  const auto r = run_command("cd " + std::string(GRANLAB_SOURCE_DIR) +
                                 "/python && /usr/bin/python3 -B -c 'import run_figures as f; "
                                 "h = f.load_shear_rows(\"" +
                                 (dir / "history.csv").string() +
                                 "\"); print(len(h[\"eps_1\"]), h[\"step\"][0], \"stage\" in h)'",
                             dir);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, "33 7000.0 False\n");
}

TEST_F(RunFigures, MissingHistoryExitsOneWithAMessage) {
  const auto dir = scratch_dir("io_run_figures_missing");
  const auto r = run_figures(dir);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("history.csv: no such file"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "fig_shear.png"));
}

TEST_F(RunFigures, EmptyOrUnsuitableHistoryExitsOne) {
  const auto dir = scratch_dir("io_run_figures_empty");
  granlab::testing::write_file(dir / "history.csv", "");
  auto r = run_figures(dir);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("empty file"), std::string::npos) << r.err;

  std::filesystem::remove(dir / "history.csv");
  write_synthetic_history(dir / "history.csv", 0, 0);  // header only
  r = run_figures(dir);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("no data rows"), std::string::npos) << r.err;

  std::filesystem::remove(dir / "history.csv");
  write_synthetic_history(dir / "history.csv", 5, 0);  // no shear stage yet
  r = run_figures(dir);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("no rows with stage == shear"), std::string::npos) << r.err;

  granlab::testing::write_file(dir / "history.csv", "step,stage,eps_1\n1,shear,0.1\n");
  r = run_figures(dir);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("missing column(s) eps_v, q"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "fig_shear.png"));
}

}  // namespace
}  // namespace granlab::io
