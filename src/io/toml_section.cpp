#include "io/toml_section.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fmt/format.h>
#include <sstream>

#include "core/error.hpp"
#include "io/input_file.hpp"

namespace granlab::io {

bool Range::contains(double v) const {
  if (!std::isfinite(v)) return false;
  if (lo_open ? !(v > lo) : !(v >= lo)) return false;
  if (hi_open ? !(v < hi) : !(v <= hi)) return false;
  return true;
}

std::string Range::describe() const {
  const bool has_lo = lo > -1e308, has_hi = hi < 1e308;
  if (has_lo && has_hi)
    return fmt::format("in {}{:g}, {:g}{}", lo_open ? "(" : "[", lo, hi, hi_open ? ")" : "]");
  if (has_lo) return fmt::format("{} {:g}", lo_open ? ">" : ">=", lo);
  if (has_hi) return fmt::format("{} {:g}", hi_open ? "<" : "<=", hi);
  return "a finite number";
}

Range any_number() { return {}; }
Range positive() { return Range{0.0, 1e308, true, false}; }
Range non_negative() { return Range{0.0, 1e308, false, false}; }
Range closed(double lo, double hi) { return Range{lo, hi, false, false}; }
Range above(double lo) { return Range{lo, 1e308, true, false}; }
Range from_up_to(double lo, double hi, bool hi_open) { return Range{lo, hi, false, hi_open}; }

const toml::table& TomlSection::empty_table() {
  static const toml::table empty;
  return empty;
}

TomlSection::TomlSection(const toml::table& table, std::string path, std::string file,
                         ConfigLog* log)
    : table_(&table), path_(std::move(path)), file_(std::move(file)), log_(log) {}

void TomlSection::record(std::string_view key, std::string value, std::string allowed,
                         const KeyDoc& doc) {
  if (log_) log_->add(ConfigEntry{path_, std::string(key), std::move(value), std::move(allowed), doc});
}

namespace {
std::string toml_number(double v) {
  std::string s = fmt::format("{:.17g}", v);
  // shortest form that reads back exactly
  for (int prec = 1; prec <= 17; ++prec) {
    std::string t = fmt::format("{:.{}g}", v, prec);
    if (std::strtod(t.c_str(), nullptr) == v) {
      s = t;
      break;
    }
  }
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";  // keep it a TOML float
  return s;
}
// A TOML basic string: quotes, backslashes and every control character escaped, so that any
// value reads back as itself (a title with a newline stays one line).
std::string toml_string(const std::string& v) {
  std::string out = "\"";
  for (const char c : v) {
    const auto u = static_cast<unsigned char>(c);
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      case '\r': out += "\\r"; break;
      default:
        if (u < 0x20 || u == 0x7f) out += fmt::format("\\u{:04X}", u);
        else out += c;
    }
  }
  return out + "\"";
}
}  // namespace

void ConfigLog::add(ConfigEntry e) {
  for (auto& old : entries_)
    if (old.table == e.table && old.key == e.key) {
      old = std::move(e);
      return;
    }
  entries_.push_back(std::move(e));
}

std::string ConfigLog::to_toml(const std::string& heading) const {
  std::string out;
  for (std::size_t a = 0, b = 0; a < heading.size(); a = b + 1) {
    b = heading.find('\n', a);
    if (b == std::string::npos) b = heading.size();
    out += "# " + heading.substr(a, b - a) + "\n";
  }
  // root keys first, then each table in order of first appearance
  std::vector<std::string> tables{""};
  for (const auto& e : entries_)
    if (std::find(tables.begin(), tables.end(), e.table) == tables.end()) tables.push_back(e.table);
  for (const auto& t : tables) {
    bool any = false;
    for (const auto& e : entries_) {
      if (e.table != t) continue;
      if (!any && !t.empty()) out += "\n[" + t + "]\n";
      any = true;
      std::string line = e.key + " = " + e.value;
      std::string comment = e.doc.text;
      if (!e.doc.unit.empty()) comment = "[" + e.doc.unit + "] " + comment;
      if (!e.allowed.empty()) comment += " (" + e.allowed + ")";
      if (!comment.empty()) line += std::string(line.size() < 34 ? 34 - line.size() : 1, ' ') + "# " + comment;
      out += line + "\n";
    }
  }
  return out;
}

std::string ConfigLog::to_markdown() const {
  std::string out;
  std::string current = "\x01";
  for (const auto& e : entries_) {
    if (e.table != current) {
      current = e.table;
      out += "\n### " + (e.table.empty() ? std::string("(top level)") : "[" + e.table + "]") +
             "\n\n| key | default | unit | allowed | meaning |\n|---|---|---|---|---|\n";
    }
    out += fmt::format("| `{}` | `{}` | {} | {} | {} |\n", e.key, e.value, e.doc.unit,
                       e.allowed, e.doc.text);
  }
  return out;
}

std::string TomlSection::key_name(std::string_view key) const {
  return path_.empty() ? std::string(key) : path_ + "." + std::string(key);
}

void TomlSection::fail(std::string_view key, const std::string& what) const {
  throw Error(fmt::format("{}: {} {}", file_, key_name(key), what));
}

bool TomlSection::has(std::string_view key) const { return table_->contains(key); }

const toml::node* TomlSection::lookup(std::string_view key) {
  used_.emplace(key);
  return table_->get(key);
}

namespace {
std::string show(const toml::node& n) {
  std::ostringstream s;
  if (n.is_string()) {
    s << '"' << *n.value<std::string>() << '"';
  } else if (n.is_table()) {
    s << "(a table)";
  } else if (n.is_array()) {
    s << "(an array)";
  } else {
    n.visit([&s](auto&& v) { s << v; });
  }
  return s.str();
}
}  // namespace

double TomlSection::number(std::string_view key, double fallback, const Range& allowed,
                           const KeyDoc& doc) {
  const toml::node* n = lookup(key);
  double v = fallback;
  if (n) {
    if (!n->is_number())
      fail(key, fmt::format("= {}: must be a number ({})", show(*n), allowed.describe()));
    v = *n->value<double>();
    if (!allowed.contains(v)) fail(key, fmt::format("= {}: must be {}", show(*n), allowed.describe()));
  }
  record(key, toml_number(v), allowed.describe(), doc);
  return v;
}

long TomlSection::integer(std::string_view key, long fallback, long lo, long hi,
                          const KeyDoc& doc) {
  const toml::node* n = lookup(key);
  long v = fallback;
  if (n) {
    if (!n->is_integer())
      fail(key, fmt::format("= {}: must be a whole number in [{}, {}]", show(*n), lo, hi));
    v = static_cast<long>(*n->value<int64_t>());
    if (v < lo || v > hi) fail(key, fmt::format("= {}: must be in [{}, {}]", v, lo, hi));
  }
  record(key, std::to_string(v), fmt::format("whole number in [{}, {}]", lo, hi), doc);
  return v;
}

bool TomlSection::boolean(std::string_view key, bool fallback, const KeyDoc& doc) {
  const toml::node* n = lookup(key);
  bool v = fallback;
  if (n) {
    if (!n->is_boolean()) fail(key, fmt::format("= {}: must be true or false", show(*n)));
    v = *n->value<bool>();
  }
  record(key, v ? "true" : "false", "true or false", doc);
  return v;
}

std::string TomlSection::string(std::string_view key, const std::string& fallback,
                                const std::vector<std::string>& allowed, const KeyDoc& doc) {
  const toml::node* n = lookup(key);
  std::string choices;
  for (const auto& a : allowed) choices += (choices.empty() ? "\"" : ", \"") + a + "\"";
  if (!n) {
    record(key, toml_string(fallback), allowed.empty() ? "" : "one of " + choices, doc);
    return fallback;
  }
  if (!n->is_string())
    fail(key, fmt::format("= {}: must be a string{}", show(*n),
                          allowed.empty() ? "" : " (one of " + choices + ")"));
  std::string v = *n->value<std::string>();
  if (!allowed.empty()) {
    bool ok = false;
    for (const auto& a : allowed) ok = ok || (a == v);
    if (!ok) fail(key, fmt::format("= \"{}\": must be one of {}", v, choices));
  }
  record(key, toml_string(v), allowed.empty() ? "" : "one of " + choices, doc);
  return v;
}

std::vector<double> TomlSection::number_list(std::string_view key,
                                             const std::vector<double>& fallback,
                                             const Range& allowed, const KeyDoc& doc) {
  const toml::node* n = lookup(key);
  std::vector<double> out = fallback;
  if (n) {
    const toml::array* a = n->as_array();
    if (!a) fail(key, fmt::format("= {}: must be an array of numbers", show(*n)));
    out.clear();
    for (std::size_t k = 0; k < a->size(); ++k) {
      const toml::node& e = *a->get(k);
      if (!e.is_number() || !allowed.contains(*e.value<double>()))
        fail(key, fmt::format("[{}] = {}: must be a number {}", k, show(e), allowed.describe()));
      out.push_back(*e.value<double>());
    }
  }
  std::string lit = "[";
  for (std::size_t k = 0; k < out.size(); ++k) lit += (k ? ", " : "") + toml_number(out[k]);
  record(key, lit + "]", "numbers " + allowed.describe(), doc);
  return out;
}

TomlSection TomlSection::table(std::string_view key) {
  const toml::node* n = lookup(key);
  if (!n) return TomlSection(empty_table(), key_name(key), file_, log_);
  if (!n->is_table()) fail(key, fmt::format("= {}: must be a table [{}]", show(*n), key_name(key)));
  return TomlSection(*n->as_table(), key_name(key), file_, log_);
}

void TomlSection::finish() const {
  for (const auto& [k, v] : *table_) {
    if (used_.find(k.str()) == used_.end()) {
      std::string known;
      for (const auto& u : used_) known += (known.empty() ? "" : ", ") + u;
      throw Error(fmt::format("{}: unknown key '{}' (allowed here: {})", file_, key_name(k.str()),
                              known.empty() ? "none" : known));
    }
  }
}

toml::table parse_toml_file(const std::string& path) {
  return parse_toml_string(read_input_file(path, "TOML config", 16u << 20), path);
}

toml::table parse_toml_string(std::string_view text, const std::string& name) {
  try {
    return toml::parse(text, name);
  } catch (const toml::parse_error& e) {
    throw Error(fmt::format("{}:{}:{}: TOML syntax error: {}", name, e.source().begin.line,
                            e.source().begin.column, e.description()));
  }
}

}  // namespace granlab::io
