// Which runs a figure uses: crushing variants (another ζ_c) are not the representative run.
#include <gtest/gtest.h>

#include <cmath>

#include "analysis/figure_select.hpp"
#include "analysis/particles.hpp"
#include "analysis/run_folder.hpp"
#include "core/vec3.hpp"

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

TEST(NonAffine, RemovesAUniformDeformationAndKeepsASlip) {
  // u = A x + b everywhere (a uniform compression with a shift): nothing non-affine is left.
  std::vector<Particle> ps;
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 5; ++j)
      for (int k = 0; k < 5; ++k) {
        Particle p;
        p.x = granlab::Vec3{i * 1e-4, j * 1e-4, k * 1e-4};
        p.u = granlab::Vec3{0.01 * p.x.x + 1e-6, -0.02 * p.x.y, -0.05 * p.x.z + 2e-6};
        ps.push_back(p);
      }
  for (const auto& p : non_affine(ps)) EXPECT_LT(granlab::norm(p.u), 1e-18);
  // a block above z = 2e-4 slipping by 1e-5 along x: the jump between the blocks stays
  for (auto& p : ps) p.u = granlab::Vec3{p.x.z > 2.5e-4 ? 1e-5 : 0.0, 0, 0};
  const auto na = non_affine(ps);
  // Across the slip plane (between z = 2e-4 and 3e-4) the non-affine field still jumps by the
  // step less the fitted ramp over one spacing: 1e-5 (1 − 0.3) by hand for these 5 levels.
  double above = 0, below = 0;
  for (std::size_t q = 0; q < ps.size(); ++q) {
    if (std::abs(ps[q].x.z - 3e-4) < 1e-9) above = na[q].u.x;
    if (std::abs(ps[q].x.z - 2e-4) < 1e-9) below = na[q].u.x;
  }
  EXPECT_NEAR(above - below, 0.7e-5, 1e-15);
}
