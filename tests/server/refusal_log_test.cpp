// What the server says about refused connections: the first at once, then at most
// one line a second with the count since the last.

#include "server/refusal_log.hpp"

#include <gtest/gtest.h>

namespace aquapool::server {
namespace {

constexpr std::int64_t kMs = 1'000'000;

TEST(RefusalLogTest, TheFirstRefusalIsSaidAtOnceAndAFloodOnceASecondWithItsCount) {
  struct Step {
    std::int64_t at_ms;
    std::optional<std::string> line;
  };
  const std::string why = "the server already has 64 connections";
  const Step steps[] = {
      {0, "refused a connection: " + why},
      {1, std::nullopt},
      {500, std::nullopt},
      {999, std::nullopt},
      {1000, "refused 4 connections in the last 1.0 s: " + why},  // 1, 500, 999 and this one
      {1200, std::nullopt},
      {3500, "refused 2 connections in the last 2.5 s: " + why},
      {6000, "refused a connection: " + why},  // alone in its interval: said as one
  };
  RefusalLog log;
  for (const auto& step : steps) EXPECT_EQ(log.refused(step.at_ms * kMs, why), step.line) << "at " << step.at_ms << " ms";
}

}  // namespace
}  // namespace aquapool::server
