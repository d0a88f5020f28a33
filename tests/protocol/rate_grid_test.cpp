#include "protocol/rate_grid.hpp"

#include <stdexcept>

#include <gtest/gtest.h>

namespace aquapool::protocol {
namespace {

constexpr std::int64_t kDay = 86'400'000'000'000;

TEST(RateGridTest, InstantsAreExactMultiplesOfThePeriodRoundedToTheNanosecond) {
  const RateGrid display(60);
  EXPECT_EQ(display.at(0), 0);
  EXPECT_EQ(display.at(1), 16'666'667);
  EXPECT_EQ(display.at(2), 33'333'333);
  EXPECT_EQ(display.at(3), 50'000'000);
  EXPECT_EQ(display.at(-1), -16'666'667);
  EXPECT_EQ(RateGrid(59.94).at(1), 16'683'350) << "1 / 59.94 s";
  EXPECT_EQ(RateGrid(59.94).at(5994), 100'000'000'000);
}

TEST(RateGridTest, GridsWhoseRatesDivideOneAnotherMeetExactlyForAYearOfUptime) {
  const RateGrid commits(30), display(60), every_third(60, 3);
  for (const std::int64_t k : {std::int64_t{7}, std::int64_t{30} * 86'400 * 365}) {
    EXPECT_EQ(commits.at(k), display.at(2 * k));
    EXPECT_EQ(every_third.at(k), display.at(3 * k));
  }
  EXPECT_GT(commits.at(std::int64_t{30} * 86'400 * 365), 365 * kDay - 1);
}

TEST(RateGridTest, TheIndexAtOrAfterIsTheFirstInstantNotBeforeTheTime) {
  const RateGrid display(60);
  EXPECT_EQ(display.index_at_or_after(0), 0);
  EXPECT_EQ(display.index_at_or_after(1), 1);
  EXPECT_EQ(display.index_at_or_after(16'666'667), 1);
  EXPECT_EQ(display.index_at_or_after(16'666'668), 2);
  EXPECT_EQ(display.index_at_or_after(-16'666'667), -1);
  for (std::int64_t t = 100 * kDay; t < 100 * kDay + 100'000'000; t += 999'983) {
    const std::int64_t i = display.index_at_or_after(t);
    ASSERT_GE(display.at(i), t);
    ASSERT_LT(display.at(i - 1), t);
  }
}

TEST(RateGridTest, ARateOrMultipleOfZeroIsRefusedNamingBoth) {
  try {
    RateGrid bad(0.0, 2);
    FAIL() << "accepted a rate of 0";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "a rate grid needs a rate of at least 0.001 Hz and a multiple of at least 1, got 0.000000 Hz × 2");
  }
  EXPECT_THROW(RateGrid(60, 0), std::invalid_argument);
  EXPECT_THROW(RateGrid(-30), std::invalid_argument);
}

}  // namespace
}  // namespace aquapool::protocol
