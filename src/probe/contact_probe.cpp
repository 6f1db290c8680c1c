#include "probe/contact_probe.hpp"

#include <filesystem>
#include <fmt/format.h>
#include <ostream>

#include "contact/motion.hpp"
#include "contact/params.hpp"
#include "core/error.hpp"
#include "io/csv_table.hpp"
#include "io/model_config.hpp"
#include "io/toml_section.hpp"

namespace granlab::probe {

contact::ContactParams ProbeSetup::params() const {
  return wall ? contact::sphere_wall_params(model, wall_model, r_i)
              : contact::sphere_sphere_params(model, r_i, r_j);
}

namespace {

// One recorded step: evaluates the law when touching, discards the history when open.
class ProbeRecorder {
 public:
  explicit ProbeRecorder(const ProbeSetup& s) : params_(s.params()) {}

  void step(long k, const contact::ContactMotion* motion, double u_n) {
    ProbeRow row;
    row.step = k;
    row.u_n = u_n;
    if (motion) {
      row.result = contact::evaluate(params_, state_, *motion);
      dissipated_ += row.result.dissipated;
      row.elastic = contact::elastic_energy(params_, state_, motion->u_n);
    } else {
      state_ = contact::ContactState{};  // the contact opened: its history is discarded
    }
    row.dissipated = dissipated_;
    rows_.push_back(row);
  }
  std::vector<ProbeRow> take() { return std::move(rows_); }

 private:
  contact::ContactParams params_;
  contact::ContactState state_;
  contact::Dissipation dissipated_;
  std::vector<ProbeRow> rows_;
};

}  // namespace

// The law is for small overlaps: as the engine's blow-up limit (engine/config.hpp,
// max_overlap_fraction), a path row whose overlap exceeds 0.3 of the smaller radius is refused
// (coincident centres included: the normal is then undefined).
namespace {
constexpr double kMaxOverlapFraction = 0.3;
void check_overlap(const ProbeSetup& setup, long row, double u_n) {
  const double r = setup.wall ? setup.r_i : std::min(setup.r_i, setup.r_j);
  if (u_n > kMaxOverlapFraction * r)
    throw Error(fmt::format("path row {}: overlap u_n = {:g} m is more than {:g} of the smaller "
                            "radius {:g} m; the law is for small overlaps",
                            row, u_n, kMaxOverlapFraction, r));
}
}  // namespace

std::vector<ProbeRow> run_frame(const ProbeSetup& setup, const std::vector<FrameIncrement>& path) {
  ProbeRecorder rec(setup);
  double u_n = 0.0;
  long k = 0;
  for (const FrameIncrement& inc : path) {
    u_n += inc.du_n;
    ++k;
    check_overlap(setup, k, u_n);
    if (u_n <= 0.0) {
      rec.step(k, nullptr, u_n);
      continue;
    }
    contact::ContactMotion m;
    m.n = Vec3{0, 0, 1};
    m.u_n = u_n;
    m.du_n = inc.du_n;
    m.du_s = Vec3{inc.du_s.x, inc.du_s.y, 0.0};
    m.dtheta = Vec3{inc.dtheta_r.x, inc.dtheta_r.y, inc.dtheta_t};
    m.dspin = 0.0;  // the frame is fixed
    m.arm_i = setup.wall ? setup.r_i - u_n : setup.r_i - 0.5 * u_n;
    m.arm_j = setup.wall ? 0.0 : setup.r_j - 0.5 * u_n;
    m.dt = setup.dt;
    rec.step(k, &m, u_n);
  }
  return rec.take();
}

std::vector<ProbeRow> run_kinematic(const ProbeSetup& setup,
                                    const std::vector<KinematicStep>& path) {
  ProbeRecorder rec(setup);
  long k = 0;
  const Vec3 wall_normal{0, 0, 1};
  for (const KinematicStep& st : path) {
    ++k;
    std::optional<contact::ContactMotion> m;
    const double u_n = setup.wall ? setup.r_i - dot(st.i.x - st.j.x, wall_normal)
                                  : setup.r_i + setup.r_j - norm(st.i.x - st.j.x);
    check_overlap(setup, k, u_n);
    if (setup.wall) {
      if (!(st.j.w == Vec3{}))
        throw Error(fmt::format("path row {}: the wall cannot spin: wx_j, wy_j, wz_j must be 0",
                                k));
      m = contact::sphere_wall_motion(st.i.x, st.i.v, st.i.w, setup.r_i, st.j.x, wall_normal,
                                      st.j.v, setup.dt);
    } else {
      m = contact::sphere_sphere_motion(st.i.x - st.j.x, st.i.v, st.i.w, setup.r_i, st.j.v,
                                        st.j.w, setup.r_j, setup.dt);
    }
    rec.step(k, m ? &*m : nullptr, u_n);
  }
  return rec.take();
}

namespace {

void write_energies(std::ostream& out, const ProbeRow& r) {
  out << fmt::format(",{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g}",
                     r.elastic.E_n, r.elastic.E_s, r.elastic.E_r,
                     r.elastic.E_t, r.dissipated.D_s, r.dissipated.D_r,
                     r.dissipated.D_t);
}

}  // namespace

void write_frame_csv(std::ostream& out, const std::vector<ProbeRow>& rows) {
  out << "step,u_n,F_n,F_sx,F_sy,M_rx,M_ry,M_t,E_n,E_s,E_r,E_t,D_s,D_r,D_t,sliding,rolling,"
         "twisting\n";
  for (const ProbeRow& r : rows) {
    const auto& c = r.result;
    out << fmt::format("{},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g}", r.step,
                       r.u_n, c.F_n, c.F_s.x, c.F_s.y, c.M_r.x, c.M_r.y, c.M_t);
    write_energies(out, r);
    out << fmt::format(",{},{},{}\n", int(c.sliding), int(c.rolling), int(c.twisting));
  }
}

void write_kinematic_csv(std::ostream& out, const std::vector<ProbeRow>& rows) {
  out << "step,u_n,F_x,F_y,F_z,T_x,T_y,T_z,E_n,E_s,E_r,E_t,D_s,D_r,D_t\n";
  for (const ProbeRow& r : rows) {
    const auto& c = r.result;
    out << fmt::format("{},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g}", r.step,
                       r.u_n, c.force_i.x, c.force_i.y, c.force_i.z, c.torque_i.x, c.torque_i.y,
                       c.torque_i.z);
    write_energies(out, r);
    out << "\n";
  }
}

std::vector<FrameIncrement> read_frame_path(const std::string& file) {
  const auto t = io::read_numeric_csv(
      file, {"du_n", "du_sx", "du_sy", "dtheta_rx", "dtheta_ry", "dtheta_t"});
  std::vector<FrameIncrement> path;
  path.reserve(t.rows.size());
  for (const auto& r : t.rows)
    path.push_back(FrameIncrement{r[0], Vec3{r[1], r[2], 0.0}, Vec3{r[3], r[4], 0.0}, r[5]});
  return path;
}

std::vector<KinematicStep> read_kinematic_path(const std::string& file) {
  const auto t = io::read_numeric_csv(
      file, {"x_i", "y_i", "z_i", "vx_i", "vy_i", "vz_i", "wx_i", "wy_i", "wz_i", "x_j", "y_j",
             "z_j", "vx_j", "vy_j", "vz_j", "wx_j", "wy_j", "wz_j"});
  std::vector<KinematicStep> path;
  path.reserve(t.rows.size());
  for (const auto& r : t.rows) {
    KinematicStep s;
    s.i = BodyState{{r[0], r[1], r[2]}, {r[3], r[4], r[5]}, {r[6], r[7], r[8]}};
    s.j = BodyState{{r[9], r[10], r[11]}, {r[12], r[13], r[14]}, {r[15], r[16], r[17]}};
    path.push_back(s);
  }
  return path;
}

ProbeCase read_probe_case(const std::string& case_file) {
  const toml::table root = io::parse_toml_file(case_file);
  io::TomlSection t(root, "", case_file);
  ProbeCase c;
  const std::string mode = t.string("mode", "frame", {"frame", "kinematic"});
  c.mode = mode == "frame" ? ProbeMode::frame : ProbeMode::kinematic;
  c.setup.dt = t.number("dt", 1.0e-2, io::positive());
  if (!t.has("path")) t.fail("path", "is missing: give the loading path CSV file");
  const std::string path = t.string("path", "");
  const std::filesystem::path base = std::filesystem::path(case_file).parent_path();
  c.path_file = (base / path).string();
  io::TomlSection model = t.table("model");
  c.setup.model = io::read_model(model);
  io::TomlSection pair = t.table("pair");
  c.setup.r_i = pair.number("r_i", 1.0e-4, io::positive());
  c.setup.wall = pair.boolean("wall", false);
  if (c.setup.wall && pair.has("r_j"))
    pair.fail("r_j", "is given together with wall = true: give one or the other");
  c.setup.r_j = pair.number("r_j", c.setup.r_i, io::positive());
  pair.finish();
  io::TomlSection wall = t.table("wall");
  c.setup.wall_model = io::read_wall_model(wall);
  t.finish();
  return c;
}

}  // namespace granlab::probe
