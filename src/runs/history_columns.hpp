#pragma once
// The columns of history.csv (docs/outputs.md, "history.csv"), each described once: its name,
// unit and kind, and how its value is taken from a row's measurement. The header and every row
// are made from this one table.

#include <span>
#include <string>
#include <vector>

#include "io/history_csv.hpp"
#include "lab/sample_state.hpp"

namespace granlab::runs {

// What one history row is made of: the stage it was measured in and the measurement.
struct HistoryRow {
  const std::string& stage;
  const lab::SampleState& state;
};

using HistoryColumn = io::ColumnOf<HistoryRow>;

// The columns in file order.
std::span<const HistoryColumn> history_columns();
// The header of history.csv and one row of it.
std::vector<io::Column> history_header();
std::vector<io::Cell> history_cells(const std::string& stage, const lab::SampleState& state);

}  // namespace granlab::runs
