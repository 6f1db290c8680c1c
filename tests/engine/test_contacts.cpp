// Contact detection against brute force, periodic images, model changes, blow-up and Δt checks.

#include <gtest/gtest.h>

#include <limits>

#include <array>

#include <algorithm>
#include <cstring>
#include <iterator>
#include <map>
#include <set>

#include "assembly.hpp"
#include "core/error.hpp"

namespace granlab::engine {
namespace {

using walls::WallId;

std::set<std::pair<ParticleId, ParticleId>> engine_contacts(const Simulation& sim) {
  std::set<std::pair<ParticleId, ParticleId>> out;
  sim.for_each_contact([&](const ContactView& c) {
    if (!c.is_wall) out.insert({c.id_i, c.id_j});
  });
  return out;
}

std::set<std::pair<ParticleId, ParticleId>> brute_contacts(const Simulation& sim) {
  std::set<std::pair<ParticleId, ParticleId>> out;
  const ParticleSet& p = sim.particles();
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = i + 1; j < p.size(); ++j) {
      const double reach = p.radius[i] + p.radius[j];
      if (norm2(sim.box().minimum_image(p.x[i] - p.x[j])) < reach * reach)
        out.insert({std::min(p.id[i], p.id[j]), std::max(p.id[i], p.id[j])});
    }
  return out;
}

// At every step, with the default skin and with a skin four times as wide (more candidates,
// most of which the pair pass skips while their gap at the build exceeds what the particles
// can have closed since, Simulation::pair_share_on), the contacts are exactly the
// overlapping pairs.
TEST(Contacts, DetectionEqualsBruteForceDuringARun) {
  for (const double skin : {0.0, 8e-5})
    for (const std::array<bool, 3> per : {std::array<bool, 3>{false, false, false},
                                          std::array<bool, 3>{true, true, true}}) {
      testing::Lattice L;
      L.nx = L.ny = L.nz = 6;
      L.spacing = 2.0e-4;
      L.speed = 2e-4;
      auto [ps, box] = testing::make_lattice(L, per);
      SimulationConfig cfg = testing::lab_config();
      cfg.local_damping = 0.0;
      cfg.skin = skin;
      Simulation sim(std::move(ps), box, cfg);
      for (int k = 0; k < 360; ++k) {
        sim.step(1);
        const auto fast = engine_contacts(sim);
        ASSERT_EQ(fast, brute_contacts(sim)) << "skin " << skin << ", step " << k + 1;
        EXPECT_EQ(fast.size(), sim.contact_count());
      }
      EXPECT_GT(engine_contacts(sim).size(), 100u);
      EXPECT_GT(sim.neighbour_builds(), 1);
    }
}

// 6 × 6 × 6 spheres in a box with walls all round, moving fast enough that contacts between
// them and with the walls open and close within a few steps.
testing::Lattice jostling_lattice() {
  testing::Lattice L;
  L.nx = L.ny = L.nz = 6;
  L.spacing = 2.0e-4;
  L.speed = 2e-4;
  return L;
}

// The per-particle sums read only the touching pairs (PairTable::act), kept up to date as
// contacts open and close: each particle's force must be, bit for bit, the sum of its
// contacts' forces in increasing partner id (−F_i where it is j, F_i where it is i), then its
// walls', then gravity — worked out here from the contact list alone.
TEST(Contacts, ParticleForcesAreTheirContactsSummedInPartnerIdOrder) {
  auto [ps, box] = testing::make_lattice(jostling_lattice());
  SimulationConfig cfg = testing::lab_config();
  cfg.local_damping = 0.0;
  cfg.gravity = {0.0, 0.0, -1e-5};  // small: it only has to be part of the sum
  Simulation sim(std::move(ps), box, cfg);
  std::size_t opened_or_closed = 0;
  auto before = engine_contacts(sim);
  for (int k = 0; k < 40; ++k) {
    sim.step(5);
    const auto now = engine_contacts(sim);
    std::vector<std::pair<ParticleId, ParticleId>> changed;
    std::set_symmetric_difference(before.begin(), before.end(), now.begin(), now.end(),
                                  std::back_inserter(changed));
    opened_or_closed += changed.size();
    before = now;
    // per particle id: (partner id, or 2^40 + wall: after every partner; the contact's F_i)
    std::map<ParticleId, std::vector<std::pair<std::uint64_t, Vec3>>> terms;
    sim.for_each_contact([&](const ContactView& c) {
      if (c.is_wall) {
        terms[c.id_i].push_back({(std::uint64_t{1} << 40) + static_cast<std::uint64_t>(c.wall),
                                 c.force_i});
        return;
      }
      terms[c.id_i].push_back({c.id_j, c.force_i});
      terms[c.id_j].push_back({c.id_i, c.force_i});
    });
    const ParticleSet& p = sim.particles();
    for (std::size_t q = 0; q < p.size(); ++q) {
      auto& t = terms[p.id[q]];
      std::sort(t.begin(), t.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
      Vec3 f;
      for (const auto& [partner, force_i] : t) {
        if (partner < p.id[q]) f -= force_i;  // q is the pair's j: it receives −F_i
        else f += force_i;                    // q is i (or the sphere at a wall)
      }
      const Vec3 expected = f + cfg.gravity * p.mass[q];
      ASSERT_TRUE(std::memcmp(&expected, &p.force[q], sizeof(Vec3)) == 0)
          << "particle id " << p.id[q] << " at step " << sim.step_count();
    }
  }
  EXPECT_GT(opened_or_closed, 20u);  // contacts did open and close between the checks
}

// The walls' forces, contact stiffnesses and counts are their touching contacts' summed in
// (particle id, wall) order, bit for bit, at every check while contacts open and close (the
// rows the wall pass writes for the sums, WallSumRow, hold each contact's current values).
TEST(Contacts, WallForcesAreTheirContactsSummedInIdOrder) {
  auto [ps, box] = testing::make_lattice(jostling_lattice());
  Simulation sim(std::move(ps), box, testing::lab_config());
  std::size_t seen = 0, changes = 0;
  std::array<int, walls::kWallCount> last{};
  for (int k = 0; k < 40; ++k) {
    sim.step(5);
    std::array<Vec3, walls::kWallCount> force{};
    std::array<double, walls::kWallCount> stiffness{};
    std::array<int, walls::kWallCount> contacts{};
    sim.for_each_contact([&](const ContactView& c) {  // wall contacts by (particle id, wall)
      if (!c.is_wall) return;
      const int q = static_cast<int>(c.wall);
      force[q] += c.force_i;
      stiffness[q] += c.params->K_n;
      ++contacts[q];
    });
    for (int q = 0; q < walls::kWallCount; ++q) {
      const walls::Wall& w = sim.wall(static_cast<WallId>(q));
      ASSERT_TRUE(std::memcmp(&force[q], &w.force, sizeof(Vec3)) == 0)
          << "wall " << q << " at step " << sim.step_count();
      ASSERT_TRUE(std::memcmp(&stiffness[q], &w.contact_stiffness, sizeof(double)) == 0)
          << "wall " << q << " at step " << sim.step_count();
      ASSERT_EQ(contacts[q], w.contacts) << "wall " << q << " at step " << sim.step_count();
      seen += static_cast<std::size_t>(contacts[q]);
      if (k > 0 && contacts[q] != last[q]) ++changes;
      last[q] = contacts[q];
    }
  }
  EXPECT_GT(seen, 0u);
  EXPECT_GT(changes, 0u);  // wall contacts did open or close between the checks
}

TEST(Contacts, PeriodicImageActsLikeTheSamePairInside) {
  // The same overlapping pair, once straddling the periodic x face, once in the middle.
  auto run = [](double x_left) {
    ParticleSet ps;
    const double L = 2e-3;
    double xa = x_left, xb = x_left + 1.9e-4;
    if (xb >= L) xb -= L;
    ps.add_particle({xa, 1e-3, 1e-3}, 1e-4, 2.655e13, 0, {1e-4, 0, 0}, {0, 0, 1.0});
    ps.add_particle({xb, 1.01e-3, 1e-3}, 1e-4, 2.655e13, 0, {-1e-4, 0, 0});
    SimulationConfig cfg = testing::lab_config();
    cfg.local_damping = 0.0;
    Simulation sim(std::move(ps), Box{{0, 0, 0}, {L, 2e-3, 2e-3}, {true, true, true}}, cfg);
    sim.step(50);
    const auto snap = testing::snapshot(sim);  // by id: the sort may swap them
    return std::pair{snap.v[0], snap.w[1]};
  };
  const auto across = run(2e-3 - 0.9e-4);  // the second sphere is wrapped to x ≈ 1e-4
  const auto inside = run(0.9e-3);
  EXPECT_GT(std::abs(across.first.x - 1e-4), 1e-6);  // they did interact
  for (int a = 0; a < 3; ++a) {
    EXPECT_NEAR(across.first[a], inside.first[a], 1e-9 * 1e-4);
    EXPECT_NEAR(across.second[a], inside.second[a], 1e-9);
  }
}

TEST(Contacts, SetModelReDerivesParamsAndKeepsHistory) {
  testing::Lattice L;
  L.spacing = 1.98e-4;
  L.speed = 1e-4;
  L.spin = 1.0;
  auto [ps, box] = testing::make_lattice(L);
  SimulationConfig cfg = testing::lab_config();
  cfg.model.beta = 0.0;  // preparation: plain linear model
  cfg.model.mu = 1.0;
  Simulation sim(std::move(ps), box, cfg);
  sim.set_wall_velocity(WallId::z_hi, -2e-5);
  sim.step(100);
  std::map<std::pair<ParticleId, ParticleId>, Vec3> before;
  sim.for_each_contact([&](const ContactView& c) {
    if (!c.is_wall) {
      EXPECT_EQ(c.params->K_r, 0.0);
      before[{c.id_i, c.id_j}] = c.F_s;
    }
  });
  ASSERT_GT(before.size(), 50u);
  contact::ModelParams m = cfg.model;
  m.beta = 0.3;
  m.mu = 1.0;  // same μ: no stored force exceeds its cap
  sim.set_model(m);
  std::size_t checked = 0;
  sim.for_each_contact([&](const ContactView& c) {
    if (c.is_wall) return;
    const auto ref = contact::sphere_sphere_params(m, c.params->r_bar, c.params->r_bar);
    EXPECT_DOUBLE_EQ(c.params->R, 0.3 * c.params->r_bar);
    EXPECT_DOUBLE_EQ(c.params->K_r, 0.25 * c.params->K_n * c.params->R * c.params->R);
    EXPECT_DOUBLE_EQ(c.params->K_n, ref.K_n);
    EXPECT_EQ(c.F_s, before.at({c.id_i, c.id_j}));  // history kept
    ++checked;
  });
  EXPECT_EQ(checked, before.size());
  EXPECT_EQ(sim.ledger().W_model, 0.0);  // β alone changes no stored energy
  sim.step(100);
  EXPECT_LT(sim.ledger().balance_error(), 0.02);
}

TEST(Checks, RefusesAnUnstableTimeStep) {
  testing::Lattice L;
  L.spacing = 1.98e-4;  // touching from the start
  auto [ps, box] = testing::make_lattice(L);
  SimulationConfig cfg = testing::lab_config();
  cfg.dt = 0.2;  // far above √(m/k) ≈ 0.03 s
  try {
    Simulation sim(std::move(ps), box, cfg);
    FAIL() << "accepted an unstable step";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("unstable"), std::string::npos) << e.what();
  }
}

TEST(Checks, BlowUpNamesTheStepAndParticle) {
  testing::Lattice L;
  auto [ps, box] = testing::make_lattice(L);
  ps.v[17] = {5.0, 0.0, 0.0};  // 25 mm per step: far beyond half a radius
  Simulation sim(std::move(ps), box, testing::lab_config());
  try {
    sim.step(10);
    FAIL() << "no blow-up detected";
  } catch (const Error& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("step 1"), std::string::npos) << msg;
    EXPECT_NE(msg.find("particle id 17"), std::string::npos) << msg;
  }
}

// The integration pass tests W particles at a time on packs and the remainder one by one
// (step.cpp): a blow-up is found in every lane and in the remainder, whatever made it.
TEST(Checks, BlowUpIsFoundInEveryLaneAndTheRemainder) {
  testing::Lattice L;
  const std::size_t n = testing::make_lattice(L).first.size();
  ASSERT_NE(n % 4, 0u) << "the lattice should leave a remainder after packs of 4";
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const std::size_t k : {std::size_t{0}, std::size_t{1}, std::size_t{2}, std::size_t{3}, n - 1})
    for (int kind = 0; kind < 3; ++kind) {
      auto [ps, box] = testing::make_lattice(L);
      if (kind == 0) ps.v[k] = {0.0, -5.0, 0.0};  // too fast
      if (kind == 1) ps.w[k] = {0.0, 0.0, nan};    // not finite
      if (kind == 2) ps.v[k] = {0.0, 0.0, std::numeric_limits<double>::infinity()};
      Simulation sim(std::move(ps), box, testing::lab_config());
      try {
        sim.step(3);
        ADD_FAILURE() << "no blow-up detected at particle " << k << ", kind " << kind;
      } catch (const Error& e) {
        const std::string msg = e.what();
        EXPECT_NE(msg.find("particle id " + std::to_string(k)), std::string::npos) << msg;
      }
    }
}

}  // namespace
}  // namespace granlab::engine
