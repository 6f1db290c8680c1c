// Save / restore of the full engine state to a binary file (same build and machine: raw
// little-endian images of trivially copyable structs, with a magic and a version).
//
// Saved: config, box, walls, ledger, step and build counters, every particle array (incl. the
// last forces, needed for the next half-kick) and every active contact by ids with params and
// history, and with the last forces, torques and flags (what a measurement reads between
// steps). On restore the neighbour lists are rebuilt and the histories adopted by ids; as no
// contact is ever missed, the trajectory does not depend on when lists are built, so the
// continuation is bit-identical (tests/engine/test_checkpoint.cpp).

#include <cstdint>
#include <cstring>
#include <fstream>
#include <type_traits>

#include "core/error.hpp"
#include "engine/simulation.hpp"

namespace granlab::engine {

namespace {

constexpr char kMagic[8] = {'G', 'R', 'N', 'L', 'C', 'K', 'P', 'T'};
constexpr std::uint32_t kVersion = 3;  // 2: contact records carry the last forces; 3: FIRE

class Writer {
 public:
  explicit Writer(const std::string& path) : path_(path), out_(path, std::ios::binary) {
    if (!out_) throw Error("checkpoint: cannot open '" + path + "' for writing");
  }
  template <class T>
  void put(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    out_.write(reinterpret_cast<const char*>(&v), sizeof(T));
  }
  template <class T>
  void put_vec(const std::vector<T>& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    put<std::uint64_t>(v.size());
    out_.write(reinterpret_cast<const char*>(v.data()), static_cast<std::streamsize>(v.size() * sizeof(T)));
  }
  void finish() {
    out_.flush();
    if (!out_) throw Error("checkpoint: write to '" + path_ + "' failed");
  }

 private:
  std::string path_;
  std::ofstream out_;
};

class Reader {
 public:
  explicit Reader(const std::string& path) : path_(path), in_(path, std::ios::binary) {
    if (!in_) throw Error("checkpoint: cannot open '" + path + "' for reading");
  }
  template <class T>
  T get() {
    T v{};
    in_.read(reinterpret_cast<char*>(&v), sizeof(T));
    if (!in_) throw Error("checkpoint: '" + path_ + "' is truncated");
    return v;
  }
  template <class T>
  std::vector<T> get_vec() {
    const auto n = get<std::uint64_t>();
    if (n > (std::uint64_t{1} << 36)) throw Error("checkpoint: '" + path_ + "' is corrupt");
    std::vector<T> v(n);
    in_.read(reinterpret_cast<char*>(v.data()), static_cast<std::streamsize>(n * sizeof(T)));
    if (!in_) throw Error("checkpoint: '" + path_ + "' is truncated");
    return v;
  }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::ifstream in_;
};

}  // namespace

void Simulation::save(const std::string& path) const {
  Writer w(path);
  for (char c : kMagic) w.put(c);
  w.put(kVersion);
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
  w.finish();
}

Simulation Simulation::restore(const std::string& path) {
  Reader r(path);
  char magic[8];
  for (char& c : magic) c = r.get<char>();
  if (std::memcmp(magic, kMagic, sizeof magic) != 0)
    throw Error("checkpoint: '" + path + "' is not a granlab checkpoint");
  const auto version = r.get<std::uint32_t>();
  if (version != kVersion)
    throw Error("checkpoint: '" + path + "' has version " + std::to_string(version) +
                ", this build reads version " + std::to_string(kVersion));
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
    if (len != n) throw Error("checkpoint: '" + path + "' has inconsistent particle arrays");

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
