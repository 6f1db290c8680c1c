#include "io/csv_table.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fmt/format.h>
#include <fstream>
#include <sstream>

#include "core/error.hpp"
#include "io/input_file.hpp"

namespace granlab::io {

namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (true) {
    const auto comma = line.find(',', start);
    out.push_back(trim(line.substr(start, comma == std::string::npos ? comma : comma - start)));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ",") + x;
  return s;
}

}  // namespace

CsvTable read_numeric_csv(const std::string& path, const std::vector<std::string>& expected) {
  std::istringstream in(read_input_file(path, "CSV table", 1u << 30));
  CsvTable t;
  std::string line;
  long lineno = 0;
  bool have_header = false;
  while (std::getline(in, line)) {
    ++lineno;
    const std::string s = trim(line);
    if (s.empty() || s[0] == '#') continue;
    const auto cells = split(s);
    if (!have_header) {
      if (cells != expected)
        throw Error(fmt::format("{}:{}: header is '{}', expected '{}'", path, lineno, s,
                                join(expected)));
      t.columns = cells;
      have_header = true;
      continue;
    }
    if (cells.size() != expected.size())
      throw Error(fmt::format("{}:{}: {} columns, expected {} ({})", path, lineno, cells.size(),
                              expected.size(), join(expected)));
    std::vector<double> row;
    row.reserve(cells.size());
    for (std::size_t k = 0; k < cells.size(); ++k) {
      char* end = nullptr;
      errno = 0;
      const double v = std::strtod(cells[k].c_str(), &end);
      if (cells[k].empty() || *end != '\0' || errno == ERANGE || !std::isfinite(v))
        throw Error(fmt::format("{}:{}: column {} = '{}' is not a finite number", path, lineno,
                                expected[k], cells[k]));
      row.push_back(v);
    }
    t.rows.push_back(std::move(row));
  }
  if (!have_header)
    throw Error(fmt::format("{}: empty file, expected the header '{}'", path, join(expected)));
  return t;
}

}  // namespace granlab::io
