#include "analysis/fabric_rows.hpp"

#include <fmt/format.h>

#include <cmath>

namespace granlab::analysis {

std::vector<FabricRow> fabric_rows(const TextTable& t) {
  const auto step = t.numbers("step");
  const auto eps = t.numbers("eps_1");
  const auto plane = t.texts("plane");
  const auto set = t.texts("set");
  const auto contacts = t.numbers("contacts");
  std::vector<std::vector<double>> bins;
  for (std::size_t b = 0; b < kRoseBins; ++b) bins.push_back(t.numbers(fmt::format("bin{:02}", b)));
  std::vector<FabricRow> rows(t.rows.size());
  for (std::size_t k = 0; k < rows.size(); ++k) {
    rows[k].step = std::lround(step[k]);
    rows[k].eps_1 = eps[k];
    rows[k].plane = plane[k];
    rows[k].set = set[k];
    rows[k].contacts = contacts[k];
    for (std::size_t b = 0; b < kRoseBins; ++b) rows[k].bins[b] = bins[b][k];
  }
  return rows;
}

std::vector<FabricRow> read_fabric(const std::string& path) {
  return fabric_rows(read_text_table(path));
}

std::vector<FabricRow> fabric_at_strain(const std::vector<FabricRow>& rows, double eps_1) {
  std::vector<FabricRow> out;
  if (rows.empty()) return out;
  long best_step = rows.front().step;
  double best = std::abs(rows.front().eps_1 - eps_1);
  for (const auto& r : rows) {
    const double d = std::abs(r.eps_1 - eps_1);
    if (d < best) {  // strict: the earlier instant wins a tie
      best = d;
      best_step = r.step;
    }
  }
  for (const auto& r : rows)
    if (r.step == best_step) out.push_back(r);
  return out;
}

}  // namespace granlab::analysis
