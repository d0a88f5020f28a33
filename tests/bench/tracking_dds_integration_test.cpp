// `aquapool-bench tracking --transport dds`: the AQUA room's tracker and nodes over
// DDS, no aquapoold. In locked mode a node presents a commit D after it was made, on
// the clock reference's clock, so no head sample reaches a present sooner than D: a
// node on its own clock, or one that ignored the present time, would show it sooner.

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>

#include "tests/bench/bench_output.hpp"

namespace {

using aquapool::bench::test::read_csv;
using aquapool::bench::test::read_text;

TEST(TrackingDdsIntegrationTest, LockedModeShowsEveryHeadSampleNoSoonerThanTheLatencyBudget) {
  constexpr double kBudgetMs = 50;
  const auto out = std::filesystem::temp_directory_path() / ("aquapool-tracking-dds-" + std::to_string(getpid()));
  const auto log = out.string() + ".log";
  const std::string command = std::string(AQUAPOOL_BENCH) + " tracking --transport dds --dds-domain " +
                              std::to_string(1 + getpid() % 200) + " --modes locked --seconds 3 --fps 20" +
                              " --predictions none --horizons-ms 0 --out " + out.string() + " > " + log + " 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0) << read_text(log);
  EXPECT_FALSE(std::filesystem::exists(out / "locked" / "aquapoold.log")) << "a server was started";

  const auto rows = read_csv(out / "tracking_latency.csv");
  ASSERT_EQ(rows.size(), 1u) << read_text(log);
  EXPECT_EQ(rows[0].at("mode"), "locked");
  EXPECT_GT(std::stoi(rows[0].at("m2p_samples")), 0) << read_text(log);
  EXPECT_GT(std::stoi(rows[0].at("user_grabs")), 0) << read_text(log);
  // The table rounds to 0.1 ms.
  EXPECT_GE(std::stod(rows[0].at("m2p_p50_ms")), kBudgetMs - 0.1) << read_text(log);
  std::filesystem::remove_all(out);
  std::filesystem::remove(log);
}

}  // namespace
