#include "io/history_csv.hpp"

#include <fmt/format.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <set>
#include <utility>

#include "core/error.hpp"

namespace granlab::io {

namespace {

long long checked_unsigned(unsigned long long v) {
  if (!std::in_range<long long>(v))
    throw Error(fmt::format("history cell: integer {} is above the 64-bit signed range", v));
  return static_cast<long long>(v);
}

std::string csv_text(const std::string& s) {
  if (s.find_first_of(",\"\r\n") == std::string::npos) return s;
  std::string out = "\"";
  for (const char ch : s) {
    if (ch == '"') out += '"';
    out += ch;
  }
  out += '"';
  return out;
}

const char* kind_name(ColumnKind k) {
  switch (k) {
    case ColumnKind::real:
      return "real";
    case ColumnKind::integer:
      return "integer";
    case ColumnKind::text:
      return "text";
  }
  return "?";
}

// 2^63 as a double: integral doubles in [-2^63, 2^63) convert to long long exactly.
constexpr double two_pow_63 = 9223372036854775808.0;

}  // namespace

Cell::Cell(unsigned long v) : value(checked_unsigned(v)) {}
Cell::Cell(unsigned long long v) : value(checked_unsigned(v)) {}

namespace {

// The header line of `columns` (checked: non-empty, unique names without comma, quote or
// line break).
std::string header_line(const std::string& path, const std::vector<Column>& columns) {
  if (columns.empty()) throw Error(fmt::format("{}: a history needs at least one column", path));
  std::set<std::string> seen;
  std::string header;
  for (const auto& c : columns) {
    if (c.name.empty() || c.name.find_first_of(",\"\r\n") != std::string::npos)
      throw Error(
          fmt::format("{}: column name '{}' must be non-empty, without comma, quote or "
                      "line break",
                      path, c.name));
    if (!seen.insert(c.name).second)
      throw Error(fmt::format("{}: column '{}' appears twice", path, c.name));
    header += (header.empty() ? "" : ",") + c.name;
  }
  return header + '\n';
}

}  // namespace

HistoryWriter::HistoryWriter(const std::string& path, std::vector<Column> columns, ContinueAt at)
    : path_(path), columns_(std::move(columns)), rows_(at.rows), bytes_(at.bytes) {
  const std::string header = header_line(path, columns_);
  std::error_code ec;
  const auto size = std::filesystem::file_size(path, ec);
  if (ec) throw Error(fmt::format("{}: cannot continue the history: {}", path, ec.message()));
  if (size < at.bytes || at.bytes < header.size())
    throw Error(fmt::format("{}: cannot continue the history: it has {} bytes, its checkpoint "
                            "says {}",
                            path, size, at.bytes));
  file_ = std::fopen(path.c_str(), "r+");
  if (file_ == nullptr)
    throw Error(fmt::format("{}: cannot open the file: {}", path, std::strerror(errno)));
  std::string head(header.size(), '\0');
  if (std::fread(head.data(), 1, head.size(), file_) != head.size() || head != header)
    throw Error(fmt::format("{}: cannot continue the history: its header is not this run's", path));
  std::fclose(file_);
  file_ = nullptr;
  std::filesystem::resize_file(path, at.bytes, ec);
  if (ec) throw Error(fmt::format("{}: cannot cut the history back: {}", path, ec.message()));
  file_ = std::fopen(path.c_str(), "a");
  if (file_ == nullptr)
    throw Error(fmt::format("{}: cannot open the file: {}", path, std::strerror(errno)));
}

HistoryWriter::HistoryWriter(const std::string& path, std::vector<Column> columns, bool overwrite)
    : path_(path), columns_(std::move(columns)) {
  const std::string header = header_line(path, columns_);
  // "x" (C11, glibc): fail if the file exists, atomically with its creation.
  file_ = std::fopen(path.c_str(), overwrite ? "w" : "wx");
  if (file_ == nullptr) {
    const int err = errno;
    if (err == EEXIST)
      throw Error(fmt::format("{}: the file exists already; refusing to overwrite it", path));
    throw Error(fmt::format("{}: cannot create the file: {}", path, std::strerror(err)));
  }
  if (std::fputs(header.c_str(), file_) < 0 || std::fflush(file_) != 0)
    throw Error(fmt::format("{}: writing the header failed", path));
  bytes_ = header.size();
}

HistoryWriter::~HistoryWriter() {
  if (file_ != nullptr) std::fclose(file_);
}

HistoryWriter::HistoryWriter(HistoryWriter&& other) noexcept
    : path_(std::move(other.path_)),
      columns_(std::move(other.columns_)),
      file_(std::exchange(other.file_, nullptr)),
      rows_(other.rows_),
      bytes_(other.bytes_) {}

HistoryWriter& HistoryWriter::operator=(HistoryWriter&& other) noexcept {
  if (this != &other) {
    if (file_ != nullptr) std::fclose(file_);
    path_ = std::move(other.path_);
    columns_ = std::move(other.columns_);
    file_ = std::exchange(other.file_, nullptr);
    rows_ = other.rows_;
    bytes_ = other.bytes_;
  }
  return *this;
}

void HistoryWriter::row(std::span<const Cell> cells) {
  if (file_ == nullptr) throw Error(fmt::format("{}: the history file is closed", path_));
  if (cells.size() != columns_.size())
    throw Error(fmt::format("{}: a row of {} cells, expected {} (one per column)", path_,
                            cells.size(), columns_.size()));
  std::string line;
  for (std::size_t k = 0; k < cells.size(); ++k) {
    const Column& col = columns_[k];
    const auto bad = [&](const char* what) {
      return Error(fmt::format("{}: column '{}' ({}) cannot take {}", path_, col.name,
                               kind_name(col.kind), what));
    };
    if (k > 0) line += ',';
    const auto& v = cells[k].value;
    switch (col.kind) {
      case ColumnKind::real:
        if (const auto* d = std::get_if<double>(&v))
          line += fmt::format("{:.10g}", *d);
        else if (const auto* i = std::get_if<long long>(&v))
          line += fmt::format("{}", *i);
        else
          throw bad("a text cell");
        break;
      case ColumnKind::integer:
        if (const auto* i = std::get_if<long long>(&v)) {
          line += fmt::format("{}", *i);
        } else if (const auto* d = std::get_if<double>(&v)) {
          if (!std::isfinite(*d) || std::trunc(*d) != *d || *d < -two_pow_63 || *d >= two_pow_63)
            throw bad(fmt::format("the non-integral value {}", *d).c_str());
          line += fmt::format("{}", static_cast<long long>(*d));
        } else {
          throw bad("a text cell");
        }
        break;
      case ColumnKind::text:
        if (const auto* s = std::get_if<std::string>(&v))
          line += csv_text(*s);
        else
          throw bad("a number");
        break;
    }
  }
  line += '\n';
  if (std::fwrite(line.data(), 1, line.size(), file_) != line.size() || std::fflush(file_) != 0)
    throw Error(fmt::format("{}: writing row {} failed (disk full?)", path_, rows_ + 1));
  ++rows_;
  bytes_ += line.size();
}

void HistoryWriter::close() {
  if (file_ == nullptr) return;
  std::FILE* f = std::exchange(file_, nullptr);
  if (std::fclose(f) != 0) throw Error(fmt::format("{}: closing the file failed", path_));
}

}  // namespace granlab::io
