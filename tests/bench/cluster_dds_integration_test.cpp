// The AQUA room over DDS: `aquapool-bench cluster --transport dds` publishes the pipe
// and projector pools from the bench process, with no aquapoold; every display's node
// must find them (not fall back to the scene's view) and the tracker's sensor pool.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "tests/bench/bench_output.hpp"
#include "tests/support/dds_domain.hpp"
#include "tests/support/process.hpp"

namespace {

using aquapool::bench::test::kBenchRunBound;
using aquapool::test::read_text;

TEST(ClusterDdsIntegrationTest, EveryDisplayShowsItsPipeFromPoolsTheBenchPublishes) {
  const auto out = std::filesystem::temp_directory_path() / ("aquapool-cluster-dds-" + std::to_string(getpid()));
  const auto bench = aquapool::test::run({AQUAPOOL_BENCH, "cluster", "--transport", "dds", "--dds-domain",
                                          std::to_string(aquapool::test::test_dds_domain()), "--seconds", "3", "--fps",
                                          "10", "--out", out.string()},
                                         kBenchRunBound);
  ASSERT_EQ(bench.exit_code, 0) << bench.output;
  EXPECT_NE(bench.output.find("pools in DDS domain"), std::string::npos) << bench.output;
  EXPECT_FALSE(std::filesystem::exists(out / "aquapoold.log")) << "a server was started";

  const std::vector<std::string> displays{"table", "corner-1", "corner-2", "corner-3", "corner-4"};
  for (std::size_t i = 0; i < displays.size(); ++i) {
    const auto node_log = read_text(out / (displays[i] + ".log"));
    EXPECT_NE(node_log.find("display " + std::to_string(i) + " of pool 'pipes'"), std::string::npos) << node_log;
    EXPECT_NE(node_log.find("head tracking from sensor pool 'sensors'"), std::string::npos) << node_log;
    EXPECT_TRUE(std::filesystem::exists(out / (displays[i] + ".png"))) << displays[i];
  }
  std::filesystem::remove_all(out);
}

}  // namespace
