// The atomic, durable file write (core/atomic_file.hpp): replaces the whole file, leaves no .tmp,
// names the path on error.

#include "core/atomic_file.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "core/error.hpp"
#include "support/run_granlab.hpp"

namespace granlab {
namespace {

using granlab::testing::read_file;
using granlab::testing::scratch_dir;

TEST(WriteFileAtomic, WritesReplacesAndLeavesNoTmp) {
  const auto dir = scratch_dir("io_atomic");
  const auto path = (dir / "out.txt").string();
  write_file_atomic(path, "first version, longer than the second\n");
  write_file_atomic(path, std::string("second\0binary", 13));
  EXPECT_EQ(read_file(path), std::string("second\0binary", 13));
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
}

TEST(WriteFileAtomic, ErrorNamesThePathAndKeepsTheOldFile) {
  const auto dir = scratch_dir("io_atomic_error");
  const auto missing = (dir / "no_such_folder" / "out.txt").string();
  try {
    write_file_atomic(missing, "x");
    FAIL() << "expected granlab::Error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(missing), std::string::npos) << e.what();
  }
  // The target is a folder: the rename fails; the .tmp is cleaned up.
  const auto folder = dir / "a_folder";
  std::filesystem::create_directories(folder / "child");
  EXPECT_THROW(write_file_atomic(folder.string(), "x"), Error);
  EXPECT_FALSE(std::filesystem::exists(folder.string() + ".tmp"));
  EXPECT_TRUE(std::filesystem::is_directory(folder / "child"));
}

}  // namespace
}  // namespace granlab
