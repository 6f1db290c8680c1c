#pragma once
// Contact-normal fabric of a run (docs/figures.md, "Fabric at peak"; paper Fig. 15): the rows of
// fabric.csv (docs/outputs.md: step, eps_1, plane xz|xy, set all|sliding|rolling|twisting,
// contacts, bin00..bin71 — 5° bins of the symmetric rose, fractions of all counted contacts),
// and the selection of the rows at a chosen axial strain (e.g. the peak).

#include <array>
#include <string>
#include <vector>

#include "analysis/table.hpp"

namespace granlab::analysis {

inline constexpr std::size_t kRoseBins = 72;  // 5° bins over 0–360°

struct FabricRow {
  long step = 0;
  double eps_1 = 0.0;   // axial strain [-]
  std::string plane;    // "xz" or "xy"
  std::string set;      // "all", "sliding", "rolling", "twisting"
  double contacts = 0;  // contacts counted in the plane
  std::array<double, kRoseBins> bins{};  // fractions of all counted contacts
};

std::vector<FabricRow> fabric_rows(const TextTable& table);
std::vector<FabricRow> read_fabric(const std::string& path);

// The rows of the output instant whose ε1 is nearest `eps_1` (ties: the earlier instant). Empty
// if `rows` is empty.
std::vector<FabricRow> fabric_at_strain(const std::vector<FabricRow>& rows, double eps_1);

}  // namespace granlab::analysis
