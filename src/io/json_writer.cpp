#include "io/json_writer.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <system_error>

#include "core/error.hpp"

namespace granlab::io {

std::string json_quote(const std::string& text) {
  std::string out;
  out.reserve(text.size() + 2);
  out += '"';
  for (const char ch : text) {
    const auto u = static_cast<unsigned char>(ch);
    switch (ch) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\b':
        out += "\\b";
        break;
      case '\f':
        out += "\\f";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\r':
        out += "\\r";
        break;
      case '\t':
        out += "\\t";
        break;
      default:
        if (u < 0x20)
          out += fmt::format("\\u{:04x}", static_cast<unsigned>(u));
        else
          out += ch;
    }
  }
  out += '"';
  return out;
}

std::string json_number(double value) {
  if (!std::isfinite(value)) return "null";
  // fmt's "{}" is the shortest text that round-trips; it prints 1.0 as "1", so mark it real.
  std::string s = fmt::format("{}", value);
  if (s.find_first_of(".eE") == std::string::npos) s += ".0";
  return s;
}

bool JsonObject::contains(const std::string& key) const {
  for (const auto& e : entries_)
    if (e.key == key) return true;
  return false;
}

void JsonObject::set_value(const std::string& key, Value value) {
  for (auto& e : entries_) {
    if (e.key == key) {
      e.value = std::move(value);
      return;
    }
  }
  entries_.push_back(Entry{key, std::move(value)});
}

void JsonObject::set_integer(const std::string& key, bool in_range, long long value) {
  if (!in_range)
    throw Error(fmt::format("JSON key '{}': integer out of the 64-bit signed range", key));
  set_value(key, value);
}

void JsonObject::set(const std::string& key, double value) {
  set_value(key, value);
}
void JsonObject::set(const std::string& key, long value) {
  set_value(key, static_cast<long long>(value));
}
void JsonObject::set(const std::string& key, bool value) {
  set_value(key, value);
}
void JsonObject::set(const std::string& key, const std::string& value) {
  set_value(key, value);
}
void JsonObject::set(const std::string& key, const char* value) {
  set_value(key, std::string(value == nullptr ? "" : value));
}
void JsonObject::set(const std::string& key, JsonObject value) {
  set_value(key, std::make_shared<const JsonObject>(std::move(value)));
}
void JsonObject::set(const std::string& key, std::vector<double> values) {
  set_value(key, std::move(values));
}

void JsonObject::dump_to(std::string& out, int indent, int depth) const {
  if (entries_.empty()) {
    out += "{}";
    return;
  }
  const bool pretty = indent > 0;
  const std::string inner =
      pretty ? std::string(static_cast<std::size_t>(indent * (depth + 1)), ' ') : "";
  const std::string outer =
      pretty ? std::string(static_cast<std::size_t>(indent * depth), ' ') : "";
  out += '{';
  bool first = true;
  for (const auto& e : entries_) {
    if (!first) out += pretty ? "," : ", ";
    first = false;
    if (pretty) out += '\n' + inner;
    out += json_quote(e.key);
    out += ": ";
    std::visit(
        [&](const auto& v) {
          using T = std::decay_t<decltype(v)>;
          if constexpr (std::is_same_v<T, double>) {
            out += json_number(v);
          } else if constexpr (std::is_same_v<T, long long>) {
            out += fmt::format("{}", v);
          } else if constexpr (std::is_same_v<T, bool>) {
            out += v ? "true" : "false";
          } else if constexpr (std::is_same_v<T, std::string>) {
            out += json_quote(v);
          } else if constexpr (std::is_same_v<T, std::vector<double>>) {
            out += '[';
            for (std::size_t k = 0; k < v.size(); ++k) {
              if (k > 0) out += ", ";
              out += json_number(v[k]);
            }
            out += ']';
          } else {
            v->dump_to(out, indent, depth + 1);
          }
        },
        e.value);
  }
  if (pretty) out += '\n' + outer;
  out += '}';
}

std::string JsonObject::dump(int indent) const {
  std::string out;
  dump_to(out, indent, 0);
  return out;
}

void write_text_file_atomic(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
    if (!f) throw Error(fmt::format("{}: cannot create the file '{}'", path, tmp));
    f.write(text.data(), static_cast<std::streamsize>(text.size()));
    f.close();
    if (!f) {
      std::error_code ignored;
      std::filesystem::remove(tmp, ignored);
      throw Error(fmt::format("{}: writing '{}' failed (disk full?)", path, tmp));
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::error_code ignored;
    std::filesystem::remove(tmp, ignored);
    throw Error(fmt::format("{}: cannot rename '{}' onto it: {}", path, tmp, ec.message()));
  }
}

}  // namespace granlab::io
