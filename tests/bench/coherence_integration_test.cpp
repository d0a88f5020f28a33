// A short coherence run of the real binaries: aquapoold, the animator and two render
// nodes on loopback, grabbed 20 times in each sync mode. It checks the machinery —
// taps, grabber, classifier, CSV — not the speed of this machine.

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <map>

#include "tests/bench/bench_output.hpp"

namespace {

using aquapool::bench::test::read_csv;

TEST(CoherenceIntegrationTest, TestBRunsInEveryModeAndTheTwoClassificationsAgree) {
  const auto out = std::filesystem::temp_directory_path() / ("aquapool-coherence-" + std::to_string(getpid()));
  const std::string command = std::string(AQUAPOOL_BENCH) + " coherence --tests B --rates 30 --grabs 20 --width 320 --height 240 --out " +
                              out.string() + " > " + (out.string() + ".log") + " 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0) << "see " << out.string() << ".log";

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
    // Pixel counts and tap versions are two independent readings of the same grabs.
    EXPECT_GE(std::stod(row.at("version_agree_%")), 90.0) << row.at("mode");
    EXPECT_GT(std::stod(row.at("min_node_fps")), 0.0) << row.at("mode");
  }
  EXPECT_EQ(modes, (std::vector<std::string>{"free", "locked", "barrier"}));
  std::filesystem::remove_all(out);
  std::filesystem::remove(out.string() + ".log");
}

}  // namespace
