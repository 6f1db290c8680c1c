#include "runs/run_outputs.hpp"

#include <algorithm>
#include <array>
#include <fmt/format.h>

#include "core/atomic_file.hpp"
#include "io/stage_names.hpp"
#include "lab/sample_state.hpp"
#include "measurements/fabric.hpp"

namespace granlab::runs {

namespace fs = std::filesystem;
using io::ColumnKind;
using namespace granlab::lab;  // the PSD and the sample's measurements

std::vector<io::Column> fabric_columns() {
  std::vector<io::Column> c{{"step", ColumnKind::integer}, "eps_1", {"plane", ColumnKind::text},
                            {"set", ColumnKind::text}, {"contacts", ColumnKind::integer}};
  for (std::size_t b = 0; b < measurements::kFabricBins; ++b)
    c.emplace_back(fmt::format("bin{:02}", b));
  return c;
}

// The contact-normal roses (docs/measurements.md, "Fabric") of the current state, 8 rows: x–z
// and x–y planes × all, sliding, rolling, twisting; contacts within 2 d_max of a wall left out.
void write_fabric_rows(io::HistoryWriter& out, const engine::Simulation& sim, double eps_1) {
  const auto& r = sim.particles().radius;
  const double d_max = 2.0 * *std::max_element(r.begin(), r.end());
  measurements::FabricOptions opt;
  opt.wall_exclusion_m = 2.0 * d_max;
  const auto fab = measurements::contact_fabric(contact_views(sim), wall_box(sim), opt);
  auto put = [&](const char* plane, const measurements::Rose& rose) {
    const std::pair<const char*, const std::array<double, measurements::kFabricBins>*> sets[] = {
        {"all", &rose.all}, {"sliding", &rose.sliding}, {"rolling", &rose.rolling},
        {"twisting", &rose.twisting}};
    for (const auto& [name, bins] : sets) {
      std::vector<io::Cell> row{sim.step_count(), eps_1, plane, name,
                                static_cast<long>(rose.contacts)};
      for (double v : *bins) row.emplace_back(v);
      out.row(row);
    }
  };
  put("xz", fab.xz);
  put("xy", fab.xy);
}

// psd.csv: the generated assembly's % finer by weight (Fig. 9) beside the prescribed curve.
void write_psd(const fs::path& file, const engine::Simulation& sim, const Psd& psd) {
  std::vector<double> d;
  for (double r : sim.particles().radius) d.push_back(2.0 * r);
  const double lo = *std::min_element(d.begin(), d.end());
  const double hi = *std::max_element(d.begin(), d.end());
  std::vector<double> sieves;
  for (int k = 0; k <= 50; ++k) sieves.push_back(lo + (hi - lo) * k / 50.0);
  const auto curve = percent_finer_curve(d, sieves);
  const auto g = gradation(d);
  std::string text = fmt::format("# D10 = {:.6g} m, D50 = {:.6g} m, D60 = {:.6g} m, Cu = {:.4f}\n",
                                 g.d10_m, g.d50_m, g.d60_m, g.cu);
  text += "diameter_m,percent_finer,percent_finer_prescribed\n";
  for (const auto& row : curve)
    text += fmt::format("{:.10g},{:.10g},{:.10g}\n", row.diameter_m, row.percent_finer,
                        psd_percent_finer(psd, row.diameter_m));
  write_file_atomic(file.string(), text);
}

void write_snapshot(const fs::path& dir, int index, double strain, const engine::Simulation& sim,
                    const std::map<engine::ParticleId, Vec3>& start, io::PvdCollection& pvd) {
  const auto& P = sim.particles();
  const std::size_t n = P.size();
  std::vector<Vec3> disp(n);
  std::vector<int> contacts(n, 0), sliding(n, 0);
  for (std::size_t k = 0; k < n; ++k) {
    auto it = start.find(P.id[k]);
    disp[k] = it == start.end() ? Vec3{} : P.x[k] - it->second;
  }
  sim.for_each_contact([&](const engine::ContactView& c) {
    ++contacts[c.index_i];
    if (c.sliding) ++sliding[c.index_i];
    if (!c.is_wall) {
      ++contacts[c.index_j];
      if (c.sliding) ++sliding[c.index_j];
    }
  });
  io::ParticleSnapshot s;
  s.position_m = P.x;
  s.velocity_m_s = P.v;
  s.displacement_m = disp;
  s.radius_m = P.radius;
  s.layer = P.layer;
  s.contacts = contacts;
  s.sliding_contacts = sliding;
  s.id = P.id;
  const std::string name = fmt::format("particles_{:03}.vtu", index);
  io::write_vtu((dir / name).string(), s);
  // The same as plain CSV, for the figure scripts (Figs. 10 and 13).
  std::string csv = "id,x,y,z,radius,layer,ux,uy,uz,contacts,sliding_contacts\n";
  for (std::size_t k = 0; k < n; ++k)
    csv += fmt::format("{},{:.9g},{:.9g},{:.9g},{:.9g},{},{:.6g},{:.6g},{:.6g},{},{}\n", P.id[k],
                       P.x[k].x, P.x[k].y, P.x[k].z, P.radius[k], P.layer[k], disp[k].x,
                       disp[k].y, disp[k].z, contacts[k], sliding[k]);
  write_file_atomic((dir / fmt::format("particles_{:03}.csv", index)).string(), csv);
  pvd.add(strain, "snapshots/" + name);
  const std::string box_name = fmt::format("box_{:03}.vtu", index);
  const auto b = wall_box(sim);
  io::write_box_vtu((dir / box_name).string(), b.lo, b.hi);
  pvd.add(strain, "snapshots/" + box_name, 1);
}

}  // namespace granlab::runs
