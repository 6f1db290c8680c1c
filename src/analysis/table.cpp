#include "analysis/table.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>

#include "core/error.hpp"
#include "core/atomic_file.hpp"

namespace granlab::analysis {

namespace {

std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> cells;
  std::string cur;
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        cur += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        cur += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      cells.push_back(cur);
      cur.clear();
    } else if (c != '\r') {
      cur += c;
    }
  }
  cells.push_back(cur);
  return cells;
}

}  // namespace

bool TextTable::has(const std::string& column) const {
  for (const auto& c : columns)
    if (c == column) return true;
  return false;
}

std::size_t TextTable::index(const std::string& column) const {
  for (std::size_t k = 0; k < columns.size(); ++k)
    if (columns[k] == column) return k;
  throw Error(fmt::format("{}: no column '{}'", source, column));
}

std::vector<double> TextTable::numbers(const std::string& column) const {
  const std::size_t k = index(column);
  std::vector<double> out;
  out.reserve(rows.size());
  for (const auto& r : rows) {
    const std::string& s = r[k];
    if (s.empty()) {
      out.push_back(std::numeric_limits<double>::quiet_NaN());
      continue;
    }
    char* end = nullptr;
    const double v = std::strtod(s.c_str(), &end);
    if (end == s.c_str())
      throw Error(fmt::format("{}: column '{}': '{}' is not a number", source, column, s));
    out.push_back(v);
  }
  return out;
}

std::vector<std::string> TextTable::texts(const std::string& column) const {
  const std::size_t k = index(column);
  std::vector<std::string> out;
  out.reserve(rows.size());
  for (const auto& r : rows) out.push_back(r[k]);
  return out;
}

TextTable read_text_table(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw Error(fmt::format("{}: cannot read the file", path));
  TextTable t;
  t.source = path;
  std::string line;
  long line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty() || line[0] == '#' || line == "\r") continue;
    auto cells = split_csv_line(line);
    if (t.columns.empty()) {
      t.columns = std::move(cells);
      continue;
    }
    if (cells.size() != t.columns.size())
      throw Error(fmt::format("{}:{}: {} cells, the header has {}", path, line_no, cells.size(),
                              t.columns.size()));
    t.rows.push_back(std::move(cells));
  }
  if (t.columns.empty()) throw Error(fmt::format("{}: empty file", path));
  return t;
}

TextTable select_rows(const TextTable& table, const std::string& column,
                      const std::string& value) {
  TextTable out;
  out.source = table.source;
  out.columns = table.columns;
  const std::size_t k = table.index(column);
  for (const auto& r : table.rows)
    if (r[k] == value) out.rows.push_back(r);
  return out;
}

CsvOut::CsvOut(std::string path, const std::vector<std::string>& header)
    : path_(std::move(path)), width_(header.size()) {
  row(header);
}

void CsvOut::row(const std::vector<std::string>& cells) {
  if (cells.size() != width_)
    throw Error(fmt::format("{}: internal: a row of {} cells for {} columns", path_, cells.size(),
                            width_));
  for (std::size_t k = 0; k < cells.size(); ++k) {
    if (k) text_ += ',';
    text_ += cells[k];
  }
  text_ += '\n';
}

void CsvOut::close() { write_file_atomic(path_, text_); }

std::string num(double value) {
  if (!std::isfinite(value)) return "nan";
  return fmt::format("{:.10g}", value);
}

std::string cell(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string q = "\"";
  for (char c : text) q += (c == '"') ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

}  // namespace granlab::analysis
