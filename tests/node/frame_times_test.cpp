#include "node/frame_times.hpp"

#include <gtest/gtest.h>

namespace aquapool::node {
namespace {

constexpr std::int64_t kMs = 1'000'000;

TEST(FrameTimesTest, P95IsOfTheLastSecondOnly) {
  FrameTimes t;
  EXPECT_EQ(t.p95_ns(), 0);
  for (int i = 0; i < 100; ++i) t.add(i * 10 * kMs, (i == 50 ? 90 : 10) * kMs);
  EXPECT_EQ(t.p95_ns(), 10 * kMs) << "one slow frame in a hundred is under the p95";
  for (int i = 0; i < 10; ++i) t.add(1000 * kMs + i * 10 * kMs, 30 * kMs);
  EXPECT_EQ(t.p95_ns(), 30 * kMs);
  t.add(5000 * kMs, 4 * kMs);
  EXPECT_EQ(t.p95_ns(), 4 * kMs) << "frames older than a second are forgotten";
}

TEST(FrameTimesTest, NeededMultipleGrowsAtOnceAndShrinksWithHysteresis) {
  const std::int64_t base = 16'666'667;
  struct Case {
    double p95_ms;
    std::uint32_t current, expected;
  };
  const Case cases[] = {
      {5, 1, 1},    {13.3, 1, 1},  // 13.3 × 1.25 = 16.6 fits one period
      {14, 1, 2},   {26, 1, 2},   {30, 1, 3},  // 30 × 1.25 = 37.5 needs three periods
      {30, 3, 3},   // 30 × 1.5 = 45 does not fit two periods (33.3): it stays at three
      {21, 3, 2},   // 21 × 1.5 = 31.5 does
      {40, 2, 3},   {0, 4, 1},
  };
  for (const auto& c : cases) {
    const auto p95 = static_cast<std::int64_t>(c.p95_ms * 1e6);
    EXPECT_EQ(needed_multiple(p95, base, c.current), c.expected) << c.p95_ms << " ms from " << c.current;
  }
}

}  // namespace
}  // namespace aquapool::node
