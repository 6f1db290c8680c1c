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

}  // namespace granlab::analysis
