// docs/config.md documents every key: its generated table must be the program's own.
#include <gtest/gtest.h>

#include <string>

#include "support/run_granlab.hpp"

TEST(ConfigDocs, ReferenceTableIsCurrent) {
  const auto d = granlab::testing::scratch_dir("config_docs");
  const auto r = granlab::testing::run_granlab("config --markdown", d);
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string doc =
      granlab::testing::read_file(std::string(GRANLAB_SOURCE_DIR) + "/docs/config.md");
  const std::string begin = "<!-- BEGIN granlab config --markdown -->\n";
  const std::string end = "<!-- END granlab config --markdown -->";
  const auto b = doc.find(begin), e = doc.find(end);
  ASSERT_NE(b, std::string::npos);
  ASSERT_NE(e, std::string::npos);
  EXPECT_EQ(doc.substr(b + begin.size(), e - b - begin.size()), r.out)
      << "regenerate the table of docs/config.md with `granlab config --markdown`";
}

TEST(Cli, UnknownSubcommandAndNoArgumentsFail) {
  const auto d = granlab::testing::scratch_dir("cli_usage");
  EXPECT_NE(granlab::testing::run_granlab("", d).status, 0);
  EXPECT_NE(granlab::testing::run_granlab("frobnicate", d).status, 0);
  const auto v = granlab::testing::run_granlab("--version", d);
  EXPECT_EQ(v.status, 0);
  EXPECT_NE(v.out.find("granlab"), std::string::npos);
}
