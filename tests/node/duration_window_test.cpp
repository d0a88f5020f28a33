#include "node/duration_window.hpp"

#include <gtest/gtest.h>

namespace aquapool::node {
namespace {

constexpr std::int64_t kMs = 1'000'000;

TEST(DurationWindowTest, P95IsOfTheLastSecondOnly) {
  DurationWindow t;
  EXPECT_EQ(t.p95_ns(), 0);
  for (int i = 0; i < 100; ++i) t.add(i * 10 * kMs, (i == 50 ? 90 : 10) * kMs);
  EXPECT_EQ(t.p95_ns(), 10 * kMs) << "one slow frame in a hundred is under the p95";
  EXPECT_EQ(t.max_ns(), 90 * kMs);
  for (int i = 0; i < 10; ++i) t.add(1000 * kMs + i * 10 * kMs, 30 * kMs);
  EXPECT_EQ(t.p95_ns(), 30 * kMs);
  t.add(5000 * kMs, 4 * kMs);
  EXPECT_EQ(t.p95_ns(), 4 * kMs) << "frames older than a second are forgotten";
}

TEST(DurationWindowTest, NeededMultipleGrowsAtOnceAndShrinksWithHysteresis) {
  const std::int64_t base = 16'666'667;
  struct Case {
    double p95_ms;
    std::uint32_t current, expected;
  };
  const Case cases[] = {
      {5, 1, 1},    {11, 1, 1},   // 11 × 1.5 = 16.5 fits one period
      {12, 1, 2},   {22, 1, 2},   {23, 1, 3},  // 23 × 1.5 = 34.5 needs three periods
      {20, 3, 3},   // 20 × 2 = 40 does not fit two periods (33.3): it stays at three
      {16, 3, 2},   // 16 × 2 = 32 does
      {40, 2, 4},   {0, 4, 1},
  };

  for (const auto& c : cases) {
    const auto p95 = static_cast<std::int64_t>(c.p95_ms * 1e6);
    EXPECT_EQ(needed_multiple(p95, base, c.current), c.expected) << c.p95_ms << " ms from " << c.current;
  }
}

TEST(DurationWindowTest, TheGridAlsoHoldsTheSlowestFrameOfTheLastSecond) {
  const std::int64_t base = 16'666'667;
  EXPECT_EQ(grid_multiple_for(10 * kMs, 16 * kMs, base, 1), 1u);
  EXPECT_EQ(grid_multiple_for(10 * kMs, 17 * kMs, base, 1), 2u) << "one frame of 17 ms would be shown late";
  EXPECT_EQ(grid_multiple_for(20 * kMs, 40 * kMs, base, 2), 3u) << "the p95 asks for 2, the slowest frame for 3";
  EXPECT_EQ(grid_multiple_for(20 * kMs, 20 * kMs, base, 3), 3u) << "the p95's hysteresis still holds";
}

}  // namespace
}  // namespace aquapool::node
