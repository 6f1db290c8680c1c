#include "runs/run_record.hpp"

#include <filesystem>
#include <fmt/format.h>

#include "core/byte_record.hpp"
#include "core/error.hpp"

namespace granlab::runs {

namespace fs = std::filesystem;

void ShearSeries::add(const lab::SampleState& st) {
  eps_1.push_back(st.strain.eps_1);
  phi.push_back(st.stress.phi_m_deg);
  q.push_back(st.stress.q);
  p.push_back(st.stress.p);
  e.push_back(st.void_ratio);
  cn.push_back(st.coordination.mechanical);
  balance.push_back(st.balance_error);
  servo.push_back(st.servo_error);
  inertial.push_back(st.inertial_number);
  last = st;
}

namespace {

// 1: the first layout. A record of another layout is refused (its run cannot be continued by
// this build).
constexpr std::uint32_t kRecordVersion = 1;

// Every field once, in one order, for both directions: `io` is a ByteWriter or a ByteReader
// behind the same three calls (value, vector, text).
struct Put {
  ByteWriter& w;
  template <class T>
  void value(const T& v) { w.put(v); }
  void flag(const bool& v) { w.put<std::uint8_t>(v ? 1 : 0); }
  template <class T>
  void vec(const std::vector<T>& v) { w.put_vec(v); }
  void text(const std::string& s) { w.put_text(s); }
};
struct Get {
  ByteReader& r;
  template <class T>
  void value(T& v) { v = r.get<T>(); }
  void flag(bool& v) { v = r.get_bool(); }
  template <class T>
  void vec(std::vector<T>& v) { v = r.get_vec<T>(); }
  void text(std::string& s) { s = r.get_text(); }
};

template <class IO, class Cursor>
void fields(IO& io, Cursor& c) {
  io.text(c.stage);
  io.value(c.layer);
  io.value(c.step0);
  io.value(c.seconds_before);
  io.text(c.phase);
  io.value(c.window_start_m);
  io.value(c.window_steps);
  io.value(c.advance_per_step);
  io.value(c.compaction_steps);
  io.text(c.compaction_ended);
  io.value(c.equilibrium_steps);
  io.value(c.shear_step);
  io.flag(c.warned_inertia);
}

template <class IO, class Report>
void report_fields(IO& io, Report& r) {
  io.text(r.name);
  io.value(r.steps);
  io.value(r.wall_seconds);
  io.flag(r.converged);
  io.text(r.detail);
  io.text(r.ended);
  io.text(r.criteria);
  io.value(r.compaction_steps);
  io.text(r.compaction_ended);
}

template <class IO, class Series>
void series_fields(IO& io, Series& s) {
  for (auto* v : {&s.eps_1, &s.phi, &s.q, &s.p, &s.e, &s.cn, &s.balance, &s.servo, &s.inertial})
    io.vec(*v);
  io.value(s.last);
}

template <class IO, class U>
void uniformity_fields(IO& io, U& u) {
  io.value(u.radius_m);
  io.flag(u.radius_capped);
  io.value(u.particles_per_sphere);
  io.vec(u.centres);
  io.vec(u.void_ratios);
  io.value(u.mean_void_ratio);
  io.value(u.max_relative_deviation);
  io.flag(u.pass);
}

}  // namespace

std::string encode_run_record(const RunRecord& r) {
  ByteWriter w;
  Put io{w};
  w.put(kRecordVersion);
  io.text(r.config_toml);
  io.text(r.stop_after);
  io.text(r.from_state);
  io.value(r.wall_clock_s);
  fields(io, r.cursor);
  w.put<std::uint64_t>(r.reports.size());
  for (const auto& rep : r.reports) report_fields(io, rep);
  w.put<std::uint64_t>(r.warnings.size());
  for (const auto& m : r.warnings) io.text(m);
  io.value(r.reference);
  io.value(r.history_bytes);
  io.value(r.fabric_bytes);
  io.value(r.history_rows);
  io.value(r.fabric_rows);
  io.flag(r.before_shear.has_value());
  if (r.before_shear) io.value(*r.before_shear);
  series_fields(io, r.shear);
  std::vector<engine::ParticleId> ids;
  std::vector<Vec3> x;
  for (const auto& [id, p] : r.shear_start) {
    ids.push_back(id);
    x.push_back(p);
  }
  io.vec(ids);
  io.vec(x);
  io.vec(r.snapshot_strains);
  io.flag(r.uniformity.has_value());
  if (r.uniformity) uniformity_fields(io, *r.uniformity);
  return w.bytes();
}

RunRecord decode_run_record(const std::string& bytes, const std::string& file) {
  ByteReader rd(bytes, fmt::format("checkpoint '{}'", file));
  Get io{rd};
  if (bytes.empty()) rd.fail("holds no run record (it is an engine state, not a run's checkpoint)");
  const auto version = rd.get<std::uint32_t>();
  if (version != kRecordVersion)
    rd.fail(fmt::format("has a run record of layout {}, this build reads layout {}", version,
                        kRecordVersion));
  RunRecord r;
  io.text(r.config_toml);
  io.text(r.stop_after);
  io.text(r.from_state);
  io.value(r.wall_clock_s);
  fields(io, r.cursor);
  auto count = [&](std::size_t max_bytes_each) {
    const auto n = rd.get<std::uint64_t>();
    if (n > rd.left() / max_bytes_each) rd.fail("is corrupt (a list runs past its end)");
    return static_cast<std::size_t>(n);
  };
  r.reports.resize(count(8));
  for (auto& rep : r.reports) report_fields(io, rep);
  r.warnings.resize(count(8));
  for (auto& m : r.warnings) io.text(m);
  io.value(r.reference);
  io.value(r.history_bytes);
  io.value(r.fabric_bytes);
  io.value(r.history_rows);
  io.value(r.fabric_rows);
  bool has = false;
  io.flag(has);
  if (has) {
    lab::SampleState st;
    io.value(st);
    r.before_shear = st;
  }
  series_fields(io, r.shear);
  std::vector<engine::ParticleId> ids;
  std::vector<Vec3> x;
  io.vec(ids);
  io.vec(x);
  if (ids.size() != x.size()) rd.fail("is corrupt (shear start positions and ids differ in number)");
  for (std::size_t k = 0; k < ids.size(); ++k) r.shear_start[ids[k]] = x[k];
  io.vec(r.snapshot_strains);
  io.flag(has);
  if (has) {
    measurements::UniformityCheck u;
    uniformity_fields(io, u);
    r.uniformity = std::move(u);
  }
  rd.expect_end();
  return r;
}

std::string write_run_checkpoint(const std::string& dir, const engine::Simulation& sim,
                                 const RunRecord& record) {
  const fs::path newest = fs::path(dir) / kCheckpointFile;
  const fs::path previous = fs::path(dir) / kPreviousCheckpointFile;
  std::error_code ec;
  if (fs::exists(newest, ec)) {
    fs::rename(newest, previous, ec);  // a kill from here on leaves the previous one complete
    if (ec)
      throw Error(fmt::format("cannot move {} to {}: {}", newest.string(), previous.string(),
                              ec.message()),
                  ErrorKind::io);
  }
  const std::string label =
      fmt::format("stage = \"{}\"\nrun_stage = \"{}\"\nstep = {}\n", kCheckpointStage,
                  record.cursor.stage, sim.step_count());
  sim.save(newest.string(), label, encode_run_record(record));
  return newest.string();
}

bool has_run_checkpoint(const std::string& dir) {
  std::error_code ec;
  return fs::exists(fs::path(dir) / kCheckpointFile, ec) ||
         fs::exists(fs::path(dir) / kPreviousCheckpointFile, ec);
}

RunCheckpoint read_run_checkpoint(const std::string& dir) {
  std::vector<std::string> refused;
  for (const char* name : {kCheckpointFile, kPreviousCheckpointFile}) {
    const fs::path file = fs::path(dir) / name;
    std::error_code ec;
    if (!fs::exists(file, ec)) continue;
    try {
      std::string data;
      engine::Simulation sim = engine::Simulation::restore(file.string(), nullptr, &data);
      RunRecord record = decode_run_record(data, file.string());
      return RunCheckpoint{std::move(sim), std::move(record), file.string(), std::move(refused)};
    } catch (const Error& e) {
      refused.push_back(e.what());
    }
  }
  if (refused.empty())
    throw Error(fmt::format("--resume {}: no checkpoint ({} or {}) in it: the run stopped before "
                            "its first; start it again (granlab run CONFIG --out {} --force)",
                            dir, kCheckpointFile, kPreviousCheckpointFile, dir));
  throw Error(fmt::format("--resume {}: no valid checkpoint: {}; the files are kept (remove the "
                          "folder, or run it again with --force, to start from the beginning)",
                          dir, fmt::join(refused, "; ")));
}

}  // namespace granlab::runs
