// HistoryWriter: header, refusing to overwrite, cell count and kind checks, integers without
// exponent, text cells (quoted when needed), rows on disk after each call.

#include "io/history_csv.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "core/error.hpp"
#include "io/shell_command.hpp"

namespace granlab::io {
namespace {

using granlab::testing::read_file;
using granlab::testing::scratch_dir;

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(HistoryWriter, WritesHeaderAndRowsWithEachKind) {
  const auto dir = scratch_dir("io_history_rows");
  const auto path = (dir / "history.csv").string();
  HistoryWriter w(path, {{"step", ColumnKind::integer}, "time", {"stage", ColumnKind::text}, "q"});
  w.row({123456789L, 1.25e-7, "shear", 98765.4321});
  w.row({std::size_t{2000000000000}, 0.5, std::string("iso"), 7});  // integer in a real column
  w.row({3.0, std::nan(""), "a,b \"c\"", -1e300});  // integral double in an integer column
  EXPECT_EQ(w.rows_written(), 3);
  EXPECT_EQ(read_file(path),
            "step,time,stage,q\n"
            "123456789,1.25e-07,shear,98765.4321\n"
            "2000000000000,0.5,iso,7\n"
            "3,nan,\"a,b \"\"c\"\"\",-1e+300\n");
}

TEST(HistoryWriter, RealColumnsKeepTenSignificantDigits) {
  const auto dir = scratch_dir("io_history_digits");
  const auto path = (dir / "h.csv").string();
  HistoryWriter w(path, {"x"});
  w.row({1.0 / 3.0});
  w.row({123456.7890123});
  w.close();
  EXPECT_EQ(read_file(path), "x\n0.3333333333\n123456.789\n");
}

TEST(HistoryWriter, RowsAreOnDiskBeforeTheWriterCloses) {
  const auto dir = scratch_dir("io_history_flush");
  const auto path = (dir / "h.csv").string();
  HistoryWriter w(path, {{"step", ColumnKind::integer}, "e"});
  w.row({1, 0.65});
  EXPECT_EQ(read_file(path), "step,e\n1,0.65\n");  // read while `w` is still open
  w.row({2, 0.64});
  EXPECT_EQ(read_file(path), "step,e\n1,0.65\n2,0.64\n");
}

TEST(HistoryWriter, RefusesToOverwriteUnlessTold) {
  const auto dir = scratch_dir("io_history_overwrite");
  const auto path = (dir / "history.csv").string();
  granlab::testing::write_file(path, "precious\n");
  const std::string msg = error_of([&] { HistoryWriter w(path, {"a"}); });
  EXPECT_NE(msg.find(path), std::string::npos) << msg;
  EXPECT_NE(msg.find("exists"), std::string::npos) << msg;
  EXPECT_EQ(read_file(path), "precious\n");
  {
    HistoryWriter w(path, {"a"}, /*overwrite=*/true);
    w.row({1.5});
  }
  EXPECT_EQ(read_file(path), "a\n1.5\n");
}

TEST(HistoryWriter, ChecksTheNumberOfCells) {
  const auto dir = scratch_dir("io_history_count");
  const auto path = (dir / "h.csv").string();
  HistoryWriter w(path, {"a", "b"});
  const std::string msg = error_of([&] { w.row({1.0}); });
  EXPECT_NE(msg.find("1 cells, expected 2"), std::string::npos) << msg;
  EXPECT_NE(msg.find(path), std::string::npos) << msg;
  EXPECT_THROW(w.row({1.0, 2.0, 3.0}), Error);
  EXPECT_EQ(read_file(path), "a,b\n");  // nothing half-written
  EXPECT_EQ(w.rows_written(), 0);
}

TEST(HistoryWriter, ChecksEachCellAgainstItsColumnKind) {
  const auto dir = scratch_dir("io_history_kinds");
  const auto path = (dir / "h.csv").string();
  HistoryWriter w(path, {{"n", ColumnKind::integer}, "x", {"s", ColumnKind::text}});
  const std::string msg = error_of([&] { w.row({2.5, 1.0, "ok"}); });
  EXPECT_NE(msg.find("'n'"), std::string::npos) << msg;
  EXPECT_THROW(w.row({std::nan(""), 1.0, "ok"}), Error);
  EXPECT_THROW(w.row({1e30, 1.0, "ok"}), Error);  // beyond the 64-bit range
  EXPECT_THROW(w.row({1, "text", "ok"}), Error);
  EXPECT_THROW(w.row({1, 1.0, 2.0}), Error);
  EXPECT_THROW(w.row({"1", 1.0, "ok"}), Error);
  EXPECT_EQ(read_file(path), "n,x,s\n");
}

TEST(HistoryWriter, RejectsBadColumnNamesAndMissingFolders) {
  const auto dir = scratch_dir("io_history_names");
  EXPECT_THROW(HistoryWriter((dir / "a.csv").string(), {}), Error);
  EXPECT_THROW(HistoryWriter((dir / "b.csv").string(), {"a", "a"}), Error);
  EXPECT_THROW(HistoryWriter((dir / "c.csv").string(), {"a,b"}), Error);
  EXPECT_THROW(HistoryWriter((dir / "d.csv").string(), {""}), Error);
  const auto missing = (dir / "no_folder" / "h.csv").string();
  const std::string msg = error_of([&] { HistoryWriter w(missing, {"a"}); });
  EXPECT_NE(msg.find(missing), std::string::npos) << msg;
}

TEST(HistoryWriter, MovedWriterKeepsWritingAndClosedOneRefuses) {
  const auto dir = scratch_dir("io_history_move");
  const auto path = (dir / "h.csv").string();
  HistoryWriter a(path, {"x"});
  HistoryWriter b = std::move(a);
  b.row({1.0});
  b.close();
  EXPECT_THROW(b.row({2.0}), Error);
  EXPECT_EQ(read_file(path), "x\n1\n");
}

TEST(Cell, UnsignedAboveTheSignedRangeIsAnError) {
  EXPECT_THROW(Cell(std::uint64_t{1} << 63), Error);
  EXPECT_EQ(std::get<long long>(Cell(std::uint64_t{1} << 62).value), 1LL << 62);
}

}  // namespace
}  // namespace granlab::io
