#include "bench/harness/stats.hpp"

#include <gtest/gtest.h>

namespace aquapool::bench::harness {
namespace {

TEST(StatsTest, NearestRankPercentiles) {
  std::vector<double> samples;
  for (int i = 100; i >= 1; --i) samples.push_back(i);
  const auto s = summarize(samples);
  EXPECT_EQ(s.count, 100u);
  EXPECT_EQ(s.p50, 50);
  EXPECT_EQ(s.p99, 99);
  EXPECT_EQ(s.max, 100);
  EXPECT_EQ(s.min, 1);
  EXPECT_EQ(summarize({}).count, 0u);
}

}  // namespace
}  // namespace aquapool::bench::harness
