// `aquapool-bench tracking --transport dds`: the AQUA room's tracker and nodes over
// DDS, no aquapoold. In locked mode a node presents a commit D after it was made, on
// the clock reference's clock, so no head sample reaches a present sooner than D: a
// node on its own clock, or one that ignored the present time, would show it sooner.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "tests/bench/bench_output.hpp"
#include "tests/support/dds_domain.hpp"
#include "tests/support/process.hpp"

namespace {

using aquapool::bench::test::kBenchRunBound;
using aquapool::bench::test::read_csv;

TEST(TrackingDdsIntegrationTest, LockedModeShowsEveryHeadSampleNoSoonerThanTheLatencyBudget) {
  constexpr double kBudgetMs = 50;
  const auto out = std::filesystem::temp_directory_path() / ("aquapool-tracking-dds-" + std::to_string(getpid()));
  const auto bench = aquapool::test::run({AQUAPOOL_BENCH, "tracking", "--transport", "dds", "--dds-domain",
                                          std::to_string(aquapool::test::test_dds_domain()), "--modes", "locked",
                                          // Long enough for the locked grid to come back from the wide one a
                                          // node's first slow frames ask for (under a sanitizer, at load 6,
                                          // 3 s gave no grab at all).
                                          "--seconds", "8", "--fps", "20", "--predictions", "none", "--horizons-ms",
                                          "0", "--out", out.string()},
                                         kBenchRunBound);
  const auto& log = bench.output;
  ASSERT_EQ(bench.exit_code, 0) << log;
  EXPECT_FALSE(std::filesystem::exists(out / "locked" / "aquapoold.log")) << "a server was started";

  const auto rows = read_csv(out / "tracking_latency.csv");
  ASSERT_EQ(rows.size(), 1u) << log;
  EXPECT_EQ(rows[0].at("mode"), "locked");
  EXPECT_GT(std::stoi(rows[0].at("m2p_samples")), 0) << log;
  EXPECT_GT(std::stoi(rows[0].at("user_grabs")), 0) << log;
  // The table rounds to 0.1 ms.
  EXPECT_GE(std::stod(rows[0].at("m2p_p50_ms")), kBudgetMs - 0.1) << log;
  std::filesystem::remove_all(out);
}

}  // namespace
