#pragma once
// Text CSV tables for the analyses: read a run's history.csv / fabric.csv / particles_NNN.csv
// (header row, then rows; '#' lines skipped; RFC 4180 quotes), and write the CSV behind each
// figure. Columns are looked up by name; numbers parse with strtod ("nan", "inf" accepted).

#include <cstddef>
#include <string>
#include <vector>

namespace granlab::analysis {

struct TextTable {
  std::string source;                         // file name, for error messages
  std::vector<std::string> columns;           // header
  std::vector<std::vector<std::string>> rows; // cells as text, one vector per row

  bool has(const std::string& column) const;
  std::size_t index(const std::string& column) const;  // throws granlab::Error if absent
  std::vector<double> numbers(const std::string& column) const;  // NaN for an empty cell
  std::vector<std::string> texts(const std::string& column) const;
};

// Throws granlab::Error naming the file (missing, empty, a row with the wrong cell count).
TextTable read_text_table(const std::string& path);

// The rows of `table` whose `column` equals `value` (e.g. stage == "shear").
TextTable select_rows(const TextTable& table, const std::string& column, const std::string& value);

// Writes a CSV file: header, then rows of cells already formatted. Throws on failure.
class CsvOut {
 public:
  CsvOut(std::string path, const std::vector<std::string>& header);
  void row(const std::vector<std::string>& cells);
  void close();  // writes the file (atomically)
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::size_t width_;
  std::string text_;
};

// Number formatting for the CSVs: 10 significant digits, "nan" for non-finite.
std::string num(double value);
// A CSV cell for text (quoted if needed).
std::string cell(const std::string& text);

}  // namespace granlab::analysis
