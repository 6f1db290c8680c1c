// Per-contact energy balance (Eqs. 37–40; docs/contact-model.md, "Energy"): the work done on the
// contact by the relative motion equals the change of stored elastic energy plus the
// dissipation.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "frame_helpers.hpp"

using namespace granlab;
using namespace granlab::contact;
using granlab::contact::testing::frame_motion;
using granlab::contact::testing::paper_model;

namespace {

// Work of the contact on the relative motion over a step, by the trapezoidal rule with the
// forces at the start and the end of the step (positive = work put into the contact).
struct Balance {
  double work = 0.0, dissipated = 0.0, elastic_end = 0.0;
  double error() const { return std::abs(work - elastic_end - dissipated) / work; }
};

// A path through every direction: load, slide, roll, twist, reverse, unload the normal
// spring part way (clipping at falling limits), with dashpots; `n` steps per unit of path,
// each of duration 2/n s (so the rates do not depend on n).
Balance run(int n, bool dashpots) {
  ModelParams mp = paper_model(0.3);
  if (dashpots) {
    // dashpot forces of 5–15 % of the elastic ones at this path's rates
    mp.c_n = 4000.0;
    mp.c_s = 3000.0;
  }
  const ContactParams p = sphere_sphere_params(mp, 1e-4, 1.3e-4);
  ContactState s;
  Balance b;
  double u_n = 0.0;
  ContactResult prev;  // zero forces before contact
  const double dt = 2.0 / n;  // the path takes 40 s whatever the number of steps
  const int total = 20 * n;
  for (int k = 0; k < total; ++k) {
    const double t = double(k) / n;  // path parameter 0..20
    const double h = 1.0 / n;
    // overlap: up to 2 µm, down to 1 µm and up again
    const double du_n = 1e-6 * h * (t < 4 ? 0.5 : (t < 10 ? -1.0 / 6.0 : 0.25));
    const Vec3 du_s = Vec3{std::cos(0.7 * t), std::sin(1.3 * t), 0} * (8e-7 * h);
    const Vec3 dth = Vec3{0.08 * std::sin(0.9 * t), 0.05 * std::cos(0.4 * t), 0.04 * std::cos(t)} * h;
    u_n += du_n;
    const ContactResult r = evaluate(p, s, frame_motion(u_n, du_n, du_s, dth, dt));
    // work of the relative motion against the contact (force on i opposes i's motion)
    b.work += 0.5 * (prev.F_n + r.F_n) * du_n;
    b.work -= dot(0.5 * (prev.F_s + r.F_s), du_s);
    b.work -= dot(0.5 * (prev.M_r + r.M_r), Vec3{dth.x, dth.y, 0});
    b.work -= 0.5 * (prev.M_t + r.M_t) * dth.z;
    b.dissipated += r.dissipated.D_s + r.dissipated.D_r + r.dissipated.D_t +
                    r.dissipated.D_visc;
    prev = r;
    b.elastic_end = elastic_energy(p, s, u_n).total();
  }
  return b;
}

}  // namespace

TEST(Energy, BalanceClosesAndConvergesWithoutDashpots) {
  const Balance coarse = run(200, false), fine = run(2000, false);
  EXPECT_GT(coarse.dissipated, 0.2 * coarse.work);  // the path is largely plastic
  std::printf("balance error: coarse %.3e fine %.3e\n", coarse.error(), fine.error());
  // The plastic work D_p = F_cap (|F_trial| − F_cap)/K is exact for steady sliding; the
  // residual comes from the steps that enter a limit or clip at a falling cap; it is of second
  // order in each such step, so the total falls in proportion to the step: ten times finer
  // steps leave about ten times less error.
  EXPECT_LT(fine.error(), 2e-4);
  EXPECT_LT(fine.error(), 0.2 * coarse.error());
}

TEST(Energy, BalanceClosesWithDashpots) {
  // The dashpot forces enter the trapezoidal work with their end-of-step values, their
  // dissipation with the step's rate: the balance still converges.
  const Balance coarse = run(200, true), fine = run(2000, true);
  std::printf("balance error with dashpots: coarse %.3e fine %.3e\n", coarse.error(), fine.error());
  EXPECT_LT(fine.error(), 1e-3);
  EXPECT_LT(fine.error(), 0.5 * coarse.error());
}

TEST(Energy, ElasticEnergyPerDirectionByHand) {
  const ContactParams p = sphere_sphere_params(paper_model(0.3), 1e-4, 1e-4);
  ContactState s;
  s.F_s = Vec3{0.003, 0.004, 0};  // |F_s| = 0.005 N
  s.M_r = Vec3{0, 3e-8, 0};
  s.M_t = -2e-8;
  const ElasticEnergy e = elastic_energy(p, s, 1e-6);
  EXPECT_NEAR(e.E_n, 0.5 * 2e4 * 1e-12, 1e-24);          // F_n²/2K_n = ½ K_n u_n²
  EXPECT_NEAR(e.E_s, 0.005 * 0.005 / (2 * 2e4 / 1.5), 1e-22);
  EXPECT_NEAR(e.E_r, 9e-16 / (2 * 4.5e-6), 1e-24);
  EXPECT_NEAR(e.E_t, 4e-16 / (2 * 6e-6), 1e-24);
}
