// `aquapool-bench ddsdepth` with real writer and subscriber processes over DDS: a
// subscriber too slow for its writer never sees half a commit or a version go back
// (the bench exits 1 if it did), and takes the commits it could not keep up with
// coalesced, as aquapoold sends them, not by re-reading the pool: at depth 16 its
// reader holds more markers than the run writes, so nothing can be lost, yet it skips.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "tests/bench/bench_output.hpp"
#include "tests/support/process.hpp"

namespace {

using aquapool::bench::test::kBenchRunBound;
using aquapool::bench::test::read_csv;

TEST(DdsDepthIntegrationTest, ASlowSubscriberGetsWholeCoalescedCommitsWithoutReReading) {
  const auto out = std::filesystem::temp_directory_path() / ("aquapool-ddsdepth-" + std::to_string(getpid()));
  // 20 ms per update: 50 updates/s, far below any writer's commit rate here.
  const auto bench = aquapool::test::run({AQUAPOOL_BENCH, "ddsdepth", "--depths", "1", "16", "--commits", "400",
                                          "--repeats", "1", "--subscriber-work-us", "20000", "--out", out.string()},
                                         kBenchRunBound);
  const auto& log = bench.output;
  ASSERT_EQ(bench.exit_code, 0) << log;

  const auto rows = read_csv(out / "ddsdepth-runs.csv");
  ASSERT_EQ(rows.size(), 2u) << log;
  for (const auto& row : rows) {
    EXPECT_EQ(row.at("half_commits"), "0") << "depth " << row.at("depth");
    EXPECT_EQ(row.at("versions_back"), "0") << "depth " << row.at("depth");
  }
  EXPECT_EQ(rows[1].at("depth"), "16");
  EXPECT_EQ(rows[1].at("re_reads"), "0") << log;
  EXPECT_GT(std::stoi(rows[1].at("skipped_commits")), 0) << "commits were delivered one by one, not coalesced";
  std::filesystem::remove_all(out);
}

}  // namespace
