#pragma once
// ByteWriter / ByteReader: a binary record built in memory and read back (same build and
// machine: raw little-endian images of trivially copyable values, vectors as a 64-bit count and
// the elements, texts as a 64-bit length and the bytes). The reader checks every length
// against what is left and throws granlab::Error through `fail` ("… is corrupt (…)") instead
// of reading past the end. Used by the engine checkpoint (engine/checkpoint.cpp) and the lab
// run's checkpoint record (runs/run_record.cpp).

#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "core/error.hpp"

namespace granlab {

class ByteWriter {
 public:
  template <class T>
  void put(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    bytes_.append(reinterpret_cast<const char*>(&v), sizeof(T));
  }
  template <class T>
  void put_vec(const std::vector<T>& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    put<std::uint64_t>(v.size());
    bytes_.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
  }
  void put_text(std::string_view s) {
    put<std::uint64_t>(s.size());
    bytes_.append(s);
  }
  const std::string& bytes() const { return bytes_; }

 private:
  std::string bytes_;
};

class ByteReader {
 public:
  // `what`: how a failure names the record, e.g. "checkpoint 'run/checkpoint.state'".
  ByteReader(std::string_view bytes, std::string what) : bytes_(bytes), what_(std::move(what)) {}

  template <class T>
  T get() {
    static_assert(std::is_trivially_copyable_v<T>);
    T v{};
    take(&v, sizeof(T));
    return v;
  }
  template <class T>
  std::vector<T> get_vec() {
    const auto n = get<std::uint64_t>();
    if (n > left() / sizeof(T)) fail("is corrupt (an array runs past its end)");
    std::vector<T> v(n);
    take(v.data(), n * sizeof(T));
    return v;
  }
  std::string get_text() {
    const auto n = get<std::uint64_t>();
    if (n > left()) fail("is corrupt (a text runs past its end)");
    std::string s(bytes_.substr(at_, n));
    at_ += n;
    return s;
  }
  bool get_bool() {
    const auto b = get<std::uint8_t>();
    if (b > 1) fail("is corrupt (a flag is neither 0 nor 1)");
    return b == 1;
  }
  std::size_t left() const { return bytes_.size() - at_; }
  // Throws unless every byte was read.
  void expect_end() const {
    if (left() != 0) fail("is corrupt (" + std::to_string(left()) + " bytes after its end)");
  }
  [[noreturn]] void fail(const std::string& how) const { throw Error(what_ + " " + how); }

 private:
  void take(void* out, std::size_t n) {
    if (n > left()) fail("is corrupt (it ends early)");
    if (n > 0) std::memcpy(out, bytes_.data() + at_, n);
    at_ += n;
  }
  std::string_view bytes_;
  std::string what_;
  std::size_t at_ = 0;
};

}  // namespace granlab
