// The prefetches that the engine's sources write are issued: every helper whose name says it
// prefetches is always inlined. GCC 12 finds a helper made only of prefetches without side
// effects and deletes the calls to it wherever it does not inline it, and the prefetches are
// then never issued (docs/benchmark.md, "What bounds each case"). A lambda is no exception:
// one that only prefetches must carry the attribute too.

#include <gtest/gtest.h>

#include <filesystem>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "support/run_granlab.hpp"

namespace {

namespace fs = std::filesystem;

// The definitions of prefetch helpers in `text` that are not marked always_inline, as
// "line: text" (a definition: a function or lambda named prefetch..., its body's brace on the
// same line).
std::vector<std::string> not_inlined(const std::string& text) {
  const std::regex function(R"(\bvoid\s+(\w+::)*prefetch\w*\s*\([^;{]*\)\s*(const\s*)?\{)");
  const std::regex lambda(R"(\bauto\s+prefetch\w*\s*=\s*\[[^\]]*\]\s*\([^)]*\)[^;{]*\{)");
  std::vector<std::string> found;
  std::istringstream lines(text);
  std::string line;
  for (int n = 1; std::getline(lines, line); ++n)
    if ((std::regex_search(line, function) || std::regex_search(line, lambda)) &&
        line.find("always_inline") == std::string::npos)
      found.push_back(std::to_string(n) + ": " + line);
  return found;
}

TEST(PrefetchHelpers, TheRuleFindsAHelperNotInlined) {
  EXPECT_EQ(not_inlined("  void prefetch_rows(std::size_t k) const {\n").size(), 1u);
  EXPECT_EQ(not_inlined("inline void Simulation::prefetch_outputs(std::size_t p) const {\n").size(), 1u);
  EXPECT_EQ(not_inlined("  auto prefetch_records = [&](std::size_t a, std::size_t b) {\n").size(), 1u);
  EXPECT_TRUE(not_inlined("  [[gnu::always_inline]] void prefetch(std::size_t k) const {\n").empty());
  EXPECT_TRUE(not_inlined("  auto prefetch_records = [&](std::size_t a) __attribute__((always_inline)) {\n").empty());
  EXPECT_TRUE(not_inlined("  pass.prefetch(k + 2 * W);\n  void prefetch(std::size_t k) const;\n").empty());
}

TEST(PrefetchHelpers, EveryHelperInTheSourcesIsAlwaysInlined) {
  int helpers_seen = 0;
  const std::regex any_helper(R"(\b(void\s+(\w+::)*|auto\s+)prefetch\w*\s*[=(])");
  for (const auto& entry : fs::recursive_directory_iterator(fs::path(GRANLAB_SOURCE_DIR) / "src")) {
    const auto ext = entry.path().extension();
    if (ext != ".hpp" && ext != ".cpp") continue;
    const std::string text = granlab::testing::read_file(entry.path());
    for (std::sregex_iterator it(text.begin(), text.end(), any_helper), end; it != end; ++it)
      ++helpers_seen;
    for (const std::string& where : not_inlined(text))
      ADD_FAILURE() << entry.path().filename().string() << ":" << where
                    << "\n  a prefetch helper not always inlined: GCC may delete its calls";
  }
  EXPECT_GE(helpers_seen, 5);  // prefetch_for_write, PairPass's three, prefetch_records, ...
}

}  // namespace
