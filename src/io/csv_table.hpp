#pragma once
// Numeric CSV tables: a header row of column names, then rows of numbers.

#include <string>
#include <vector>

namespace granlab::io {

struct CsvTable {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
};

// Read a numeric CSV file whose header must be exactly `expected` (in that order). Blank lines
// and lines starting with '#' are skipped. Errors (missing file, wrong header, a row with the
// wrong number of columns, a non-number) name the file and line.
CsvTable read_numeric_csv(const std::string& path, const std::vector<std::string>& expected);

}  // namespace granlab::io
