// `aquapool-bench ddsdepth` with real writer and subscriber processes over DDS: a
// subscriber too slow for its writer never sees half a commit or a version go back
// (the bench exits 1 if it did), re-reads when its reader history overflows, and does
// not when the history holds every commit of the run.

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "tests/bench/csv_rows.hpp"

namespace {

using aquapool::bench::test::read_csv;

std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(DdsDepthIntegrationTest, ASlowSubscriberSkipsWholeCommitsOnlyAndADeepEnoughHistorySkipsNone) {
  const auto out = std::filesystem::temp_directory_path() / ("aquapool-ddsdepth-" + std::to_string(getpid()));
  const auto log = out.string() + ".log";
  // Depth 16: the reader keeps 1,024 markers, more than the 400 commits, so nothing can
  // be overwritten. Depth 1: 64, while the subscriber takes 5 ms per update.
  const std::string command = std::string(AQUAPOOL_BENCH) +
                              " ddsdepth --depths 1 16 --commits 400 --repeats 1 --subscriber-work-us 5000 --out " +
                              out.string() + " > " + log + " 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0) << read_file(log);

  const auto rows = read_csv(out / "ddsdepth-runs.csv");
  ASSERT_EQ(rows.size(), 2u) << read_file(log);
  for (const auto& row : rows) {
    EXPECT_EQ(row.at("half_commits"), "0") << "depth " << row.at("depth");
    EXPECT_EQ(row.at("versions_back"), "0") << "depth " << row.at("depth");
    EXPECT_GE(std::stoi(row.at("skipped_commits")), 0) << "depth " << row.at("depth");
  }
  EXPECT_EQ(rows[0].at("depth"), "1");
  EXPECT_GE(std::stoi(rows[0].at("re_reads")), 1) << read_file(log);
  EXPECT_EQ(rows[1].at("depth"), "16");
  EXPECT_EQ(rows[1].at("re_reads"), "0") << read_file(log);
  EXPECT_EQ(rows[1].at("skipped_commits"), "0") << read_file(log);
  std::filesystem::remove_all(out);
  std::filesystem::remove(log);
}

}  // namespace
