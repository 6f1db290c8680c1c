// Save / restore of the full engine state to a binary file (same build and machine: raw
// little-endian images of trivially copyable structs). The file is a header — magic, version,
// payload size, checksum of the payload — and the payload, whose first items are the caller's
// label (text, e.g. the lab's stage and inputs) and data (bytes, e.g. the lab run's record of
// where its stages are, runs/run_record.hpp); it is written in one atomic, durable write
// (core/atomic_file.hpp) and refused whole, naming the file, when any of it does not check:
// the header, and then what the payload holds (every flag and mode a valid value, finite
// numbers where a simulation has them; check_state), so that a payload of another build or
// damaged past its checksum is refused rather than used.
//
// Saved: config, box, walls, ledger, step and build counters, every particle array (incl. the
// last forces, needed for the next half-kick) and every active contact by ids with params and
// history, and with the last forces, torques and flags (what a measurement reads between
// steps), and the frame of the last neighbour build (positions, box and wall positions then).
// On restore the neighbour lists are rebuilt from that frame and the histories adopted by ids:
// the lists, the particle order, the contact table's order and the step of the next build are
// those of the run that never stopped, so the continuation is bit-identical, sums over
// contacts included (tests/engine/test_checkpoint.cpp).

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string_view>
#include <type_traits>

#include "core/byte_record.hpp"

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "engine/simulation.hpp"

namespace granlab::engine {

namespace {

constexpr char kMagic[8] = {'G', 'R', 'N', 'L', 'C', 'K', 'P', 'T'};
// 2: contact records carry the last forces; 3: FIRE; 4: payload size, checksum and label;
// 5: the caller's data after the label, the last build's frame, records without hidden padding
constexpr std::uint32_t kVersion = 5;
constexpr std::size_t kHeader = sizeof kMagic + sizeof(std::uint32_t) + 2 * sizeof(std::uint64_t);

// FNV-1a, 64 bits: any changed, missing or added byte of the payload changes it (with
// overwhelming probability); a check against damage, not against forgery.
std::uint64_t checksum(std::string_view bytes) {
  std::uint64_t h = 14695981039346656037ull;
  for (const char c : bytes) {
    h ^= static_cast<unsigned char>(c);
    h *= 1099511628211ull;
  }
  return h;
}

// Header (magic, version, payload size, checksum) + payload.
std::string checkpoint_file(const std::string& payload) {
  std::string out(kMagic, sizeof kMagic);
  auto add = [&](const auto& v) { out.append(reinterpret_cast<const char*>(&v), sizeof v); };
  add(kVersion);
  add(static_cast<std::uint64_t>(payload.size()));
  add(checksum(payload));
  return out + payload;
}

// The whole file, its header checked before anything of it is used; then its payload.
class Reader {
 public:
  explicit Reader(const std::string& path) : path_(path) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec))
      fail(std::filesystem::exists(path, ec) ? "is not a regular file" : "does not exist");
    std::ifstream in(path, std::ios::binary);
    if (!in) fail("cannot be opened for reading");
    std::string head(kHeader, '\0');
    in.read(head.data(), static_cast<std::streamsize>(kHeader));
    if (in.gcount() < static_cast<std::streamsize>(sizeof kMagic) ||
        std::memcmp(head.data(), kMagic, sizeof kMagic) != 0)
      fail("is not a granlab checkpoint");
    if (in.gcount() < static_cast<std::streamsize>(kHeader)) fail("is truncated (in its header)");
    std::uint64_t size, sum;
    std::memcpy(&version_, head.data() + 8, sizeof version_);
    std::memcpy(&size, head.data() + 12, sizeof size);
    std::memcpy(&sum, head.data() + 20, sizeof sum);
    if (version_ != kVersion)
      fail("has version " + std::to_string(version_) + ", this build reads version " +
           std::to_string(kVersion) + " (make the state again with this build)");
    const auto file_size = std::filesystem::file_size(path, ec);
    if (ec || file_size != kHeader + size)
      fail("is truncated or padded (" + std::to_string(ec ? 0 : file_size) + " bytes, its header says " +
           std::to_string(kHeader + size) + ")");
    bytes_.resize(size);
    in.read(bytes_.data(), static_cast<std::streamsize>(size));
    if (static_cast<std::uint64_t>(in.gcount()) != size) fail("is truncated");
    if (checksum(bytes_) != sum) fail("is corrupt (its checksum does not match its contents)");
  }
  ByteReader payload() const { return ByteReader(bytes_, "checkpoint '" + path_ + "'"); }
  [[noreturn]] void fail(const std::string& what) const {
    throw Error("checkpoint '" + path_ + "' " + what);
  }

 private:
  std::string path_;
  std::string bytes_;
  std::uint32_t version_ = 0;
};

// The bools and enums of the saved structs, each looked at as bytes (loading any other value
// as a bool or an enum is undefined): a bool must hold 0 or 1, an enum one of its `count`
// values. Only a file of another build, or one damaged past its checksum, holds anything else.
bool is_bool(const bool& b) {
  unsigned char c;
  std::memcpy(&c, &b, sizeof c);
  return c <= 1;
}
template <class E>
bool is_enum(const E& e, int count) {
  std::underlying_type_t<E> v;
  std::memcpy(&v, &e, sizeof v);
  return v >= 0 && v < count;
}
bool flags_valid(const SimulationConfig& c, const Box& box,
                 const std::array<walls::Wall, walls::kWallCount>& walls) {
  bool ok = is_bool(c.model.rolling) && is_bool(c.model.twisting) &&
            is_bool(c.model.equal_stiffness) && is_bool(c.wall_model.rolling) &&
            is_bool(c.wall_model.twisting) && is_bool(c.ledger) &&
            is_bool(c.servo.measured_stiffness) && is_bool(c.fire.enabled) &&
            is_enum(c.dt_policy, 2);  // refuse, warn
  for (const bool& b : c.wall_enabled) ok = ok && is_bool(b);
  for (const bool& b : box.periodic) ok = ok && is_bool(b);
  for (const auto& w : walls)
    ok = ok && is_bool(w.enabled) && is_bool(w.servo.measured_stiffness) &&
         is_enum(w.mode, 3);  // fixed, velocity, servo
  return ok;
}

bool finite(const Vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// What a running simulation always has (a step that breaks it stops the run first): the box
// whose non-periodic sides are the walls, finite and not empty; finite particle states,
// radii, masses and moments of inertia > 0, spread over a finite range (the cell grid spans it).
void check_state(const ByteReader& r, const SimulationConfig& cfg, Box box,
                 const std::array<walls::Wall, walls::kWallCount>& walls, double skin,
                 int affine_axis, const ParticleSet& ps) {
  if (!(std::isfinite(cfg.dt) && cfg.dt > 0.0) || !(std::isfinite(skin) && skin >= 0.0))
    r.fail("is corrupt (its time step or Verlet skin is not a finite number > 0)");
  if (affine_axis < -1 || affine_axis > 2) r.fail("is corrupt (its affine axis is not -1, 0, 1 or 2)");
  for (int a = 0; a < 3; ++a) {
    if (!box.periodic[a]) {
      box.lo[a] = walls[2 * a].position;
      box.hi[a] = walls[2 * a + 1].position;
    }
    if (!(std::isfinite(box.length(a)) && box.length(a) > 0.0))
      r.fail("is corrupt (its box or walls on axis " + std::to_string(a) +
             " do not bound a finite length > 0)");
  }
  Vec3 lo{}, hi{};
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (!finite(ps.x[i]) || !finite(ps.v[i]) || !finite(ps.w[i]) ||
        !(std::isfinite(ps.radius[i]) && ps.radius[i] > 0.0) ||
        !(std::isfinite(ps.mass[i]) && ps.mass[i] > 0.0) ||
        !(std::isfinite(ps.inertia[i]) && ps.inertia[i] > 0.0))
      r.fail("is corrupt (particle id " + std::to_string(ps.id[i]) +
             " has a position, velocity, radius, mass or inertia that is not finite, or a "
             "radius, mass or inertia that is not > 0)");
    for (int a = 0; a < 3; ++a) {
      lo[a] = i == 0 ? ps.x[i][a] : std::min(lo[a], ps.x[i][a]);
      hi[a] = i == 0 ? ps.x[i][a] : std::max(hi[a], ps.x[i][a]);
    }
  }
  if (!finite(hi - lo)) r.fail("is corrupt (its particles spread beyond any finite range)");
}

}  // namespace

std::string read_checkpoint_label(const std::string& path) {
  const Reader file(path);
  ByteReader r = file.payload();
  return r.get_text();
}

void Simulation::save(const std::string& path, const std::string& label,
                      const std::string& data) const {
  ByteWriter w;
  w.put_text(label);
  w.put_text(data);
  w.put(cfg_);
  w.put(box_);
  w.put(walls_);
  w.put(ledger());  // with its stored energies of now
  w.put(step_);
  w.put(builds_);
  w.put(skin_);
  w.put(fire_);
  w.put(affine_axis_);
  w.put<std::uint8_t>(damping_zero_ ? 1 : 0);  // whether the damping terms are known +0 (skipped)
  w.put<std::uint8_t>(warned_dt_ ? 1 : 0);     // the time-step warning was given
  w.put(P_.next_id());
  w.put_vec(P_.x);
  w.put_vec(P_.v);
  w.put_vec(P_.w);
  w.put_vec(P_.radius);
  w.put_vec(P_.mass);
  w.put_vec(P_.inv_mass);
  w.put_vec(P_.inertia);
  w.put_vec(P_.inv_inertia);
  w.put_vec(P_.layer);
  w.put_vec(P_.id);
  w.put_vec(P_.force);
  w.put_vec(P_.torque);
  w.put_vec(P_.damping_force);
  w.put_vec(P_.damping_torque);
  w.put_vec(pairs_.records(P_.id));
  w.put_vec(wall_contacts_.records(P_.id));
  // The last build's frame (version 5): the restored lists are then those lists, and the next
  // build comes at the same step, so even the particle order and the contact table's order
  // (sums over contacts) are those of a run that never stopped.
  w.put_vec(tracker_.reference());
  w.put(box_at_build_);
  w.put(wall_pos_at_build_);
  write_file_atomic(path, checkpoint_file(w.bytes()));
}

Simulation Simulation::restore(const std::string& path, std::string* label, std::string* data) {
  const Reader file(path);
  ByteReader r = file.payload();
  std::string text = r.get_text();
  std::string bytes = r.get_text();
  if (label) *label = std::move(text);
  if (data) *data = std::move(bytes);
  const auto cfg = r.get<SimulationConfig>();
  const auto box = r.get<Box>();
  const auto walls = r.get<std::array<walls::Wall, walls::kWallCount>>();
  if (!flags_valid(cfg, box, walls))
    r.fail("is corrupt (a flag or mode holds no valid value; was it written by another build?)");
  const auto ledger = r.get<EnergyLedger>();
  const auto step = r.get<std::int64_t>();
  const auto builds = r.get<std::int64_t>();
  const auto skin = r.get<double>();
  const auto fire = r.get<FireState>();
  const auto affine_axis = r.get<int>();
  const bool damping_zero = r.get_bool();
  const bool warned_dt = r.get_bool();
  ParticleSet ps;
  ps.set_next_id(r.get<ParticleId>());
  ps.x = r.get_vec<Vec3>();
  ps.v = r.get_vec<Vec3>();
  ps.w = r.get_vec<Vec3>();
  ps.radius = r.get_vec<double>();
  ps.mass = r.get_vec<double>();
  ps.inv_mass = r.get_vec<double>();
  ps.inertia = r.get_vec<double>();
  ps.inv_inertia = r.get_vec<double>();
  ps.layer = r.get_vec<int>();
  ps.id = r.get_vec<ParticleId>();
  ps.force = r.get_vec<Vec3>();
  ps.torque = r.get_vec<Vec3>();
  ps.damping_force = r.get_vec<Vec3>();
  ps.damping_torque = r.get_vec<Vec3>();
  const auto pair_history = r.get_vec<ContactRecord>();
  const auto wall_history = r.get_vec<ContactRecord>();
  const auto x_at_build = r.get_vec<Vec3>();
  const auto box_at_build = r.get<Box>();
  const auto wall_pos_at_build = r.get<std::array<double, walls::kWallCount>>();
  r.expect_end();
  const std::size_t n = ps.id.size();
  for (std::size_t len : {ps.x.size(), ps.v.size(), ps.w.size(), ps.radius.size(), ps.mass.size(),
                          ps.inv_mass.size(), ps.inertia.size(), ps.inv_inertia.size(),
                          ps.layer.size(), ps.force.size(), ps.torque.size(),
                          ps.damping_force.size(), ps.damping_torque.size(), x_at_build.size()})
    if (len != n) r.fail("has inconsistent particle arrays");
  check_state(r, cfg, box, walls, skin, affine_axis, ps);

  SimulationConfig c = cfg;
  c.skin = skin;
  Simulation sim(RestoreTag{}, std::move(ps), box, c);
  sim.cfg_ = cfg;
  sim.walls_ = walls;
  sim.ledger_ = ledger;
  sim.step_ = step;
  sim.builds_ = builds;
  sim.skin_ = skin;
  sim.fire_ = fire;
  sim.affine_axis_ = affine_axis;
  sim.damping_zero_ = damping_zero;
  sim.warned_dt_ = warned_dt;
  sim.update_box_from_walls();
  sim.rebuild_tables(Simulation::BuildFrame{x_at_build, box_at_build, wall_pos_at_build},
                     PairHistory{pair_history, nullptr, {}}, wall_history);
  return sim;
}

}  // namespace granlab::engine
