#include "analysis/json_flat.hpp"

#include <fmt/format.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "core/error.hpp"

namespace granlab::analysis {

namespace {

class Parser {
 public:
  Parser(const std::string& text, const std::string& source, FlatJson& out)
      : t_(text), source_(source), out_(out) {}

  void parse_document() {
    skip_ws();
    if (peek() != '{') fail("expected '{' at the top level");
    parse_object("");
    skip_ws();
    if (pos_ != t_.size()) fail("trailing characters after the object");
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw Error(fmt::format("{}: malformed JSON at byte {}: {}", source_, pos_, what));
  }
  char peek() const { return pos_ < t_.size() ? t_[pos_] : '\0'; }
  void skip_ws() {
    while (pos_ < t_.size() && (t_[pos_] == ' ' || t_[pos_] == '\n' || t_[pos_] == '\r' ||
                                t_[pos_] == '\t'))
      ++pos_;
  }
  void expect(char c) {
    skip_ws();
    if (peek() != c) fail(fmt::format("expected '{}'", c));
    ++pos_;
  }
  bool literal(const char* word) {
    const std::string w(word);
    if (t_.compare(pos_, w.size(), w) == 0) {
      pos_ += w.size();
      return true;
    }
    return false;
  }

  std::string parse_string() {
    expect('"');
    std::string s;
    while (true) {
      if (pos_ >= t_.size()) fail("unterminated string");
      const char c = t_[pos_++];
      if (c == '"') return s;
      if (c != '\\') {
        s += c;
        continue;
      }
      if (pos_ >= t_.size()) fail("unterminated escape");
      const char e = t_[pos_++];
      switch (e) {
        case 'n': s += '\n'; break;
        case 't': s += '\t'; break;
        case 'r': s += '\r'; break;
        case 'b': s += '\b'; break;
        case 'f': s += '\f'; break;
        case 'u': {  // kept only for ASCII code points; others become '?'
          if (pos_ + 4 > t_.size()) fail("short \\u escape");
          const long code = std::strtol(t_.substr(pos_, 4).c_str(), nullptr, 16);
          s += (code < 0x80) ? static_cast<char>(code) : '?';
          pos_ += 4;
          break;
        }
        default: s += e;  // \" \\ \/
      }
    }
  }

  double parse_number() {
    const char* begin = t_.c_str() + pos_;
    char* end = nullptr;
    const double v = std::strtod(begin, &end);
    if (end == begin) fail("expected a value");
    pos_ += static_cast<std::size_t>(end - begin);
    return v;
  }

  void parse_value(const std::string& key) {
    skip_ws();
    const char c = peek();
    if (c == '{') {
      parse_object(key);
    } else if (c == '[') {
      parse_array(key);
    } else if (c == '"') {
      out_.strings[key] = parse_string();
    } else if (literal("true")) {
      out_.bools[key] = true;
    } else if (literal("false")) {
      out_.bools[key] = false;
    } else if (literal("null")) {
      // absent: a value that could not be computed
    } else {
      out_.numbers[key] = parse_number();
    }
  }

  void parse_array(const std::string& key) {
    expect('[');
    std::vector<double> values;
    bool all_numbers = true;
    skip_ws();
    if (peek() == ']') {
      ++pos_;
      out_.arrays[key] = values;
      return;
    }
    for (std::size_t k = 0;; ++k) {
      skip_ws();
      const char c = peek();
      if (c == '-' || (c >= '0' && c <= '9')) {
        values.push_back(parse_number());
      } else {
        all_numbers = false;
        parse_value(fmt::format("{}.{}", key, k));
      }
      skip_ws();
      if (peek() == ',') {
        ++pos_;
        continue;
      }
      expect(']');
      break;
    }
    if (all_numbers) out_.arrays[key] = values;
  }

  void parse_object(const std::string& prefix) {
    expect('{');
    skip_ws();
    if (peek() == '}') {
      ++pos_;
      return;
    }
    while (true) {
      const std::string k = parse_string();
      expect(':');
      parse_value(prefix.empty() ? k : prefix + "." + k);
      skip_ws();
      if (peek() == ',') {
        ++pos_;
        skip_ws();
        continue;
      }
      expect('}');
      return;
    }
  }

  const std::string& t_;
  const std::string& source_;
  FlatJson& out_;
  std::size_t pos_ = 0;
};

}  // namespace

std::optional<double> FlatJson::number(const std::string& key) const {
  const auto it = numbers.find(key);
  if (it == numbers.end()) return std::nullopt;
  return it->second;
}
std::optional<std::string> FlatJson::string(const std::string& key) const {
  const auto it = strings.find(key);
  if (it == strings.end()) return std::nullopt;
  return it->second;
}
std::optional<bool> FlatJson::boolean(const std::string& key) const {
  const auto it = bools.find(key);
  if (it == bools.end()) return std::nullopt;
  return it->second;
}

FlatJson parse_flat_json(const std::string& text, const std::string& source) {
  FlatJson out;
  Parser(text, source, out).parse_document();
  return out;
}

FlatJson read_flat_json(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(fmt::format("{}: cannot read the file", path));
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_flat_json(ss.str(), path);
}

}  // namespace granlab::analysis
