// The law driven by sphere kinematics (Eqs. 32–33; docs/contact-model.md, "Kinematics" and
// "History in a moving contact frame"): rigid-body motions produce no new forces, rolling
// without slip produces no slip, swapping i and j gives the same physics, energy accounting does
// not change the forces.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/rotation.hpp"
#include "frame_helpers.hpp"

using namespace granlab;
using namespace granlab::contact;
using granlab::contact::testing::paper_model;

namespace {

struct Body {
  Vec3 x, v, w;
  double r;
};

// A scripted, non-trivial relative motion of two touching spheres (approach, slide, roll,
// twist, orbit), evaluated step by step; returns the results.
std::vector<ContactResult> drive(const ContactParams& p, bool swap, bool energy, int steps) {
  ContactState s;
  std::vector<ContactResult> out;
  const double dt = 1e-2;
  Body a{{0, 0, 0}, {}, {}, 1e-4}, b{{0.3e-4, 0.2e-4, 2.15e-4}, {}, {}, 1.2e-4};
  for (int k = 0; k < steps; ++k) {
    const double t = k * dt;
    a.v = Vec3{1e-6 * std::sin(3 * t), 2e-6 * std::cos(2 * t), 3e-8 * std::sin(t)};
    a.w = Vec3{5e-2 * std::cos(t), -2e-2, 6e-2 * std::sin(5 * t)};
    b.v = Vec3{-1e-7, 5e-8 * std::sin(t), -2e-8};
    b.w = Vec3{1e-3, 2e-3 * std::sin(2 * t), -1e-3 * std::cos(t)};
    a.x += a.v * dt;
    b.x += b.v * dt;
    const Body& i = swap ? b : a;
    const Body& j = swap ? a : b;
    auto m = sphere_sphere_motion(i.x - j.x, i.v, i.w, i.r, j.v, j.w, j.r, dt);
    EXPECT_TRUE(m.has_value());
    if (!m) break;
    out.push_back(evaluate(p, s, *m, energy));
  }
  return out;
}

}  // namespace

TEST(Kinematics, SwappingIAndJGivesTheSamePhysics) {
  ModelParams mp = paper_model(0.4);
  mp.c_n = 1.0;
  mp.c_s = 0.5;
  const ContactParams p = sphere_sphere_params(mp, 1e-4, 1.2e-4);
  const auto ij = drive(p, false, true, 400);
  const auto ji = drive(p, true, true, 400);
  ASSERT_EQ(ij.size(), ji.size());
  bool any_slide = false;
  for (std::size_t k = 0; k < ij.size(); ++k) {
    const double scale_f = 1e-12 * (norm(ij[k].force_i) + 1e-12);
    const double scale_t = 1e-12 * (norm(ij[k].torque_i) + norm(ij[k].torque_j) + 1e-18);
    EXPECT_LT(norm(ij[k].force_i + ji[k].force_i), scale_f) << "step " << k;
    EXPECT_LT(norm(ij[k].torque_i - ji[k].torque_j), scale_t) << "step " << k;
    EXPECT_LT(norm(ij[k].torque_j - ji[k].torque_i), scale_t) << "step " << k;
    EXPECT_EQ(ij[k].sliding, ji[k].sliding);
    EXPECT_EQ(ij[k].rolling, ji[k].rolling);
    EXPECT_EQ(ij[k].twisting, ji[k].twisting);
    any_slide = any_slide || ij[k].sliding || ij[k].rolling || ij[k].twisting;
  }
  EXPECT_TRUE(any_slide);  // the script does reach the limits
}

TEST(Kinematics, EnergyAccountingDoesNotChangeTheForces) {
  ModelParams mp = paper_model(0.4);
  mp.c_n = 1.0;
  mp.c_s = 0.5;
  const ContactParams p = sphere_sphere_params(mp, 1e-4, 1.2e-4);
  const auto on = drive(p, false, true, 400);
  const auto off = drive(p, false, false, 400);
  ASSERT_EQ(on.size(), off.size());
  for (std::size_t k = 0; k < on.size(); ++k) {
    EXPECT_TRUE(on[k].force_i == off[k].force_i);  // bit-identical
    EXPECT_TRUE(on[k].torque_i == off[k].torque_i);
    EXPECT_TRUE(on[k].torque_j == off[k].torque_j);
    EXPECT_EQ(off[k].dissipated.D_s + off[k].dissipated.D_visc, 0.0);
  }
}

namespace {

// Two touching spheres loaded, then moved as one rigid body rotating at Omega about their
// midpoint for `steps` steps. Returns the stored state at the end and the total rotation.
struct RigidOutcome {
  ContactState before, after;
  Vec3 axis;
  double angle;
};

RigidOutcome rotate_rigidly(const Vec3& Omega, int steps) {
  const ContactParams p = sphere_sphere_params(paper_model(0.4), 1e-4, 1.2e-4);
  const double dt = 1e-2;
  const double ri = 1e-4, rj = 1.2e-4;
  const Vec3 n0 = Vec3{1, 2, 2} / 3.0;
  Vec3 xj{0, 0, 0};
  Vec3 xi = xj + n0 * (ri + rj - 2e-6);
  ContactState s;
  // load: tangential slip, rolling and twisting, all elastic (below their caps)
  for (int k = 0; k < 10; ++k) {
    auto m = sphere_sphere_motion(xi - xj, Vec3{1e-8, -2e-8, 0}, Vec3{1e-3, 0, 2e-3}, ri, {},
                                  Vec3{0, -1e-3, 0}, rj, dt);
    evaluate(p, s, *m);
  }
  RigidOutcome o;
  o.before = s;
  const Vec3 c = 0.5 * (xi + xj);
  const double w = norm(Omega);
  o.axis = Omega / w;
  for (int k = 0; k < steps; ++k) {
    xi = c + rotate_about(xi - c, o.axis, w * dt);
    xj = c + rotate_about(xj - c, o.axis, w * dt);
    const Vec3 vi = cross(Omega, xi - c), vj = cross(Omega, xj - c);
    auto m = sphere_sphere_motion(xi - xj, vi, Omega, ri, vj, Omega, rj, dt);
    const ContactResult r = evaluate(p, s, *m);
    EXPECT_FALSE(r.sliding || r.rolling || r.twisting);
  }
  o.after = s;
  o.angle = w * dt * steps;
  return o;
}

void expect_turned_with_the_pair(const RigidOutcome& o, double rel_tol) {
  const Vec3 Fs = rotate_about(o.before.F_s, o.axis, o.angle);
  const Vec3 Mr = rotate_about(o.before.M_r, o.axis, o.angle);
  EXPECT_LT(norm(o.after.F_s - Fs), rel_tol * norm(Fs));
  EXPECT_LT(norm(o.after.M_r - Mr), rel_tol * norm(Mr));
  EXPECT_NEAR(o.after.M_t, o.before.M_t, rel_tol * std::abs(o.before.M_t));
  EXPECT_NEAR(norm(o.after.F_s), norm(o.before.F_s), 1e-12 * norm(o.before.F_s));
}

}  // namespace

TEST(Kinematics, RigidOrbitKeepsStoredValuesTurnedWithThePair) {
  // Omega normal to n: the normal turns by 1 rad in 1000 steps.
  const Vec3 n0 = Vec3{1, 2, 2} / 3.0;
  const Vec3 axis = cross(n0, Vec3{0, 0, 1});
  const RigidOutcome o = rotate_rigidly(axis / norm(axis) * 0.1, 1000);
  ASSERT_GT(norm(o.before.F_s), 0.0);
  ASSERT_GT(norm(o.before.M_r), 0.0);
  ASSERT_NE(o.before.M_t, 0.0);
  expect_turned_with_the_pair(o, 1e-9);
}

TEST(Kinematics, SpinAboutTheNormalKeepsStoredValuesTurnedWithThePair) {
  const Vec3 n0 = Vec3{1, 2, 2} / 3.0;
  const RigidOutcome o = rotate_rigidly(n0 * 0.2, 1000);  // 2 rad about n
  expect_turned_with_the_pair(o, 1e-9);
}

TEST(Kinematics, GeneralRigidRotation) {
  // Omega with components along and across n: the incremental carry is first-order
  // accurate in the step angle (1e-3 rad here), so a small drift is allowed.
  const RigidOutcome o = rotate_rigidly(Vec3{0.05, -0.07, 0.04}, 1000);
  expect_turned_with_the_pair(o, 1e-3);
}

TEST(Kinematics, RollingWithoutSlipOnASphereGivesNoSlip) {
  const ContactParams p = sphere_sphere_params(paper_model(0.3), 1e-4, 1.2e-4);
  const double ri = 1e-4, rj = 1.2e-4, un = 1e-6;
  const Vec3 n = Vec3{2, -1, 2} / 3.0;  // from j to i; j is fixed
  const Vec3 w_i{0.3, 0.5, -0.1};       // any spin of i
  const double arm_i = ri - 0.5 * un;
  // no slip: v_i + r'_i n × ω_i = 0 at the contact point
  const Vec3 v_i = -arm_i * cross(n, w_i);
  auto m = sphere_sphere_motion(n * (ri + rj - un), v_i, w_i, ri, {}, {}, rj, 1e-2);
  ASSERT_TRUE(m);
  EXPECT_LT(norm(m->du_s), 1e-22);
  ContactState s;
  const ContactResult r = evaluate(p, s, *m);
  EXPECT_LT(norm(r.F_s), 1e-15);
  EXPECT_GT(norm(r.M_r), 0.0);  // rolling is resisted by the rolling spring instead
}

TEST(Kinematics, RollingWithoutSlipOnAWallGivesNoSlip) {
  WallModel w;
  w.mu = 0.5;
  w.rolling = true;
  const ContactParams p = sphere_wall_params(paper_model(0.3), w, 1e-4);
  const double ri = 1e-4, un = 1e-6;
  const Vec3 n{0, 0, 1};
  const Vec3 w_i{0.0, 2.0, 0.0};  // rolling about y on the plane z = 0
  const Vec3 v_i = -(ri - un) * cross(n, w_i);  // +x at ω r
  EXPECT_NEAR(v_i.x, 2.0 * (ri - un), 1e-18);
  auto m = sphere_wall_motion(Vec3{0, 0, ri - un}, v_i, w_i, ri, Vec3{}, n, Vec3{}, 1e-2);
  ASSERT_TRUE(m);
  EXPECT_NEAR(m->u_n, un, 1e-18);
  EXPECT_LT(norm(m->du_s), 1e-22);
  ContactState s;
  const ContactResult r = evaluate(p, s, *m);
  EXPECT_LT(norm(r.F_s), 1e-15);
  EXPECT_GT(norm(r.M_r), 0.0);  // the wall resists the rolling (wall rolling enabled)
  // sliding on the wall, by contrast, slips at v_i
  auto slide = sphere_wall_motion(Vec3{0, 0, ri - un}, v_i, {}, ri, Vec3{}, n, Vec3{}, 1e-2);
  EXPECT_NEAR(slide->du_s.x, v_i.x * 1e-2, 1e-20);
}

TEST(Kinematics, RelativeVelocityHasNoDoubledRotationalTerm) {
  // i spins in place against a fixed j: the contact point of i moves at r'_i n × ω_i,
  // exactly once.
  const double ri = 1e-4, rj = 1e-4, un = 2e-6;
  const Vec3 n{1, 0, 0};
  const Vec3 w_i{0, 0, 1.0};
  auto m = sphere_sphere_motion(n * (ri + rj - un), {}, w_i, ri, {}, {}, rj, 1.0);
  const double arm = ri - 0.5 * un;
  // n × ω = (1,0,0) × (0,0,1) = (0,−1,0): the point of i facing j moves along −y
  EXPECT_NEAR(m->du_s.y, -arm * 1.0, 1e-18);
  EXPECT_NEAR(m->du_s.x, 0.0, 1e-20);
  EXPECT_NEAR(m->arm_i, arm, 1e-20);
}
