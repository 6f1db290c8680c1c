// Runs the built `granlab theory` and checks its output against the library.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>

#include "theory/plateau.hpp"

namespace granlab::theory {
namespace {

struct CommandResult {
  int exit_code;
  std::string output;  // stdout and stderr
};

CommandResult run(const std::string& args) {
  const std::string cmd = std::string(GRANLAB_BINARY) + " " + args + " 2>&1";
  FILE* pipe = popen(cmd.c_str(), "r");
  if (pipe == nullptr) return {-1, ""};
  std::string out;
  std::array<char, 4096> buf{};
  while (const std::size_t n = std::fread(buf.data(), 1, buf.size(), pipe))
    out.append(buf.data(), n);
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

TEST(TheoryCli, JsonMatchesTheLibrary) {
  for (const auto& [args, upper] :
       {std::pair<std::string, double>{"theory --json", 5.0}, {"theory --json --upper 7.5", 7.5}}) {
    const CommandResult r = run(args);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    ASSERT_EQ(r.output.find('\n'), r.output.size() - 1) << "exactly one line: " << r.output;
    EXPECT_EQ(r.output.front(), '{');
    const auto j = nlohmann::json::parse(r.output);  // one JSON object
    EXPECT_EQ(j.at("upper").get<double>(), upper);
    EXPECT_DOUBLE_EQ(j.at("rolling_plateau").get<double>(), rolling_plateau(upper));
    EXPECT_DOUBLE_EQ(j.at("twisting_plateau").get<double>(), twisting_plateau(upper));
  }
}

TEST(TheoryCli, HumanTableListsThePlateaus) {
  const CommandResult r = run("theory");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("rolling"), std::string::npos);
  EXPECT_NE(r.output.find("twisting"), std::string::npos);
  EXPECT_NE(r.output.find("X"), std::string::npos);
}

TEST(TheoryCli, BadUpperIsOneLineNamingOptionAndValue) {
  for (const std::string value : {"1", "0.5", "abc", "-2", "nan"}) {
    const CommandResult r = run("theory --upper " + value);
    EXPECT_NE(r.exit_code, 0) << value;
    EXPECT_EQ(r.output.find('\n'), r.output.size() - 1) << r.output;
    EXPECT_NE(r.output.find("--upper"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find(value), std::string::npos) << r.output;
  }
}

TEST(TheoryCli, OutWritesTheCsvs) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("granlab_theory_test_" + std::to_string(getpid()));
  std::filesystem::remove_all(dir);
  const CommandResult r = run("theory --json --out " + dir.string());
  for (const char* name : {"rolling_curve.csv", "twisting_curve.csv", "plateau_vs_upper.csv"}) {
    EXPECT_TRUE(std::filesystem::exists(dir / name)) << name << "\n" << r.output;
  }
  std::ifstream in(dir / "rolling_curve.csv");
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header, "theta_ratio,reference,epp");
  if (r.exit_code == 0) {
    EXPECT_TRUE(std::filesystem::exists(dir / "fig04_rolling.png"));
    EXPECT_TRUE(std::filesystem::exists(dir / "fig06_twisting.png"));
  } else {  // no python3/matplotlib here: the CSVs are still written and the error says so
    EXPECT_NE(r.output.find("CSVs written"), std::string::npos) << r.output;
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace granlab::theory
