// The AQUA room over DDS: `aquapool-bench cluster --transport dds` publishes the pipe
// and projector pools from the bench process, with no aquapoold; every display's node
// must find them (not fall back to the scene's view) and the tracker's sensor pool.

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>

#include "tests/bench/bench_output.hpp"

namespace {

using aquapool::bench::test::read_text;

TEST(ClusterDdsIntegrationTest, EveryDisplayShowsItsPipeFromPoolsTheBenchPublishes) {
  const auto out = std::filesystem::temp_directory_path() / ("aquapool-cluster-dds-" + std::to_string(getpid()));
  const auto log = out.string() + ".log";
  const std::string command = std::string(AQUAPOOL_BENCH) + " cluster --transport dds --dds-domain " +
                              std::to_string(1 + getpid() % 200) + " --seconds 3 --fps 10 --out " + out.string() +
                              " > " + log + " 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0) << read_text(log);
  EXPECT_NE(read_text(log).find("pools in DDS domain"), std::string::npos) << read_text(log);
  EXPECT_FALSE(std::filesystem::exists(out / "aquapoold.log")) << "a server was started";

  const std::vector<std::string> displays{"table", "corner-1", "corner-2", "corner-3", "corner-4"};
  for (std::size_t i = 0; i < displays.size(); ++i) {
    const auto node_log = read_text(out / (displays[i] + ".log"));
    EXPECT_NE(node_log.find("display " + std::to_string(i) + " of pool 'pipes'"), std::string::npos) << node_log;
    EXPECT_NE(node_log.find("head tracking from sensor pool 'sensors'"), std::string::npos) << node_log;
    EXPECT_TRUE(std::filesystem::exists(out / (displays[i] + ".png"))) << displays[i];
  }
  std::filesystem::remove_all(out);
  std::filesystem::remove(log);
}

}  // namespace
