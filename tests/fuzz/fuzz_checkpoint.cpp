// Fuzz targets `checkpoint` (a whole file) and `checkpoint_payload` (the payload behind a valid
// header), and the seed both start from.

#include <cstring>
#include <fstream>
#include <sstream>

#include "core/error.hpp"
#include "engine/simulation.hpp"
#include "targets.hpp"

namespace granlab::fuzz {

namespace {

// Both readers of a checkpoint file, as `granlab run --from` uses them.
void read_both(const std::string& path) {
  try {
    (void)engine::read_checkpoint_label(path);
  } catch (const Error&) {
  }
  try {
    std::string label;
    const engine::Simulation sim = engine::Simulation::restore(path, &label);
    (void)sim.contact_count();
    (void)sim.wall_contact_count();
  } catch (const Error&) {
  }
}

// FNV-1a, 64 bits, as src/engine/checkpoint.cpp computes it over the payload.
std::uint64_t fnv1a(const std::string& bytes) {
  std::uint64_t h = 14695981039346656037ull;
  for (const char c : bytes) {
    h ^= static_cast<unsigned char>(c);
    h *= 1099511628211ull;
  }
  return h;
}

std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

constexpr std::size_t kHeader = 8 + 4 + 8 + 8;  // magic, version, payload size, checksum

}  // namespace

// The header of src/engine/checkpoint.cpp (version 5); replay_test.cpp checks that it
// reproduces a file written by Simulation::save, so a change of the format shows there.
std::string checkpoint_with_header(const std::string& payload) {
  std::string out = "GRNLCKPT";
  const std::uint32_t version = 5;
  const std::uint64_t size = payload.size(), sum = fnv1a(payload);
  out.append(reinterpret_cast<const char*>(&version), sizeof version);
  out.append(reinterpret_cast<const char*>(&size), sizeof size);
  out.append(reinterpret_cast<const char*>(&sum), sizeof sum);
  return out + payload;
}

std::string seed_checkpoint() {
  static const std::string bytes = [] {
    // 3 x 2 x 2 spheres, slightly overlapping, in a box with walls on y and z (periodic in x).
    engine::ParticleSet ps;
    const double r = 1e-4, spacing = 1.98e-4;
    for (int k = 0; k < 2; ++k)
      for (int j = 0; j < 2; ++j)
        for (int i = 0; i < 3; ++i)
          ps.add_particle(Vec3{(i + 0.5) * spacing, (j + 0.5) * spacing, (k + 0.5) * spacing},
                          r * (1.0 + 0.01 * (i + 2 * j + 4 * k)), 2.655e13, k,
                          Vec3{1e-5 * (i - 0.5), 0.0, -1e-5 * j}, Vec3{0.0, 0.1 * k, 0.0});
    Box box{{0, 0, 0}, {3 * spacing, 2 * spacing, 2 * spacing}, {true, false, false}};
    engine::SimulationConfig cfg;
    cfg.dt = 5e-3;
    cfg.model.E = 1e8;
    cfg.model.mu = 0.5;
    cfg.model.beta = 0.3;
    cfg.wall_model.mu = 0.3;
    cfg.wall_model.rolling = true;
    engine::Simulation sim(std::move(ps), box, cfg);
    sim.set_wall_servo(walls::WallId::z_hi, 4e4);
    sim.set_wall_velocity(walls::WallId::y_hi, -1e-6);
    sim.set_fire(engine::FireSettings{.alpha_start = 0.1, .f_alpha = 0.99, .n_min = 5, .enabled = true});
    sim.step(30);
    const std::string path = scratch_folder("seed") + "/seed.state";
    sim.save(path, "fuzz seed: 12 spheres, 30 steps");
    return read_bytes(path);
  }();
  return bytes;
}

std::string seed_checkpoint_payload() { return seed_checkpoint().substr(kHeader); }

int fuzz_checkpoint(const std::uint8_t* data, std::size_t size) {
  read_both(scratch_file("checkpoint.state", data, size));
  return 0;
}

int fuzz_checkpoint_payload(const std::uint8_t* data, std::size_t size) {
  const std::string file =
      checkpoint_with_header(std::string(reinterpret_cast<const char*>(data), size));
  read_both(scratch_file("payload.state", reinterpret_cast<const std::uint8_t*>(file.data()),
                         file.size()));
  return 0;
}

}  // namespace granlab::fuzz
