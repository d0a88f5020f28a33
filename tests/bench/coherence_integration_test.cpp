// A short coherence run of the real binaries: aquapoold, the animator and two render
// nodes on loopback, grabbed 20 times in each sync mode. It checks the machinery —
// taps, grabber, classifier, CSV — not the speed of this machine.

#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <map>

#include "tests/bench/bench_output.hpp"
#include "tests/support/process.hpp"
#include "tests/support/xvfb.hpp"

namespace {

using aquapool::bench::test::kBenchRunBound;
using aquapool::bench::test::read_csv;

TEST(CoherenceIntegrationTest, TestBRunsInEveryModeAndTheTwoClassificationsAgree) {
  const auto out = std::filesystem::temp_directory_path() / ("aquapool-coherence-" + std::to_string(getpid()));
  const auto bench = aquapool::test::run({AQUAPOOL_BENCH, "coherence", "--tests", "B", "--rates", "30", "--grabs", "20",
                                         "--repeats", "2", "--width", "320", "--height", "240", "--out", out.string()},
                                        kBenchRunBound);
  ASSERT_EQ(bench.exit_code, 0) << bench.output;

  const auto rows = read_csv(out / "coherence.csv");
  ASSERT_EQ(rows.size(), 3u);
  std::vector<std::string> modes;
  for (const auto& row : rows) {
    modes.push_back(row.at("mode"));
    const int grabs = std::stoi(row.at("grabs")), missing = std::stoi(row.at("missing"));
    EXPECT_EQ(grabs + missing, 20) << row.at("mode");
    // How many grabs find their frame still in the taps depends on this machine's
    // speed (a sanitizer build grabs slowly); that some do is the machinery's part.
    EXPECT_GT(grabs, 0) << row.at("mode");
    EXPECT_LE(std::stoi(row.at("out_of_sync")), grabs);
    // Two runs a cell: the median lies within their spread.
    EXPECT_EQ(row.at("runs"), "2") << row.at("mode");
    EXPECT_LE(std::stoi(row.at("out_of_sync_min")), std::stoi(row.at("out_of_sync"))) << row.at("mode");
    EXPECT_LE(std::stoi(row.at("out_of_sync")), std::stoi(row.at("out_of_sync_max"))) << row.at("mode");
    // Locked mode says which grid its frames lay on: a whole number of display periods.
    if (row.at("mode") == "locked") {
      const double grid_hz = std::stod(row.at("grid_hz"));  // printed to 0.1 Hz
      const double periods = std::round(60.0 / grid_hz);
      EXPECT_GE(periods, 1.0) << row.at("grid_hz");
      EXPECT_NEAR(grid_hz, 60.0 / periods, 0.051) << row.at("grid_hz");
    }
    // Pixel counts and tap versions are two independent readings of the same grabs.
    EXPECT_GE(std::stod(row.at("version_agree_%")), 90.0) << row.at("mode");
    EXPECT_GT(std::stod(row.at("min_node_fps")), 0.0) << row.at("mode");
  }
  EXPECT_EQ(modes, (std::vector<std::string>{"free", "locked", "barrier"}));
  EXPECT_NE(bench.output.find("grab instants: one at random in each 50 ms slot, seed "), std::string::npos);
  std::filesystem::remove_all(out);
}

// The paper's set-up under Xvfb: the two nodes in windows side by side, the screen read
// at each instant beside the taps. Checks that the screen grab happens and is counted,
// not how often the windows agree (that is the bench's figure).
TEST(CoherenceIntegrationTest, TheScreenGrabberReadsTheWindowsBesideTheTaps) {
  if (!aquapool::test::Xvfb::installed()) GTEST_SKIP() << aquapool::test::Xvfb::kMissing;
  const aquapool::test::Xvfb xvfb("640x240x24");
  const std::string& display = xvfb.display();
  const auto out = std::filesystem::temp_directory_path() / ("aquapool-screen-" + std::to_string(getpid()));
  const auto bench = aquapool::test::run({"/usr/bin/env", "DISPLAY=" + display, AQUAPOOL_BENCH, "coherence", "--tests",
                                          "B", "--rates", "30", "--modes", "barrier", "--grabs", "20", "--repeats", "1",
                                          "--width", "320", "--height", "240", "--grab", "screen", "--out",
                                          out.string()},
                                         kBenchRunBound);
  ASSERT_EQ(bench.exit_code, 0) << bench.output;
  const auto rows = read_csv(out / "coherence.csv");
  ASSERT_EQ(rows.size(), 1u);
  const int grabs = std::stoi(rows[0].at("grabs"));
  ASSERT_GT(grabs, 0) << bench.output;
  EXPECT_LE(std::stoi(rows[0].at("screen_out_of_sync")), grabs);
  const double agree = std::stod(rows[0].at("screen_tap_agree_%"));
  EXPECT_GE(agree, 0.0);
  EXPECT_LE(agree, 100.0);
  std::filesystem::remove_all(out);
}

TEST(CoherenceIntegrationTest, AScreenTooSmallForTheWindowsIsNamedWithTheSizeItNeeds) {
  if (!aquapool::test::Xvfb::installed()) GTEST_SKIP() << aquapool::test::Xvfb::kMissing;
  const aquapool::test::Xvfb xvfb("400x240x24");
  const std::string& display = xvfb.display();
  const auto bench = aquapool::test::run({"/usr/bin/env", "DISPLAY=" + display, AQUAPOOL_BENCH, "coherence", "--tests",
                                          "B", "--rates", "30", "--modes", "barrier", "--grabs", "5", "--repeats", "1",
                                          "--width", "320", "--height", "240", "--grab", "screen", "--out",
                                          (std::filesystem::temp_directory_path() / "aquapool-screen-small").string()},
                                         kBenchRunBound);
  EXPECT_NE(bench.exit_code, 0);
  EXPECT_NE(bench.output.find("the X screen is 400x240; 2 windows of 320x240 side by side need 640x240"),
            std::string::npos)
      << bench.output;
}

}  // namespace
