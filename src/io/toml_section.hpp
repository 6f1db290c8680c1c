#pragma once
// Strict reading of one TOML table: every key is looked up with its default and allowed
// range; values of the wrong type or out of range, and keys nobody asked for, are refused
// with a one-line granlab::Error naming the file, the key, the value and what is allowed.

#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include <toml++/toml.h>

namespace granlab::io {

// An allowed interval for a number, with its description for messages ("> 0", "in [0, 1]").
struct Range {
  double lo = -1e308, hi = 1e308;
  bool lo_open = false, hi_open = false;
  bool contains(double v) const;
  std::string describe() const;
};
Range any_number();
Range positive();       // > 0
Range non_negative();   // >= 0
Range closed(double lo, double hi);     // [lo, hi]
Range above(double lo);                 // > lo
Range from_up_to(double lo, double hi, bool hi_open);  // [lo, hi) or [lo, hi]

class TomlSection {
 public:
  // `path` is the dotted name of the table ("" for the root); `file` names the source.
  TomlSection(const toml::table& table, std::string path, std::string file);

  bool has(std::string_view key) const;
  double number(std::string_view key, double fallback, const Range& allowed);
  long integer(std::string_view key, long fallback, long lo, long hi);
  bool boolean(std::string_view key, bool fallback);
  std::string string(std::string_view key, const std::string& fallback,
                     const std::vector<std::string>& allowed = {});
  std::vector<double> number_list(std::string_view key, const std::vector<double>& fallback,
                                  const Range& allowed);
  // A sub-table (absent → an empty table, so that defaults apply).
  TomlSection table(std::string_view key);
  // Refuse any key of this table that was not read.
  void finish() const;

  std::string key_name(std::string_view key) const;  // dotted full name
  const std::string& file() const { return file_; }
  [[noreturn]] void fail(std::string_view key, const std::string& what) const;

 private:
  const toml::node* lookup(std::string_view key);
  const toml::table* table_;
  std::string path_;
  std::string file_;
  std::set<std::string, std::less<>> used_;
  static const toml::table& empty_table();
};

// Parse a TOML file; a syntax error or a missing file becomes a granlab::Error.
toml::table parse_toml_file(const std::string& path);
toml::table parse_toml_string(std::string_view text, const std::string& name);

}  // namespace granlab::io
