#include <array>
#include "analysis/particles.hpp"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <regex>
#include <sstream>

#include "analysis/table.hpp"

namespace fs = std::filesystem;

namespace granlab::analysis {

std::vector<Particle> read_particles(const std::string& path) {
  const TextTable t = read_text_table(path);
  const auto id = t.numbers("id"), x = t.numbers("x"), y = t.numbers("y"), z = t.numbers("z"),
             r = t.numbers("radius"), layer = t.numbers("layer"), ux = t.numbers("ux"),
             uy = t.numbers("uy"), uz = t.numbers("uz");
  std::vector<Particle> out(id.size());
  for (std::size_t k = 0; k < out.size(); ++k) {
    out[k].id = std::lround(id[k]);
    out[k].x = {x[k], y[k], z[k]};
    out[k].radius_m = r[k];
    out[k].layer = static_cast<int>(std::lround(layer[k]));
    out[k].u = {ux[k], uy[k], uz[k]};
  }
  return out;
}

std::vector<Snapshot> list_snapshots(const std::string& run_dir) {
  std::vector<Snapshot> out;
  // strains from the .pvd: <DataSet timestep="..." ... file="snapshots/particles_NNN.vtu"/>
  std::vector<std::pair<std::string, double>> strain_of;
  std::ifstream pvd(fs::path(run_dir) / "snapshots.pvd");
  if (pvd) {
    std::stringstream ss;
    ss << pvd.rdbuf();
    const std::string text = ss.str();
    const std::regex ds(R"re(timestep="([^"]*)"[^>]*file="snapshots/(particles_[0-9]+)\.vtu")re");
    for (auto it = std::sregex_iterator(text.begin(), text.end(), ds); it != std::sregex_iterator();
         ++it)
      strain_of.emplace_back((*it)[2].str(), std::strtod((*it)[1].str().c_str(), nullptr));
  }
  for (int k = 0; k < 1000; ++k) {
    const std::string stem = fmt::format("particles_{:03}", k);
    const fs::path csv = fs::path(run_dir) / "snapshots" / (stem + ".csv");
    if (!fs::exists(csv)) break;
    Snapshot s;
    s.csv = csv.string();
    s.eps_1 = std::numeric_limits<double>::quiet_NaN();
    for (const auto& [name, strain] : strain_of)
      if (name == stem) s.eps_1 = strain;
    out.push_back(s);
  }
  return out;
}

Extent particle_extent(const std::vector<Particle>& particles) {
  const double inf = std::numeric_limits<double>::infinity();
  Extent e{{inf, inf, inf}, {-inf, -inf, -inf}};
  for (const auto& p : particles) {
    for (int a = 0; a < 3; ++a) {
      e.lo[a] = std::min(e.lo[a], p.x[a] - p.radius_m);
      e.hi[a] = std::max(e.hi[a], p.x[a] + p.radius_m);
    }
  }
  return e;
}

std::vector<SectionCircle> vertical_section(const std::vector<Particle>& particles,
                                            double y_plane_m) {
  std::vector<SectionCircle> out;
  for (const auto& p : particles) {
    const double dy = p.x.y - y_plane_m;
    if (std::abs(dy) >= p.radius_m) continue;
    out.push_back({p.id, p.x.x, p.x.z, std::sqrt(p.radius_m * p.radius_m - dy * dy), p.layer,
                   norm(p.u)});
  }
  return out;
}

namespace {
// Solve the 4×4 system M a = r by Gaussian elimination with partial pivoting (M is the normal
// matrix of the affine fit: symmetric, positive definite for particles spread in 3-D).
bool solve4(std::array<std::array<double, 5>, 4> m, std::array<double, 4>& a) {
  for (int c = 0; c < 4; ++c) {
    int p = c;
    for (int r = c + 1; r < 4; ++r)
      if (std::abs(m[r][c]) > std::abs(m[p][c])) p = r;
    if (m[p][c] == 0.0) return false;
    std::swap(m[p], m[c]);
    for (int r = c + 1; r < 4; ++r) {
      const double f = m[r][c] / m[c][c];
      for (int k = c; k < 5; ++k) m[r][k] -= f * m[c][k];
    }
  }
  for (int c = 3; c >= 0; --c) {
    double v = m[c][4];
    for (int k = c + 1; k < 4; ++k) v -= m[c][k] * a[k];
    a[c] = v / m[c][c];
  }
  return true;
}
}  // namespace

std::vector<Particle> non_affine(std::vector<Particle> particles) {
  if (particles.size() < 4) return particles;
  // Centre the coordinates for conditioning; basis (x', y', z', 1).
  Vec3 c;
  for (const auto& p : particles) c += p.x;
  c /= static_cast<double>(particles.size());
  std::array<std::array<double, 4>, 4> ata{};
  std::array<std::array<double, 4>, 3> atu{};
  for (const auto& p : particles) {
    const Vec3 d = p.x - c;
    const double b[4] = {d.x, d.y, d.z, 1.0};
    for (int i = 0; i < 4; ++i) {
      for (int j = 0; j < 4; ++j) ata[i][j] += b[i] * b[j];
      for (int k = 0; k < 3; ++k) atu[k][i] += b[i] * p.u[k];
    }
  }
  std::array<std::array<double, 4>, 3> coef{};  // per displacement component
  for (int k = 0; k < 3; ++k) {
    std::array<std::array<double, 5>, 4> m{};
    for (int i = 0; i < 4; ++i) {
      for (int j = 0; j < 4; ++j) m[i][j] = ata[i][j];
      m[i][4] = atu[k][i];
    }
    if (!solve4(m, coef[k])) return particles;  // degenerate (planar) set: leave u as it is
  }
  for (auto& p : particles) {
    const Vec3 d = p.x - c;
    for (int k = 0; k < 3; ++k)
      p.u[k] -= coef[k][0] * d.x + coef[k][1] * d.y + coef[k][2] * d.z + coef[k][3];
  }
  return particles;
}

}  // namespace granlab::analysis
