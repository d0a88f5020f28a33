// Impossible parameters to aquapool-bench: each run stops before it measures, with a
// non-zero exit and a message that names the option.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "tests/support/process.hpp"

namespace {

constexpr std::chrono::seconds kRunBound{30};

TEST(BenchOptionsIntegrationTest, ImpossibleParametersAreRefusedNamingTheOption) {
  const struct {
    std::vector<std::string> args;
    const char* named;
  } cases[] = {
      {{"fanout", "--rate", "0"}, "--rate"},  // the commit period is 1 / rate
      {{"fanout", "--rate", "-5"}, "--rate"},
      {{"fanout", "--seconds", "0"}, "--seconds"},
      {{"fanout", "--subscribers", "0"}, "--subscribers"},
      {{"fanout", "--floats", "0"}, "--floats"},
      {{"fanout", "--floats", "100", "--elements", "3"}, "--elements"},
      {{"badclients", "--seconds", "-1"}, "--seconds"},
  };
  for (const auto& c : cases) {
    std::vector<std::string> argv{AQUAPOOL_BENCH};
    argv.insert(argv.end(), c.args.begin(), c.args.end());
    argv.insert(argv.end(), {"--out", ::testing::TempDir() + "bench-options"});
    const auto run = aquapool::test::run(argv, kRunBound);
    const auto what = c.args[0] + " " + c.args[1] + " " + c.args[2];
    EXPECT_NE(run.exit_code, 0) << what << ": " << run.output;
    EXPECT_NE(run.output.find(c.named), std::string::npos) << what << ": " << run.output;
    EXPECT_EQ(run.output.find("wrote"), std::string::npos) << what << " measured: " << run.output;
  }
}

}  // namespace
