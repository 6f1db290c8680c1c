#pragma once
// A tiny JSON object writer (for a run's summary.json) and an atomic text-file write.
//
// JsonObject keeps its keys in insertion order; setting a key that is already there replaces
// its value in place. Doubles print with the shortest text that reads back to the same double
// (always with a '.' or an exponent, so 1.0 prints as "1.0"); NaN and ±inf print as null.
// Integers print exactly. Strings (keys and values) are escaped per RFC 8259; bytes >= 0x80
// pass through untouched (UTF-8 in, UTF-8 out).

#include <concepts>
#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace granlab::io {

class JsonObject {
 public:
  void set(const std::string& key, double value);
  void set(const std::string& key, long value);
  void set(const std::string& key, bool value);
  void set(const std::string& key, const std::string& value);
  // Without this overload a string literal would convert to bool.
  void set(const std::string& key, const char* value);
  void set(const std::string& key, JsonObject value);
  void set(const std::string& key, std::vector<double> values);
  // Other integer types (int, std::size_t, std::uint64_t, ...): stored as a 64-bit signed
  // integer; a value out of that range throws granlab::Error naming the key.
  template <std::integral T>
  requires(!std::same_as<T, bool> && !std::same_as<T, long>) void set(const std::string& key,
                                                                      T value) {
    set_integer(key, std::in_range<long long>(value), static_cast<long long>(value));
  }

  bool contains(const std::string& key) const;
  std::size_t size() const { return entries_.size(); }

  // The object as JSON text, without a trailing newline. indent > 0: one key per line,
  // nested objects indented by `indent` more spaces, arrays of numbers on one line;
  // indent <= 0: everything on one line.
  std::string dump(int indent = 2) const;

 private:
  using Value = std::variant<double, long long, bool, std::string, std::vector<double>,
                             std::shared_ptr<const JsonObject>>;
  struct Entry {
    std::string key;
    Value value;
  };

  void set_value(const std::string& key, Value value);
  void set_integer(const std::string& key, bool in_range, long long value);
  void dump_to(std::string& out, int indent, int depth) const;

  std::vector<Entry> entries_;
};

// JSON string literal (with the quotes) for `text`.
std::string json_quote(const std::string& text);

// JSON number text for `value`: shortest round-trip form, "null" if not finite.
std::string json_number(double value);

// Write `text` to `path` atomically: write path + ".tmp", then rename it onto `path`, so that
// a crash leaves either the old file or the complete new one, never a torn one. The bytes are
// written as they are (binary mode). Errors throw granlab::Error naming the path; the .tmp
// file is removed on failure.
void write_text_file_atomic(const std::string& path, const std::string& text);

}  // namespace granlab::io
