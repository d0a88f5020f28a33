#include "client/clock_sync.hpp"

#include <gtest/gtest.h>

namespace aquapool::client {
namespace {

constexpr std::int64_t kMs = 1'000'000;

// A ping sent at client time t1 to a server whose clock runs `offset` ahead, taking
// `up` ns to arrive, `process` ns at the server and `down` ns to return.
ClockSample exchange(std::int64_t t1, std::int64_t offset, std::int64_t up, std::int64_t down,
                     std::int64_t process = 10'000) {
  const std::int64_t t2 = t1 + up + offset;
  const std::int64_t t3 = t2 + process;
  const std::int64_t t4 = t3 - offset + down;
  return {t1, t2, t3, t4};
}

TEST(ClockSyncTest, NoSamplesMeansNoEstimate) {
  const ClockSync sync;
  EXPECT_EQ(sync.estimate().samples, 0u);
  EXPECT_EQ(sync.estimate().offset_ns, 0);
}

TEST(ClockSyncTest, SymmetricDelayGivesTheExactOffset) {
  ClockSync sync;
  sync.add(exchange(100 * kMs, 42 * kMs, 3 * kMs, 3 * kMs));
  const auto estimate = sync.estimate();
  EXPECT_EQ(estimate.offset_ns, 42 * kMs);
  EXPECT_EQ(estimate.rtt_ns, 6 * kMs);
  EXPECT_EQ(estimate.samples, 1u);
}

TEST(ClockSyncTest, AsymmetricDelayBiasesByHalfTheDifference) {
  ClockSync sync;
  sync.add(exchange(0, -5 * kMs, 8 * kMs, 2 * kMs));
  EXPECT_EQ(sync.estimate().offset_ns, -5 * kMs + 3 * kMs);
}

TEST(ClockSyncTest, MinimumRoundTripSampleWinsOverQueuedOutliers) {
  ClockSync sync;
  const std::int64_t offset = 7 * kMs;
  // Outliers: one leg stuck in a queue for tens of ms, which would pull a plain
  // average far off.
  sync.add(exchange(0, offset, 40 * kMs, 1 * kMs));
  sync.add(exchange(10 * kMs, offset, 1 * kMs, 60 * kMs));
  sync.add(exchange(20 * kMs, offset, 200'000, 200'000));  // the clean one
  sync.add(exchange(30 * kMs, offset, 25 * kMs, 2 * kMs));
  const auto estimate = sync.estimate();
  EXPECT_EQ(estimate.offset_ns, offset);
  EXPECT_EQ(estimate.rtt_ns, 400'000);
  EXPECT_EQ(estimate.samples, 4u);
}

TEST(ClockSyncTest, OldSamplesLeaveTheWindow) {
  ClockSync sync(3);
  sync.add(exchange(0, 1 * kMs, 100'000, 100'000));  // best, but about to fall out
  for (int i = 1; i <= 3; ++i) sync.add(exchange(i * kMs, 2 * kMs, 1 * kMs, 1 * kMs));
  const auto estimate = sync.estimate();
  EXPECT_EQ(estimate.samples, 3u);
  EXPECT_EQ(estimate.offset_ns, 2 * kMs);
}

TEST(ClockSyncTest, NegativeRoundTripIsDropped) {
  ClockSync sync;
  sync.add({100, 50, 60, 90});  // t4 − t1 < t3 − t2: impossible, would win the filter
  EXPECT_EQ(sync.estimate().samples, 0u);
}

// One clock: a queued leg would bias any estimate (here by 3 ms), but the offset is 0.
TEST(ClockSyncTest, AServerOnThisClockIsAtOffsetZeroWhateverTheDelays) {
  ClockSync sync;
  ClockSample skewed = exchange(0, 0, 8 * kMs, 2 * kMs);
  skewed.same_clock = true;
  sync.add(skewed);
  const auto estimate = sync.estimate();
  EXPECT_EQ(estimate.offset_ns, 0);
  EXPECT_TRUE(estimate.same_clock);
  EXPECT_EQ(estimate.rtt_ns, 10 * kMs);
}

TEST(ClockSyncTest, EstimateModeEstimatesEvenOnOneClock) {
  ClockSync sync(16, ClockMode::Estimate);
  ClockSample skewed = exchange(0, 0, 8 * kMs, 2 * kMs);
  skewed.same_clock = true;
  sync.add(skewed);
  EXPECT_EQ(sync.estimate().offset_ns, 3 * kMs);
  EXPECT_FALSE(sync.estimate().same_clock);
}

// The newest pong speaks for the server: one that moved to another host is estimated.
TEST(ClockSyncTest, AServerThatIsNoLongerOnThisClockIsEstimatedAgain) {
  ClockSync sync;
  ClockSample here = exchange(0, 0, kMs, kMs);
  here.same_clock = true;
  sync.add(here);
  sync.add(exchange(10 * kMs, 42 * kMs, 2 * kMs, 2 * kMs));
  EXPECT_EQ(sync.estimate().offset_ns, 42 * kMs);
  EXPECT_FALSE(sync.estimate().same_clock);
}

TEST(ClockSyncTest, ResetForgetsEverything) {
  ClockSync sync;
  sync.add(exchange(0, kMs, kMs, kMs));
  sync.reset();
  EXPECT_EQ(sync.estimate().samples, 0u);
}

}  // namespace
}  // namespace aquapool::client
