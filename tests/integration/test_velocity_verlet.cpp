// Velocity Verlet on a harmonic oscillator (hand-worked period and energy), periodic wrap,
// local damping signs/magnitudes, and the critical-step estimate.

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

#include "core/pack.hpp"
#include "integration/critical_timestep.hpp"
#include "integration/local_damping.hpp"
#include "integration/velocity_verlet.hpp"

namespace granlab::integration {
namespace {

bool same_bits(double a, double b) {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

// One particle on a spring of stiffness k [N/m] along x, kick–drift–force–kick.
struct Oscillator {
  double m = 2.0, k = 50.0, I = 1.0;
  Vec3 x{0.1, 0, 0}, v{0, 0, 0}, w{0, 0, 0};
  Vec3 f{-5.0, 0, 0}, t{};
  Box box{{-1, -1, -1}, {1, 1, 1}, {false, false, false}};
  void step(double dt) {
    kick_one(v, w, f, t, 1.0 / m, 1.0 / I, 0.5 * dt);
    drift_one(x, v, dt, PeriodicWrap(box));
    f = Vec3{-k * x.x, 0, 0};
    kick_one(v, w, f, t, 1.0 / m, 1.0 / I, 0.5 * dt);
  }
  double energy() const { return 0.5 * m * norm2(v) + 0.5 * k * x.x * x.x; }
};

TEST(VelocityVerlet, HarmonicOscillatorPeriodAndEnergy) {
  Oscillator o;
  const double omega = std::sqrt(o.k / o.m);  // 5 rad/s
  const double T = 2.0 * std::numbers::pi / omega;
  const double dt = T / 200.0;
  const double e0 = o.energy();  // ½ k x0² = 0.25 J
  EXPECT_DOUBLE_EQ(e0, 0.25);
  double emax = 0.0, emin = 1e9;
  for (int s = 0; s < 2000; ++s) {  // 10 periods
    o.step(dt);
    emax = std::max(emax, o.energy());
    emin = std::min(emin, o.energy());
  }
  // Back at the start after 10 periods: the Verlet phase error is (ω dt)²/24 per radian,
  // i.e. 2π·10·(ωdt)²/24 = 2.6e-3 rad; cos of it differs from 1 by 3.4e-6.
  EXPECT_NEAR(o.x.x, 0.1, 0.1 * 1e-5);
  // Energy is not drifting, only oscillating by O((ω dt)²) = 1e-3.
  EXPECT_LT((emax - emin) / e0, 1.1e-3);
}

TEST(VelocityVerlet, DriftWrapsIntoPeriodicBox) {
  Vec3 x{0.95, 0.5, -0.05};
  const Vec3 v{0.1, 0.0, -0.1};
  const Box box{{0, 0, -0.1}, {1, 1, 0.1}, {true, false, true}};
  drift_one(x, v, 1.0, PeriodicWrap(box));
  EXPECT_NEAR(x.x, 0.05, 1e-15);
  EXPECT_NEAR(x.z, 0.05, 1e-15);  // −0.15 wrapped by the 0.2 period
}

// The drift's branch-free wrap gives Box::wrap's bits, on every axis kind and at the bounds.
TEST(VelocityVerlet, PeriodicWrapIsBoxWrap) {
  const Box box{{-0.3, 0, 0.1}, {0.7, 2e-3, 0.5}, {true, false, true}};
  const PeriodicWrap wrap(box);
  std::vector<double> xs = {-0.3, 0.7, 0.1, 0.5, 0.0, 2e-3, std::nextafter(0.7, 0.0),
                            std::nextafter(-0.3, -1.0), -0.8, 1.1, 0.2999999999999999};
  for (int q = 0; q < 2000; ++q) xs.push_back(-1.0 + 2.5 * ((q * 7919) % 2000) / 2000.0);
  for (double a : xs)
    for (double b : xs) {
      const Vec3 p{a, b, a + 0.4 * b};
      const Vec3 got = wrap(p);
      for (int k = 0; k < 3; ++k)
        ASSERT_EQ(std::bit_cast<std::uint64_t>(got[k]), std::bit_cast<std::uint64_t>(box.wrap(k, p[k])))
            << "axis " << k << " at " << p[k];
    }
}

TEST(LocalDamping, OpposesVelocityWithAlphaTimesForcePerComponent) {
  const Vec3 f{3.0, -2.0, 1.0};
  const Vec3 v{-1.0, -4.0, 0.0};
  const Vec3 d = local_damping(f, v, 0.7);
  EXPECT_DOUBLE_EQ(d.x, 0.7 * 3.0);   // v_x < 0: pushes +x
  EXPECT_DOUBLE_EQ(d.y, 0.7 * 2.0);   // v_y < 0: pushes +y
  EXPECT_DOUBLE_EQ(d.z, 0.0);         // sign(0) = 0
  // Its power is never positive.
  EXPECT_LE(dot(d, v), 0.0);
}

// Bit for bit the definition F_d = (−α|F|)·sign(v), sign(0) = 0, on values of every kind:
// signed zeros, subnormals, tiny and huge magnitudes, both signs.
TEST(LocalDamping, IsTheDefinitionBitForBit) {
  auto definition = [](double f, double v, double alpha) {
    const double s = v > 0.0 ? 1.0 : (v < 0.0 ? -1.0 : 0.0);
    return -alpha * std::abs(f) * s;
  };
  std::vector<double> xs{0.0, -0.0, 1e-310, -1e-310, 1e-300, -3e-200, 0.5, -0.7, 1.0, -2.5, 3e150, -7e200};
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0), e(-300.0, 300.0);
  for (int k = 0; k < 2000; ++k) xs.push_back(u(rng) * std::pow(10.0, e(rng)));
  for (const double alpha : {0.0, 0.3, 0.7, 0.999})
    for (double f : xs)
      for (std::size_t t = 0; t < xs.size(); t += 7) {
        const double v = xs[t];
        const double got = local_damping(Vec3{f, f, f}, Vec3{v, -v, v}, alpha).y;
        ASSERT_EQ(std::bit_cast<std::uint64_t>(got), std::bit_cast<std::uint64_t>(definition(f, -v, alpha)))
            << "f " << f << " v " << -v << " alpha " << alpha;
      }
}

// On packs (the force phase runs it 4 particles at a time): every lane has the bits of one.
template <int W>
void expect_damping_on_packs_matches_one() {
  const double xs[] = {0.0, -0.0, 1e-310, -1e-310, 0.5, -0.7, 3e150, -7e200,
                       std::numeric_limits<double>::quiet_NaN(), 1.0, -2.5, 1e-300};
  constexpr int n = sizeof(xs) / sizeof(xs[0]);
  for (const double alpha : {0.0, 0.7})
    for (int a = 0; a < n; ++a)
      for (int b = 0; b < n; ++b) {
        const auto f = Pack<W>::from_lanes([&](int l) { return xs[(a + l) % n]; });
        const auto v = Pack<W>::from_lanes([&](int l) { return xs[(b + 3 * l) % n]; });
        const VecPack<W> got = local_damping(VecPack<W>{f, -f, f}, VecPack<W>{v, v, -v}, alpha);
        for (int l = 0; l < W; ++l) {
          const Vec3 one = local_damping(Vec3{f[l], -f[l], f[l]}, Vec3{v[l], v[l], -v[l]}, alpha);
          // (a NaN force gives a NaN either way, whose sign the compiler may choose; it ends
          // the run at the next blow-up test)
          auto same = [](double p, double q) { return same_bits(p, q) || (p != p && q != q); };
          ASSERT_TRUE(same(got.x[l], one.x) && same(got.y[l], one.y) && same(got.z[l], one.z))
              << "f " << f[l] << " v " << v[l] << " alpha " << alpha;
        }
      }
}
TEST(LocalDamping, OnPacksGivesEachLaneTheBitsOfOneParticle) {
  expect_damping_on_packs_matches_one<4>();
  expect_damping_on_packs_matches_one<8>();
}

TEST(CriticalStep, HandWorkedMinimumOverModes) {
  const std::vector<double> m{4.0, 1.0}, I{1.0, 0.01};
  const std::vector<double> kt{100.0, 0.0}, kr{1.0, 4.0};
  const CriticalStep c = critical_time_step(m, I, kt, kr);
  // sqrt(4/100) = 0.2, sqrt(1/1) = 1, particle 1 has no k_t, sqrt(0.01/4) = 0.05.
  EXPECT_DOUBLE_EQ(c.dt_crit, 0.05);
  EXPECT_EQ(c.particle, 1u);
  EXPECT_TRUE(c.rotational);
}

// The engine's integration pass runs W particles at a time on packs (engine/step.cpp): kick and
// drift on VecPack<W> give each lane the bits of the one-particle functions, including the
// periodic wrap across both faces and a non-periodic axis.
template <int W>
void expect_kick_and_drift_on_packs_match_one_particle() {
  std::mt19937_64 rng(42 + W);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Box box{{-1, -2, 0}, {1, 2, 3}, {true, true, false}};
  const PeriodicWrap wrap(box);
  auto vec = [&](double s) { return Vec3{s * u(rng), s * u(rng), s * u(rng)}; };
  for (int round = 0; round < 500; ++round) {
    Vec3 x[W], v[W], w[W], f[W], t[W];
    double im[W], iI[W];
    for (int l = 0; l < W; ++l) {
      x[l] = {0.99 * u(rng), 1.99 * u(rng), 1.5 + 1.4 * u(rng)};
      v[l] = vec(3.0);
      w[l] = vec(10.0);
      f[l] = vec(1e3);
      t[l] = vec(1e-2);
      im[l] = 1.0 / (1.0 + u(rng) * u(rng));
      iI[l] = 1e3 / (1.0 + u(rng) * u(rng));
    }
    const double h = 0.05, dt = 0.1;  // moves of up to about 0.3: some lanes cross a face
    VecPack<W> X = load_vecs<W>(x), V = load_vecs<W>(v), Om = load_vecs<W>(w);
    kick_one(V, Om, load_vecs<W>(f), load_vecs<W>(t), load<W>(im), load<W>(iI), Pack<W>(h));
    drift_one(X, V, Pack<W>(dt), wrap);
    for (int l = 0; l < W; ++l) {
      kick_one(v[l], w[l], f[l], t[l], im[l], iI[l], h);
      drift_one(x[l], v[l], dt, wrap);
      EXPECT_TRUE(same_bits(v[l].x, V.x[l]) && same_bits(v[l].y, V.y[l]) && same_bits(v[l].z, V.z[l]));
      EXPECT_TRUE(same_bits(w[l].x, Om.x[l]) && same_bits(w[l].y, Om.y[l]) && same_bits(w[l].z, Om.z[l]));
      EXPECT_TRUE(same_bits(x[l].x, X.x[l]) && same_bits(x[l].y, X.y[l]) && same_bits(x[l].z, X.z[l]))
          << "round " << round << " lane " << l;
    }
  }
}
TEST(VelocityVerlet, KickAndDriftOnPacksOf4GiveEachLaneTheBitsOfOneParticle) {
  expect_kick_and_drift_on_packs_match_one_particle<4>();
}
TEST(VelocityVerlet, KickAndDriftOnPacksOf8GiveEachLaneTheBitsOfOneParticle) {
  expect_kick_and_drift_on_packs_match_one_particle<8>();
}

}  // namespace
}  // namespace granlab::integration
