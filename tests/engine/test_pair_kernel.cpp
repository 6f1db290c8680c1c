// The fused force-loop kernel equals the reference law (contact::sphere_sphere_motion +
// contact::evaluate) bit for bit: forces, torques, history, flags and dissipation, over random
// contacts of every model variant, with and without dashpots, new and carried histories, at
// and below the limits.

#include <gtest/gtest.h>

#include <random>

#include "contact/law.hpp"
#include "contact/motion.hpp"
#include "engine/contact_table.hpp"
#include "engine/pair_kernel.hpp"

namespace granlab::engine {
namespace {

bool same(const contact::ContactState& a, const contact::ContactState& b) {
  return a.F_s == b.F_s && a.M_r == b.M_r && a.M_t == b.M_t && a.n == b.n;
}

TEST(PairKernel, BitIdenticalToTheReferenceLaw) {
  std::mt19937_64 rng(2024);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  auto vec = [&](double s) { return Vec3{s * u(rng), s * u(rng), s * u(rng)}; };
  int evaluated = 0, sliding = 0, rolling = 0, twisting = 0, fresh = 0;
  for (int c = 0; c < 20000; ++c) {
    contact::ModelParams m;
    m.beta = (c % 5 == 0) ? 0.0 : 0.5 * (1.0 + u(rng)) * 0.5;
    m.mu = 0.5 + 0.4 * u(rng);
    m.zeta_c = 2.1 + u(rng);
    m.rolling = c % 7 != 1;
    m.twisting = c % 7 != 2;
    m.equal_stiffness = c % 7 == 3;
    if (c % 3 == 0) {
      m.c_n = 50.0 * (1.0 + u(rng));
      m.c_s = 30.0 * (1.0 + u(rng));
    }
    const double r_i = 1e-4 * (1.0 + 0.3 * u(rng)), r_j = 1e-4 * (1.0 + 0.3 * u(rng));
    const contact::ContactParams p = contact::sphere_sphere_params(m, r_i, r_j);
    // Overlapping (mostly) pair with random motion.
    const Vec3 dir = vec(1.0);
    const double dist = (r_i + r_j) * (1.0 - 0.02 * (0.5 + 0.6 * u(rng)));
    const Vec3 d = dir / norm(dir) * dist;
    const Vec3 v_i = vec(1e-4), v_j = vec(1e-4), w_i = vec(2.0), w_j = vec(2.0);
    const double dt = (c % 11 == 0) ? 0.0 : 1e-3;
    // History: none (new contact) or carried from a slightly different normal.
    contact::ContactState s0;
    if (c % 4 != 0) {
      const Vec3 n_old = (d / dist + vec(0.01)) / norm(d / dist + vec(0.01));
      s0.n = n_old;
      s0.F_s = tangential_part(vec(p.K_n * 4e-6), n_old);
      s0.M_r = tangential_part(vec(p.K_n * 4e-6 * 1e-4), n_old);
      s0.M_t = p.K_n * 4e-6 * 1e-5 * u(rng);
    }
    contact::ContactState s_ref = s0, s_fast = s0;
    const auto motion = contact::sphere_sphere_motion(d, v_i, w_i, r_i, v_j, w_j, r_j, dt);
    PairOutput out;
    contact::Dissipation diss;
    const bool touching =
        pair_kernel<true>(p, s_fast, d, v_i, w_i, r_i, v_j, w_j, r_j, dt, out, &diss);
    ASSERT_EQ(touching, motion.has_value());
    if (!motion) continue;
    const contact::ContactResult ref = contact::evaluate(p, s_ref, *motion);
    ++evaluated;
    fresh += c % 4 == 0;
    sliding += ref.sliding;
    rolling += ref.rolling;
    twisting += ref.twisting;
    ASSERT_EQ(out.force_i, ref.force_i) << "case " << c;
    ASSERT_EQ(out.torque_i, ref.torque_i) << "case " << c;
    ASSERT_EQ(out.torque_j, ref.torque_j) << "case " << c;
    ASSERT_TRUE(same(s_fast, s_ref)) << "case " << c;
    ASSERT_EQ(out.flags, (ref.sliding ? kSliding : 0) | (ref.rolling ? kRolling : 0) |
                             (ref.twisting ? kTwisting : 0));
    ASSERT_EQ(out.u_n, motion->u_n);
    ASSERT_EQ(diss.plastic_s, ref.dissipated.plastic_s);
    ASSERT_EQ(diss.plastic_r, ref.dissipated.plastic_r);
    ASSERT_EQ(diss.plastic_t, ref.dissipated.plastic_t);
    ASSERT_EQ(diss.viscous, ref.dissipated.viscous);
  }
  // The cases really cover every branch.
  EXPECT_GT(evaluated, 15000);
  EXPECT_GT(fresh, 3000);
  EXPECT_GT(sliding, 500);
  EXPECT_GT(rolling, 500);
  EXPECT_GT(twisting, 500);
}

}  // namespace
}  // namespace granlab::engine
