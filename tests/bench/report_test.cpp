#include "bench/harness/report.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include <unistd.h>

#include "tests/bench/bench_output.hpp"
#include "tests/support/process.hpp"

namespace aquapool::bench::harness {
namespace {

class ReportTest : public ::testing::Test {
 protected:
  void TearDown() override { std::filesystem::remove_all(root_); }

  const std::filesystem::path root_ =
      std::filesystem::temp_directory_path() / ("aquapool-report-test-" + std::to_string(::getpid()));
  const std::filesystem::path dir_ = root_ / "out";  // its parent is missing too

};

Table two_rows() {
  Table table({"name", "value"});
  table.add_row({"a", "1"});
  table.add_row({"bb", "22"});
  return table;
}

TEST_F(ReportTest, CreatesTheOutFolderAndItsParents) {

  std::ostringstream printed;
  const Report report(dir_, printed);
  EXPECT_TRUE(std::filesystem::is_directory(dir_));
}

TEST_F(ReportTest, ATableIsPrintedUnderItsHeadingWithTheLoadAndWrittenAsCsv) {
  std::ostringstream printed;
  Report report(dir_, printed);
  report.table("what was measured", two_rows(), "result.csv");
  EXPECT_EQ(printed.str().rfind("\nwhat was measured; 1-minute load ", 0), 0u) << printed.str();
  EXPECT_NE(printed.str().find(":\nname  value\n   a      1\n  bb     22\n"), std::string::npos) << printed.str();
  const auto rows = test::read_csv(dir_ / "result.csv");
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[1].at("name"), "bb");
  EXPECT_EQ(rows[1].at("value"), "22");
}

TEST_F(ReportTest, ACsvOnlyTableIsNotPrinted) {
  std::ostringstream printed;
  Report report(dir_, printed);
  report.csv(two_rows(), "rows.csv");
  EXPECT_EQ(printed.str(), "");
  EXPECT_EQ(aquapool::test::read_text(dir_ / "rows.csv"), "name,value\na,1\nbb,22\n");
}

TEST_F(ReportTest, APlotLeavesItsDataAndScriptBesideThePng) {
  std::ostringstream printed;
  Report report(dir_, printed);
  report.plot("line.png", {"a line", "x", "y"}, {{"rising", {1, 2}, {3, 4}}});
  EXPECT_EQ(aquapool::test::read_text(dir_ / "line.dat"), "# rising\n1 3\n2 4\n\n\n");
  EXPECT_NE(aquapool::test::read_text(dir_ / "line.gp").find("set output '" + (dir_ / "line.png").string() + "'"),
            std::string::npos);
}

TEST_F(ReportTest, TheLastLineNamesEveryFileInTheOrderWritten) {
  std::ostringstream printed;
  Report report(dir_, printed);
  report.csv(two_rows(), "b.csv");
  report.plot("a.png", {"a line", "x", "y"}, {{"rising", {1, 2}, {3, 4}}});
  report.print_written();
  EXPECT_EQ(printed.str(), "\nwrote b.csv, a.png in " + dir_.string() + "\n");
}

TEST_F(ReportTest, NothingWrittenPrintsNothing) {
  std::ostringstream printed;
  const Report report(dir_, printed);
  report.print_written();
  EXPECT_EQ(printed.str(), "");
}

TEST(TextTest, StreamsItsPartsAsCoutWould) {
  EXPECT_EQ(text("at ", 60.0, " Hz for ", 0.5, " s, ", 3u, " runs"), "at 60 Hz for 0.5 s, 3 runs");
}

}  // namespace
}  // namespace aquapool::bench::harness
