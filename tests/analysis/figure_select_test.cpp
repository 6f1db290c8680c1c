// Which runs a figure uses: crushing variants (another ζ_c) are not the representative run.
#include <gtest/gtest.h>

#include "analysis/figure_select.hpp"
#include "analysis/run_folder.hpp"

using namespace granlab::analysis;

namespace {
RunInfo run(const std::string& name, double beta, double zeta_c, double sigma3 = 1e5) {
  RunInfo r;
  r.name = name;
  r.test = "ctc";
  r.sample = "dense";
  r.beta = beta;
  r.zeta_c = zeta_c;
  r.sigma3_Pa = sigma3;
  return r;
}
}  // namespace

TEST(FigureSelect, RepresentativeRunHasTheCommonZetaC) {
  // A local-crushing run (β = 0.3, ζ_c = 1.0) sorts before the reference run by name; the
  // representative must still be the reference at the common ζ_c = 2.1.
  const std::vector<RunInfo> runs{run("a_crush_b0.3_z1", 0.3, 1.0), run("b_ref_b0.3", 0.3, 2.1),
                                  run("c_b0.2", 0.2, 2.1), run("d_b0.4", 0.4, 2.1)};
  EXPECT_DOUBLE_EQ(common_zeta_c(runs), 2.1);
  RunList all;
  for (const auto& r : runs) all.push_back(&r);
  const RunInfo* rep = representative(all);
  ASSERT_NE(rep, nullptr);
  EXPECT_EQ(rep->name, "b_ref_b0.3");
}
