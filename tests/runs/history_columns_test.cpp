// history.csv's one table of columns: the header the files have always had, each column's
// value from the right field of the measurement, and docs/outputs.md listing the same columns
// with the same units.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "io/history_csv.hpp"
#include "runs/history_columns.hpp"
#include "support/doc_tables.hpp"
#include "support/run_granlab.hpp"

using namespace granlab;

namespace {

const std::vector<std::string> kHeader{
    "step",          "time",         "stage",         "eps_1",           "eps_2",
    "eps_3",         "eps_v",        "sigma_1",       "sigma_2",         "sigma_3",
    "q",             "p",            "stress_ratio",  "phi_m_deg",       "e",
    "CN",            "n_contacts",   "frac_sliding",  "frac_rolling",    "frac_twisting",
    "E_n",           "E_s",          "E_r",           "E_t",             "E_k",
    "D_s",           "D_r",          "D_t",           "D_damp",          "D_visc",
    "W",             "balance_error", "unbalanced_ratio", "inertial_number", "servo_error"};

TEST(HistoryColumns, TheHeaderOfHistoryCsv) {
  std::vector<std::string> names;
  for (const auto& c : runs::history_header()) names.push_back(c.name);
  EXPECT_EQ(names, kHeader);
}

// Every field a distinct value: each lands in the column of its name.
TEST(HistoryColumns, EachColumnTakesItsOwnField) {
  lab::SampleState s;
  s.step = 123456;
  s.time_s = 1.5;
  s.strain = {0.01, 0.02, 0.03, 0.04, 0.05};
  s.stress.sigma_1 = 101;
  s.stress.sigma_2 = 102;
  s.stress.sigma_3 = 103;
  s.stress.q = 104;
  s.stress.p = 105;
  s.stress.sin_phi_m = 0.106;
  s.stress.phi_m_deg = 10.7;
  s.void_ratio = 0.65;
  s.coordination.contacts = 4321;
  s.coordination.mechanical = 4.5;
  s.limits.sliding = 0.201;
  s.limits.rolling = 0.202;
  s.limits.twisting = 0.203;
  s.E_n = 301;
  s.E_s = 302;
  s.E_r = 303;
  s.E_t = 304;
  s.E_k = 305;
  s.D_s = 306;
  s.D_r = 307;
  s.D_t = 308;
  s.D_damp = 309;
  s.D_visc = 310;
  s.W = 311;
  s.balance_error = 1e-3;
  s.unbalanced_ratio = 2e-3;
  s.inertial_number = 3e-5;
  s.servo_error = 4e-3;
  const auto dir = granlab::testing::scratch_dir("history_columns");
  const auto path = (dir / "history.csv").string();
  {
    io::HistoryWriter w(path, runs::history_header(), true);
    w.row(runs::history_cells("shear", s));
  }
  EXPECT_EQ(granlab::testing::read_file(path),
            [] {
              std::string h;
              for (const auto& n : kHeader) h += (h.empty() ? "" : ",") + n;
              return h + "\n";
            }() + "123456,1.5,shear,0.01,0.02,0.03,0.04,101,102,103,104,105,0.106,10.7,0.65,4.5,"
                  "4321,0.201,0.202,0.203,301,302,303,304,305,306,307,308,309,310,311,0.001,"
                  "0.002,3e-05,0.004\n");
}

TEST(HistoryColumns, DocsOutputsListsTheColumnsWithTheirUnits) {
  const auto tables = granlab::testing::doc_tables(
      std::string(GRANLAB_SOURCE_DIR) + "/docs/outputs.md", "## history.csv");
  ASSERT_FALSE(tables.empty()) << "docs/outputs.md: no table under ## history.csv";
  const auto& rows = tables.front();
  const auto columns = runs::history_columns();
  ASSERT_EQ(rows.size(), columns.size());
  for (std::size_t k = 0; k < rows.size(); ++k) {
    EXPECT_EQ(granlab::testing::unquoted(rows[k].at(0)), columns[k].name) << "row " << k;
    EXPECT_EQ(rows[k].at(1), columns[k].unit) << columns[k].name;
  }
}

}  // namespace
