// aquapool-bench compare --quick with the real binaries: aquapoold, redis-server,
// the DDS and ZeroMQ peers, subscriber and display processes on loopback. It checks
// that every system has its rows and that what they report is consistent — not the
// speed of this machine. A system is skipped only where its row says its package is
// missing.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <iostream>
#include <map>
#include <set>

#include "tests/bench/bench_output.hpp"
#include "tests/support/process.hpp"

namespace {

using aquapool::bench::test::read_csv;

// Under this test's ctest TIMEOUT (300 s): a run that hangs is killed and shows its output.
constexpr std::chrono::seconds kCompareRunBound{290};

bool package_missing(const std::map<std::string, std::string>& row) {
  const auto& note = row.at("note");
  return note.rfind("not built", 0) == 0 || note.find("is not installed") != std::string::npos;
}

const std::set<std::string> kSystems{"aquapool-tcp", "aquapool-dds", "redis", "zeromq"};

TEST(CompareIntegrationTest, QuickRunHasEveryRowOfEverySystem) {
  const auto out = std::filesystem::temp_directory_path() / ("aquapool-compare-" + std::to_string(getpid()));
  const auto bench = aquapool::test::run({AQUAPOOL_BENCH, "compare", "--quick", "--out", out.string()}, kCompareRunBound);
  ASSERT_EQ(bench.exit_code, 0) << bench.output;

  const auto fanout = read_csv(out / "compare_fanout.csv");
  ASSERT_EQ(fanout.size(), kSystems.size() * 2) << "--quick: 1 and 3 subscribers x 100 floats per system";
  std::set<std::string> seen;
  for (const auto& row : fanout) {
    const auto& system = row.at("system");
    seen.insert(system);
    if (package_missing(row)) {
      std::cout << "[ SKIPPED  ] " << system << ": " << row.at("note") << "\n";
      continue;
    }
    EXPECT_EQ(row.at("note"), "") << system;
    const int subscribers = std::stoi(row.at("subscribers"));
    const int sent = std::stoi(row.at("sent")), delivered = std::stoi(row.at("delivered")), lost = std::stoi(row.at("lost"));
    EXPECT_GT(sent, 0) << system;
    EXPECT_EQ(delivered + lost, sent * subscribers) << system;
    EXPECT_GT(delivered, 0) << system;
    EXPECT_LE(std::stod(row.at("p50_us")), std::stod(row.at("p99_us"))) << system;
    EXPECT_LE(std::stod(row.at("p99_us")), std::stod(row.at("max_us"))) << system;
    EXPECT_GT(std::stod(row.at("p50_us")), 0.0) << system;
  }
  EXPECT_EQ(seen, kSystems);

  const auto coherence = read_csv(out / "compare_coherence.csv");
  ASSERT_EQ(coherence.size(), kSystems.size() * 2) << "free and locked per system";
  seen.clear();
  for (const auto& row : coherence) {
    const auto& system = row.at("system");
    seen.insert(system + "/" + row.at("mode"));
    if (package_missing(row)) continue;
    EXPECT_EQ(row.at("note"), "") << system;
    const int samples = std::stoi(row.at("samples")), missing = std::stoi(row.at("missing"));
    EXPECT_EQ(samples + missing, 10) << system << " " << row.at("mode");
    EXPECT_GT(samples, 0) << system << " " << row.at("mode");
    EXPECT_LE(std::stoi(row.at("out_of_sync")), samples) << system;
    EXPECT_EQ(std::stoi(row.at("1_step")) + std::stoi(row.at("2+_steps")), std::stoi(row.at("out_of_sync"))) << system;
    EXPECT_GT(std::stod(row.at("min_display_fps")), 0.0) << system;
  }
  EXPECT_EQ(seen.size(), kSystems.size() * 2);
  EXPECT_TRUE(std::filesystem::exists(out / "compare_p99_100_floats.dat"));
  std::filesystem::remove_all(out);
}

TEST(CompareIntegrationTest, AnUnknownSystemIsRefusedByName) {
  const auto bench = aquapool::test::run({AQUAPOOL_BENCH, "compare", "--quick", "--systems", "mqtt"});
  EXPECT_NE(bench.exit_code, 0);
  EXPECT_NE(bench.output.find("mqtt"), std::string::npos) << bench.output;
}

}  // namespace
