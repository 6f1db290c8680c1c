#include "io/toml_section.hpp"

#include <cmath>
#include <fmt/format.h>
#include <fstream>
#include <sstream>

#include "core/error.hpp"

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

TomlSection::TomlSection(const toml::table& table, std::string path, std::string file)
    : table_(&table), path_(std::move(path)), file_(std::move(file)) {}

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

double TomlSection::number(std::string_view key, double fallback, const Range& allowed) {
  const toml::node* n = lookup(key);
  if (!n) return fallback;
  if (!n->is_number()) fail(key, fmt::format("= {}: must be a number ({})", show(*n), allowed.describe()));
  const double v = *n->value<double>();
  if (!allowed.contains(v)) fail(key, fmt::format("= {}: must be {}", show(*n), allowed.describe()));
  return v;
}

long TomlSection::integer(std::string_view key, long fallback, long lo, long hi) {
  const toml::node* n = lookup(key);
  if (!n) return fallback;
  if (!n->is_integer())
    fail(key, fmt::format("= {}: must be a whole number in [{}, {}]", show(*n), lo, hi));
  const long v = static_cast<long>(*n->value<int64_t>());
  if (v < lo || v > hi) fail(key, fmt::format("= {}: must be in [{}, {}]", v, lo, hi));
  return v;
}

bool TomlSection::boolean(std::string_view key, bool fallback) {
  const toml::node* n = lookup(key);
  if (!n) return fallback;
  if (!n->is_boolean()) fail(key, fmt::format("= {}: must be true or false", show(*n)));
  return *n->value<bool>();
}

std::string TomlSection::string(std::string_view key, const std::string& fallback,
                                const std::vector<std::string>& allowed) {
  const toml::node* n = lookup(key);
  if (!n) return fallback;
  std::string choices;
  for (const auto& a : allowed) choices += (choices.empty() ? "\"" : ", \"") + a + "\"";
  if (!n->is_string())
    fail(key, fmt::format("= {}: must be a string{}", show(*n),
                          allowed.empty() ? "" : " (one of " + choices + ")"));
  std::string v = *n->value<std::string>();
  if (!allowed.empty()) {
    bool ok = false;
    for (const auto& a : allowed) ok = ok || (a == v);
    if (!ok) fail(key, fmt::format("= \"{}\": must be one of {}", v, choices));
  }
  return v;
}

std::vector<double> TomlSection::number_list(std::string_view key,
                                             const std::vector<double>& fallback,
                                             const Range& allowed) {
  const toml::node* n = lookup(key);
  if (!n) return fallback;
  const toml::array* a = n->as_array();
  if (!a) fail(key, fmt::format("= {}: must be an array of numbers", show(*n)));
  std::vector<double> out;
  for (std::size_t k = 0; k < a->size(); ++k) {
    const toml::node& e = *a->get(k);
    if (!e.is_number() || !allowed.contains(*e.value<double>()))
      fail(key, fmt::format("[{}] = {}: must be a number {}", k, show(e), allowed.describe()));
    out.push_back(*e.value<double>());
  }
  return out;
}

TomlSection TomlSection::table(std::string_view key) {
  const toml::node* n = lookup(key);
  if (!n) return TomlSection(empty_table(), key_name(key), file_);
  if (!n->is_table()) fail(key, fmt::format("= {}: must be a table [{}]", show(*n), key_name(key)));
  return TomlSection(*n->as_table(), key_name(key), file_);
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
  std::ifstream in(path);
  if (!in) throw Error(fmt::format("{}: cannot open the file", path));
  std::stringstream buf;
  buf << in.rdbuf();
  return parse_toml_string(buf.str(), path);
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
