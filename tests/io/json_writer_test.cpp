// JsonObject: insertion order, escaping, exact number round trip, null for non-finite; the
// atomic text-file write.

#include "io/json_writer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <limits>

#include "core/error.hpp"
#include "io/shell_command.hpp"

namespace granlab::io {
namespace {

using granlab::testing::read_file;
using granlab::testing::scratch_dir;

TEST(JsonObject, KeepsInsertionOrderAndReplacesInPlace) {
  JsonObject o;
  o.set("zeta", 1.5);
  o.set("alpha", true);
  o.set("mid", "text");
  o.set("alpha", false);  // replaced where it was
  EXPECT_EQ(o.size(), 3U);
  EXPECT_TRUE(o.contains("mid"));
  EXPECT_FALSE(o.contains("nope"));
  EXPECT_EQ(o.dump(0), R"({"zeta": 1.5, "alpha": false, "mid": "text"})");
  EXPECT_EQ(o.dump(2), "{\n  \"zeta\": 1.5,\n  \"alpha\": false,\n  \"mid\": \"text\"\n}");
}

TEST(JsonObject, TypesOfValues) {
  JsonObject inner;
  inner.set("q_cs", 123.25);
  JsonObject o;
  o.set("steps", 123456789012L);
  o.set("n", 7);                      // int -> integer, not bool or double
  o.set("size", std::size_t{10000});  // unsigned -> integer
  o.set("literal", "a string literal, not a bool");
  o.set("one", 1.0);  // stays a real
  o.set("list", std::vector<double>{1.0, -2.5, std::nan("")});
  o.set("empty_list", std::vector<double>{});
  o.set("empty_object", JsonObject{});
  o.set("nested", inner);
  EXPECT_EQ(o.dump(0), R"({"steps": 123456789012, "n": 7, "size": 10000, )"
                       R"("literal": "a string literal, not a bool", "one": 1.0, )"
                       R"("list": [1.0, -2.5, null], "empty_list": [], "empty_object": {}, )"
                       R"("nested": {"q_cs": 123.25}})");
  EXPECT_EQ(o.dump(2).substr(o.dump(2).find("\"nested\"")),
            "\"nested\": {\n    \"q_cs\": 123.25\n  }\n}");
  EXPECT_THROW(o.set("huge", std::uint64_t{1} << 63), Error);
}

TEST(JsonObject, NonFiniteDoublesAreNull) {
  JsonObject o;
  o.set("nan", std::numeric_limits<double>::quiet_NaN());
  o.set("inf", std::numeric_limits<double>::infinity());
  o.set("minus_inf", -std::numeric_limits<double>::infinity());
  EXPECT_EQ(o.dump(0), R"({"nan": null, "inf": null, "minus_inf": null})");
}

TEST(JsonObject, EscapesStringsAndKeys) {
  EXPECT_EQ(json_quote("plain"), "\"plain\"");
  EXPECT_EQ(json_quote("a\"b\\c"), R"("a\"b\\c")");
  EXPECT_EQ(json_quote("line\nnext\ttab\rcr\bbs\fff"), R"("line\nnext\ttab\rcr\bbs\fff")");
  EXPECT_EQ(json_quote(std::string("nul\0x\x01\x1f", 7)), R"("nul\u0000x\u0001\u001f")");
  EXPECT_EQ(json_quote("σ1 – µm"), "\"σ1 – µm\"");  // UTF-8 passes through
  JsonObject o;
  o.set("key \"quoted\"", "v");
  EXPECT_EQ(o.dump(0), R"({"key \"quoted\"": "v"})");
}

TEST(JsonObject, DoublesRoundTripExactly) {
  const double cases[] = {0.1,
                          1.0 / 3.0,
                          2.0 / 3.0 * 1e-300,
                          6.02214076e23,
                          -0.0,
                          1e-5,
                          123456789.123456789,
                          5e-324,
                          1.7976931348623157e308,
                          std::ldexp(1.0, 60),
                          42.0};
  for (const double v : cases) {
    const std::string s = json_number(v);
    char* end = nullptr;
    const double back = std::strtod(s.c_str(), &end);
    EXPECT_EQ(*end, '\0') << s;
    EXPECT_EQ(back, v) << s;
    EXPECT_EQ(std::signbit(back), std::signbit(v)) << s;
    EXPECT_NE(s.find_first_of(".e"), std::string::npos) << s << " would read as an integer";
  }
  EXPECT_EQ(json_number(0.1), "0.1");  // shortest form, not 0.1000000000000000055
  EXPECT_EQ(json_number(42.0), "42.0");
}

TEST(JsonObject, ParsesInPython) {
  if (!std::filesystem::exists("/usr/bin/python3")) GTEST_SKIP() << "no /usr/bin/python3";
  const auto dir = scratch_dir("io_json_python");
  JsonObject inner;
  inner.set("x", 1e-7);
  JsonObject o;
  o.set("s", "tab\there \"q\" back\\slash \x01 σ");
  o.set("nested", inner);
  o.set("v", std::vector<double>{0.1, std::nan("")});
  o.set("n", 3L);
  write_text_file_atomic((dir / "summary.json").string(), o.dump() + "\n");
  granlab::testing::write_file(dir / "check.py", R"PY(
import json, math, sys
d = json.load(open(sys.argv[1], encoding="utf-8"))
assert list(d) == ["s", "nested", "v", "n"], list(d)
assert d["s"] == "tab\there \"q\" back\\slash \x01 \u03c3", repr(d["s"])
assert d["nested"]["x"] == 1e-7 and d["v"][0] == 0.1 and d["v"][1] is None and d["n"] == 3
print("ok")
)PY");
  const auto r = granlab::testing::run_command(
      "/usr/bin/python3 " + (dir / "check.py").string() + " " + (dir / "summary.json").string(),
      dir);
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, "ok\n") << r.err;
}

TEST(WriteTextFileAtomic, WritesReplacesAndLeavesNoTmp) {
  const auto dir = scratch_dir("io_atomic");
  const auto path = (dir / "out.txt").string();
  write_text_file_atomic(path, "first version, longer than the second\n");
  write_text_file_atomic(path, std::string("second\0binary", 13));
  EXPECT_EQ(read_file(path), std::string("second\0binary", 13));
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
}

TEST(WriteTextFileAtomic, ErrorNamesThePathAndKeepsTheOldFile) {
  const auto dir = scratch_dir("io_atomic_error");
  const auto missing = (dir / "no_such_folder" / "out.txt").string();
  try {
    write_text_file_atomic(missing, "x");
    FAIL() << "expected granlab::Error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(missing), std::string::npos) << e.what();
  }
  // The target is a folder: the rename fails; the .tmp is cleaned up.
  const auto folder = dir / "a_folder";
  std::filesystem::create_directories(folder / "child");
  EXPECT_THROW(write_text_file_atomic(folder.string(), "x"), Error);
  EXPECT_FALSE(std::filesystem::exists(folder.string() + ".tmp"));
  EXPECT_TRUE(std::filesystem::is_directory(folder / "child"));
}

}  // namespace
}  // namespace granlab::io
