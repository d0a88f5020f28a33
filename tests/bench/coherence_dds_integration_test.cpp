// The coherence bench over DDS: the animator and two render nodes share a DDS domain
// and no aquapoold is started. The same sync-mode code path as over TCP; free and
// locked here (the DDS barrier has its own tests in tests/dds, and the client suite's
// BarrierReleasesAllMembersTogether/dds).

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <map>

#include "tests/bench/bench_output.hpp"
#include "tests/support/dds_domain.hpp"
#include "tests/support/process.hpp"

namespace {

using aquapool::bench::test::kBenchRunBound;
using aquapool::bench::test::read_csv;

TEST(CoherenceDdsIntegrationTest, TestBRunsOverDdsWithoutAServerAndTestASaysWhyNot) {
  const auto out = std::filesystem::temp_directory_path() / ("aquapool-coherence-dds-" + std::to_string(getpid()));
  const auto bench = aquapool::test::run(
      {AQUAPOOL_BENCH, "coherence", "--transport", "dds", "--dds-domain", std::to_string(aquapool::test::test_dds_domain()),
       "--tests", "A", "B", "--modes", "free", "locked", "--rates", "30", "--grabs", "20", "--repeats", "1", "--width",
       "320", "--height", "240", "--out", out.string()},
      kBenchRunBound);
  ASSERT_EQ(bench.exit_code, 0) << bench.output;

  const auto& printed = bench.output;
  EXPECT_NE(printed.find("Test A places aquapoold on a remote host; over DDS there is none"), std::string::npos)
      << printed;
  EXPECT_NE(printed.find("Frame coherence over dds"), std::string::npos) << printed;
  const auto rows = read_csv(out / "coherence.csv");
  ASSERT_EQ(rows.size(), 2u);
  std::vector<std::string> modes;
  for (const auto& row : rows) {
    EXPECT_EQ(row.at("test"), "B");
    modes.push_back(row.at("mode"));
    const int grabs = std::stoi(row.at("grabs")), missing = std::stoi(row.at("missing"));
    EXPECT_EQ(grabs + missing, 20) << row.at("mode");
    EXPECT_GT(grabs, 0) << row.at("mode");
    EXPECT_LE(std::stoi(row.at("out_of_sync")), grabs);
    // State arrived over DDS: a latency exists only for frames that drew a commit. (How
    // often the nodes agree, and whether every node presented a new frame within the
    // second of grabs, depend on the host's load, so neither is asserted: at the start
    // of a parallel suite a node went a whole second without a new frame.)
    EXPECT_GT(std::stod(row.at("latency_p50_ms")), 0.0) << row.at("mode");
  }
  EXPECT_EQ(modes, (std::vector<std::string>{"free", "locked"}));

  // Every run directory holds the animator's and the nodes' logs, and no server's:
  // over TCP the bench writes aquapoold.log beside them.
  std::size_t runs = 0;
  for (const auto& cell : std::filesystem::directory_iterator(out / "runs")) {
    ++runs;
    const auto run = cell.path() / "run-0";
    EXPECT_TRUE(std::filesystem::exists(run / "animator.log")) << run;
    EXPECT_TRUE(std::filesystem::exists(run / "node-1.log")) << run;
    EXPECT_FALSE(std::filesystem::exists(run / "aquapoold.log")) << run << " started a server";
  }
  EXPECT_EQ(runs, 2u);
  std::filesystem::remove_all(out);
}

}  // namespace
