#pragma once
// HistoryWriter: a CSV time history (one header row of column names, then one row per call),
// flushed after every row so that a crash keeps the rows written so far.
//
// Each column has a kind: real (printed "{:.10g}"; nan/inf print as nan/inf), integer (printed
// exactly, never with an exponent) or text (printed as is, quoted per RFC 4180 if it holds a
// comma, a quote or a line break). A row is a list of Cells; a Cell holds a double, an integer
// or a string, and must suit its column: a real column takes a double or an integer; an
// integer column takes an integer, or a double with an integral value; a text column takes a
// string. Anything else throws granlab::Error naming the file and column.

#include <cstdint>
#include <cstdio>
#include <initializer_list>
#include <span>
#include <string>
#include <variant>
#include <vector>

namespace granlab::io {

enum class ColumnKind { real, integer, text };

struct Column {
  std::string name;
  ColumnKind kind = ColumnKind::real;

  Column(std::string name_, ColumnKind kind_ = ColumnKind::real)
      : name(std::move(name_)), kind(kind_) {}
  Column(const char* name_, ColumnKind kind_ = ColumnKind::real) : name(name_), kind(kind_) {}
};

// One value of a row. Implicit from double, any integer type, const char* and std::string,
// so a row can be written as {step, time_s, "shear", eps_1, ...}.
struct Cell {
  std::variant<double, long long, std::string> value;

  Cell(double v) : value(v) {}
  Cell(int v) : value(static_cast<long long>(v)) {}
  Cell(long v) : value(static_cast<long long>(v)) {}
  Cell(long long v) : value(v) {}
  Cell(unsigned v) : value(static_cast<long long>(v)) {}
  Cell(unsigned long v);       // throws granlab::Error above the long long range
  Cell(unsigned long long v);  // idem
  Cell(const char* v) : value(std::string(v == nullptr ? "" : v)) {}
  Cell(std::string v) : value(std::move(v)) {}
};

// A column described once: its name, unit and kind, and how a row of type Row gives its value.
// A table of these makes both the header (columns_of) and every row (cells_of), so a name and
// its value cannot be matched by position in two separate lists.
template <class Row>
struct ColumnOf {
  const char* name;
  const char* unit;  // as the docs write it ("–": dimensionless)
  ColumnKind kind;
  Cell (*value)(const Row&);
};

template <class Row>
std::vector<Column> columns_of(std::span<const ColumnOf<Row>> table) {
  std::vector<Column> out;
  out.reserve(table.size());
  for (const auto& c : table) out.emplace_back(c.name, c.kind);
  return out;
}

template <class Row>
std::vector<Cell> cells_of(std::span<const ColumnOf<Row>> table, const Row& row) {
  std::vector<Cell> out;
  out.reserve(table.size());
  for (const auto& c : table) out.push_back(c.value(row));
  return out;
}

class HistoryWriter {
 public:
  // Create `path` and write the header. Column names must be non-empty, unique, without
  // comma, quote or line break. An existing file is an error unless `overwrite`. Errors throw
  // granlab::Error naming the path.
  HistoryWriter(const std::string& path, std::vector<Column> columns, bool overwrite = false);
  // Continue an existing history whose first `bytes` bytes are its header and `rows` rows (a
  // run resumed from its checkpoint, runs/run_record.hpp): the file is cut back to that
  // length (rows written after the checkpoint go) and appended to. Throws granlab::Error
  // naming the path when it is shorter or its header is not this one.
  struct ContinueAt {
    std::uint64_t bytes = 0;
    long rows = 0;
  };
  HistoryWriter(const std::string& path, std::vector<Column> columns, ContinueAt at);
  ~HistoryWriter();
  HistoryWriter(const HistoryWriter&) = delete;
  HistoryWriter& operator=(const HistoryWriter&) = delete;
  HistoryWriter(HistoryWriter&& other) noexcept;
  HistoryWriter& operator=(HistoryWriter&& other) noexcept;

  // Append one row (exactly one cell per column) and flush it to the file.
  void row(std::span<const Cell> cells);
  void row(std::initializer_list<Cell> cells) {
    row(std::span<const Cell>(cells.begin(), cells.size()));
  }

  // Close the file now (the destructor closes it too, silently); errors throw.
  void close();

  const std::string& path() const { return path_; }
  const std::vector<Column>& columns() const { return columns_; }
  long rows_written() const { return rows_; }
  std::uint64_t bytes_written() const { return bytes_; }  // the header included

 private:
  std::string path_;
  std::vector<Column> columns_;
  std::FILE* file_ = nullptr;
  long rows_ = 0;
  std::uint64_t bytes_ = 0;
};

}  // namespace granlab::io
