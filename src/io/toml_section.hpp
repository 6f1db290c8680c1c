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

// Documentation of a key: its unit and a one-line meaning.
struct KeyDoc {
  std::string unit;  // "Pa", "m", "-", ... ("" for flags and names)
  std::string text;  // what the key means
};

// Every key read, with the value in force (given or default), in reading order: the resolved
// config. Written back as TOML (config.resolved.toml, --print-defaults) or as Markdown.
struct ConfigEntry {
  std::string table;    // dotted table name ("" = root)
  std::string key;
  std::string value;    // as a TOML literal
  std::string allowed;  // e.g. "> 0", "one of \"ctc\", \"psc\""
  KeyDoc doc;
};
class ConfigLog {
 public:
  void add(ConfigEntry e);
  const std::vector<ConfigEntry>& entries() const { return entries_; }
  // TOML with each key's unit, meaning and allowed values as a comment.
  std::string to_toml(const std::string& heading) const;
  // A Markdown table per TOML table: key, default, unit, allowed, meaning.
  std::string to_markdown() const;

 private:
  std::vector<ConfigEntry> entries_;
};

class TomlSection {
 public:
  // `path` is the dotted name of the table ("" for the root); `file` names the source. With a
  // log, every key read is recorded with its resolved value.
  TomlSection(const toml::table& table, std::string path, std::string file,
              ConfigLog* log = nullptr);

  bool has(std::string_view key) const;
  double number(std::string_view key, double fallback, const Range& allowed,
                const KeyDoc& doc = {});
  long integer(std::string_view key, long fallback, long lo, long hi, const KeyDoc& doc = {});
  bool boolean(std::string_view key, bool fallback, const KeyDoc& doc = {});
  std::string string(std::string_view key, const std::string& fallback,
                     const std::vector<std::string>& allowed = {}, const KeyDoc& doc = {});
  std::vector<double> number_list(std::string_view key, const std::vector<double>& fallback,
                                  const Range& allowed, const KeyDoc& doc = {});
  // A sub-table (absent → an empty table, so that defaults apply).
  TomlSection table(std::string_view key);
  // Refuse any key of this table that was not read.
  void finish() const;

  std::string key_name(std::string_view key) const;  // dotted full name
  const std::string& file() const { return file_; }
  [[noreturn]] void fail(std::string_view key, const std::string& what) const;

 private:
  const toml::node* lookup(std::string_view key);
  void record(std::string_view key, std::string value, std::string allowed, const KeyDoc& doc);
  const toml::table* table_;
  std::string path_;
  std::string file_;
  ConfigLog* log_ = nullptr;
  std::set<std::string, std::less<>> used_;
  static const toml::table& empty_table();
};

// Parse a TOML file; a syntax error or a missing file becomes a granlab::Error.
toml::table parse_toml_file(const std::string& path);
toml::table parse_toml_string(std::string_view text, const std::string& name);

}  // namespace granlab::io
