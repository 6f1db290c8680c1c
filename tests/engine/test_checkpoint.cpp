// Save / restore: a restarted run continues bit-identically.

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <algorithm>
#include <tuple>
#include <vector>

#include "assembly.hpp"
#include "core/error.hpp"

namespace granlab::engine {
namespace {

using walls::WallId;

Simulation make() {
  testing::Lattice L;
  L.nx = L.ny = L.nz = 6;
  L.spacing = 2.02e-4;
  L.speed = 5e-5;
  L.spin = 0.5;
  auto [ps, box] = testing::make_lattice(L, {true, false, false});
  SimulationConfig cfg = testing::lab_config();
  cfg.wall_model.mu = 0.3;
  cfg.wall_model.rolling = true;
  cfg.skin = 3e-6;
  Simulation sim(std::move(ps), box, cfg);
  sim.set_wall_servo(WallId::y_hi, 4e4);
  sim.set_wall_velocity(WallId::z_hi, -3e-5);
  return sim;
}

TEST(Checkpoint, RestoredRunIsBitIdentical) {
  const std::string path =
      (std::filesystem::temp_directory_path() / "granlab_test_checkpoint.bin").string();
  Simulation a = make();
  a.step(150);
  a.save(path);
  a.step(200);

  Simulation b = Simulation::restore(path);
  EXPECT_EQ(b.step_count(), 150);
  b.step(200);
  std::filesystem::remove(path);

  EXPECT_EQ(a.step_count(), b.step_count());
  EXPECT_GT(a.neighbour_builds(), 2);
  EXPECT_TRUE(testing::identical(testing::snapshot(a), testing::snapshot(b)));
  for (int w = 0; w < walls::kWallCount; ++w) {
    EXPECT_EQ(a.wall(static_cast<WallId>(w)).position, b.wall(static_cast<WallId>(w)).position);
    EXPECT_EQ(a.wall(static_cast<WallId>(w)).force, b.wall(static_cast<WallId>(w)).force);
  }
  EXPECT_EQ(a.contact_count(), b.contact_count());
  EXPECT_NEAR(a.ledger().residual(), b.ledger().residual(), 1e-12 * a.ledger().supplied());
  EXPECT_NEAR(a.ledger().D_p(), b.ledger().D_p(), 1e-12 * a.ledger().D_p());
}

// Everything a measurement reads, keyed by ids (independent of the memory order).
struct Measured {
  std::vector<std::tuple<bool, ParticleId, ParticleId, int>> key;
  std::vector<Vec3> normal, contact_point, force_i, F_s, M_r;
  std::vector<double> overlap, F_n_elastic, M_t, sliding_ratio, rolling_ratio, twisting_ratio;
  std::vector<int> flags;
  std::vector<Vec3> particle_force, particle_torque;
  std::vector<Vec3> wall_force;
  std::vector<double> wall_stress;
  bool operator==(const Measured&) const = default;
};

Measured measure(const Simulation& s) {
  Measured m;
  s.for_each_contact([&](const ContactView& c) {
    m.key.emplace_back(c.is_wall, c.id_i, c.is_wall ? 0 : c.id_j, static_cast<int>(c.wall));
    m.normal.push_back(c.normal);
    m.contact_point.push_back(c.contact_point);
    m.force_i.push_back(c.force_i);
    m.F_s.push_back(c.F_s);
    m.M_r.push_back(c.M_r);
    m.overlap.push_back(c.overlap);
    m.F_n_elastic.push_back(c.F_n_elastic);
    m.M_t.push_back(c.M_t);
    m.sliding_ratio.push_back(c.sliding_ratio);
    m.rolling_ratio.push_back(c.rolling_ratio);
    m.twisting_ratio.push_back(c.twisting_ratio);
    m.flags.push_back(c.sliding | (c.rolling << 1) | (c.twisting << 2));
  });
  // for_each_contact follows the memory order: sort by key (the same set either way).
  std::vector<std::size_t> order(m.key.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return m.key[a] < m.key[b]; });
  Measured sorted;
  for (std::size_t k : order) {
    sorted.key.push_back(m.key[k]);
    sorted.normal.push_back(m.normal[k]);
    sorted.contact_point.push_back(m.contact_point[k]);
    sorted.force_i.push_back(m.force_i[k]);
    sorted.F_s.push_back(m.F_s[k]);
    sorted.M_r.push_back(m.M_r[k]);
    sorted.overlap.push_back(m.overlap[k]);
    sorted.F_n_elastic.push_back(m.F_n_elastic[k]);
    sorted.M_t.push_back(m.M_t[k]);
    sorted.sliding_ratio.push_back(m.sliding_ratio[k]);
    sorted.rolling_ratio.push_back(m.rolling_ratio[k]);
    sorted.twisting_ratio.push_back(m.twisting_ratio[k]);
    sorted.flags.push_back(m.flags[k]);
  }
  const ParticleSet& p = s.particles();
  sorted.particle_force.resize(p.size());
  sorted.particle_torque.resize(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    sorted.particle_force[p.id[i]] = p.force[i];
    sorted.particle_torque[p.id[i]] = p.torque[i];
  }
  for (int w = 0; w < walls::kWallCount; ++w) {
    sorted.wall_force.push_back(s.wall(static_cast<WallId>(w)).force);
    if (s.wall(static_cast<WallId>(w)).enabled)
      sorted.wall_stress.push_back(s.wall_stress(static_cast<WallId>(w)));
  }
  return sorted;
}

TEST(Checkpoint, MeasurementsRightAfterRestoreEqualTheUninterruptedRun) {
  const std::string path =
      (std::filesystem::temp_directory_path() / "granlab_test_checkpoint_measure.bin").string();
  Simulation a = make();
  a.step(150);
  const Measured before = measure(a);
  a.save(path);
  Simulation b = Simulation::restore(path);
  std::filesystem::remove(path);
  const Measured after = measure(b);
  // The state is not trivial: contacts with forces, some at a limit, walls loaded.
  ASSERT_GT(before.key.size(), 100u);
  int any_flag = 0;
  for (int f : before.flags) any_flag |= f;
  EXPECT_NE(any_flag, 0);
  for (std::size_t k = 0; k < before.force_i.size(); ++k) ASSERT_NE(before.force_i[k], Vec3{});
  EXPECT_EQ(before.key, after.key);
  EXPECT_EQ(before.force_i, after.force_i);
  EXPECT_EQ(before.flags, after.flags);
  EXPECT_EQ(before.particle_force, after.particle_force);
  EXPECT_EQ(before.particle_torque, after.particle_torque);
  EXPECT_EQ(before.wall_force, after.wall_force);
  EXPECT_TRUE(before == after);  // every field, bit for bit
  // And the next step agrees too.
  a.step(1);
  b.step(1);
  EXPECT_TRUE(measure(a) == measure(b));
}

TEST(Checkpoint, RejectsAFileThatIsNotACheckpoint) {
  const std::string path =
      (std::filesystem::temp_directory_path() / "granlab_test_not_checkpoint.bin").string();
  std::ofstream(path) << "hello";
  EXPECT_THROW(Simulation::restore(path), Error);
  std::filesystem::remove(path);
  EXPECT_THROW(Simulation::restore(path), Error);
}

// A damaged or foreign checkpoint is refused whole, naming the file and what is wrong: truncated,
// a bit flipped in the header or in the data, padded, or from another version. The label comes
// back as saved, and no .tmp is left behind.
std::string read_all(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}
void write_all(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
}
void expect_refused(const std::string& path, const std::string& fragment) {
  try {
    Simulation::restore(path);
    ADD_FAILURE() << "restored a damaged checkpoint (expected: " << fragment << ")";
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(path), std::string::npos) << what;
    EXPECT_NE(what.find(fragment), std::string::npos) << what;
  }
  EXPECT_THROW(read_checkpoint_label(path), Error);
}

TEST(Checkpoint, DamagedOrForeignFilesAreRefusedByName) {
  const std::string path =
      (std::filesystem::temp_directory_path() / "granlab_test_damaged.bin").string();
  Simulation a = make();
  a.step(20);
  a.save(path, "stage = \"isotropic\"\n");
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
  const std::string good = read_all(path);
  std::string label;
  Simulation b = Simulation::restore(path, &label);
  EXPECT_EQ(label, "stage = \"isotropic\"\n");
  EXPECT_EQ(read_checkpoint_label(path), label);

  write_all(path, good.substr(0, good.size() / 2));
  expect_refused(path, "truncated");
  write_all(path, good.substr(0, 20));
  expect_refused(path, "truncated");
  write_all(path, good + "x");
  expect_refused(path, "padded");
  for (const std::size_t at : {good.size() / 3, good.size() - 5, std::size_t{40}}) {
    std::string flipped = good;
    flipped[at] = static_cast<char>(flipped[at] ^ 0x10);  // one bit of the data
    write_all(path, flipped);
    expect_refused(path, "checksum");
  }
  std::string header = good;
  header[21] = static_cast<char>(header[21] ^ 0x01);  // one bit of the stored checksum
  write_all(path, header);
  expect_refused(path, "checksum");
  std::string size = good;
  size[12] = static_cast<char>(size[12] ^ 0x01);  // one bit of the stored size
  write_all(path, size);
  expect_refused(path, "header says");
  std::string version = good;
  version[8] = 3;  // a file of version 3
  write_all(path, version);
  expect_refused(path, "version 3");
  std::string magic = good;
  magic[0] = 'X';
  write_all(path, magic);
  expect_refused(path, "not a granlab checkpoint");
  std::filesystem::remove(path);
  expect_refused(path, "does not exist");
  std::filesystem::create_directory(path);
  expect_refused(path, "not a regular file");
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace granlab::engine
