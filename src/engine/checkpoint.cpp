// Save / restore of the full engine state to a binary file (same build and machine: raw
// little-endian images of trivially copyable structs). The file is a header — magic, version,
// payload size, checksum of the payload — and the payload, whose first item is the caller's
// label (text, e.g. the lab's stage and inputs); it is written in one atomic, durable write
// (core/atomic_file.hpp) and refused whole, naming the file, when any of it does not check.
//
// Saved: config, box, walls, ledger, step and build counters, every particle array (incl. the
// last forces, needed for the next half-kick) and every active contact by ids with params and
// history, and with the last forces, torques and flags (what a measurement reads between
// steps). On restore the neighbour lists are rebuilt and the histories adopted by ids; as no
// contact is ever missed, the trajectory does not depend on when lists are built, so the
// continuation is bit-identical (tests/engine/test_checkpoint.cpp).

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string_view>
#include <type_traits>

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "engine/simulation.hpp"

namespace granlab::engine {

namespace {

constexpr char kMagic[8] = {'G', 'R', 'N', 'L', 'C', 'K', 'P', 'T'};
// 2: contact records carry the last forces; 3: FIRE; 4: payload size, checksum and label
constexpr std::uint32_t kVersion = 4;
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

// The payload, built in memory (then written with its header in one atomic write).
class Writer {
 public:
  template <class T>
  void put(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    bytes_.append(reinterpret_cast<const char*>(&v), sizeof(T));
  }
  template <class T>
  void put_vec(const std::vector<T>& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    put<std::uint64_t>(v.size());
    bytes_.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
  }
  void put_text(const std::string& s) {
    put<std::uint64_t>(s.size());
    bytes_ += s;
  }
  // Header (magic, version, payload size, checksum) + payload.
  std::string file() const {
    std::string out(kMagic, sizeof kMagic);
    auto add = [&](const auto& v) { out.append(reinterpret_cast<const char*>(&v), sizeof v); };
    add(kVersion);
    add(static_cast<std::uint64_t>(bytes_.size()));
    add(checksum(bytes_));
    return out + bytes_;
  }

 private:
  std::string bytes_;
};

// The whole file, its header checked before anything of it is used.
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
    std::uint32_t version;
    std::uint64_t size, sum;
    std::memcpy(&version, head.data() + 8, sizeof version);
    std::memcpy(&size, head.data() + 12, sizeof size);
    std::memcpy(&sum, head.data() + 20, sizeof sum);
    if (version != kVersion)
      fail("has version " + std::to_string(version) + ", this build reads version " +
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
  template <class T>
  T get() {
    static_assert(std::is_trivially_copyable_v<T>);
    T v{};
    take(&v, sizeof(T));
    return v;
  }
  template <class T>
  std::vector<T> get_vec() {
    const auto n = get<std::uint64_t>();
    if (n > (bytes_.size() - at_) / sizeof(T)) fail("is corrupt (an array runs past its end)");
    std::vector<T> v(n);
    take(v.data(), n * sizeof(T));
    return v;
  }
  std::string get_text() {
    const auto n = get<std::uint64_t>();
    if (n > bytes_.size() - at_) fail("is corrupt (a text runs past its end)");
    std::string s(bytes_.data() + at_, n);
    at_ += n;
    return s;
  }
  [[noreturn]] void fail(const std::string& what) const {
    throw Error("checkpoint '" + path_ + "' " + what);
  }

 private:
  void take(void* out, std::size_t n) {
    if (n > bytes_.size() - at_) fail("is corrupt (it ends early)");
    if (n == 0) return;  // an empty array: its data() may be null, which memcpy may not get
    std::memcpy(out, bytes_.data() + at_, n);
    at_ += n;
  }
  std::string path_;
  std::string bytes_;
  std::size_t at_ = 0;
};

}  // namespace

std::string read_checkpoint_label(const std::string& path) {
  Reader r(path);
  return r.get_text();
}

void Simulation::save(const std::string& path, const std::string& label) const {
  Writer w;
  w.put_text(label);
  w.put(cfg_);
  w.put(box_);
  w.put(walls_);
  w.put(ledger());  // with its stored energies of now
  w.put(step_);
  w.put(builds_);
  w.put(skin_);
  w.put(fire_);
  w.put(affine_axis_);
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
  write_file_atomic(path, w.file());
}

Simulation Simulation::restore(const std::string& path, std::string* label) {
  Reader r(path);
  std::string text = r.get_text();
  if (label) *label = std::move(text);
  const auto cfg = r.get<SimulationConfig>();
  const auto box = r.get<Box>();
  const auto walls = r.get<std::array<walls::Wall, walls::kWallCount>>();
  const auto ledger = r.get<EnergyLedger>();
  const auto step = r.get<std::int64_t>();
  const auto builds = r.get<std::int64_t>();
  const auto skin = r.get<double>();
  const auto fire = r.get<FireState>();
  const auto affine_axis = r.get<int>();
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
  const std::size_t n = ps.id.size();
  for (std::size_t len : {ps.x.size(), ps.v.size(), ps.w.size(), ps.radius.size(), ps.mass.size(),
                          ps.inv_mass.size(), ps.inertia.size(), ps.inv_inertia.size(),
                          ps.layer.size(), ps.force.size(), ps.torque.size(),
                          ps.damping_force.size(), ps.damping_torque.size()})
    if (len != n) r.fail("has inconsistent particle arrays");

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
  sim.update_box_from_walls();
  sim.rebuild_tables(pair_history, wall_history);  // wall sums come with the saved walls
  return sim;
}

}  // namespace granlab::engine
