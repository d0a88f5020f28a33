#include "console/step_watch.hpp"

#include <gtest/gtest.h>

namespace aquapool::console {
namespace {

constexpr std::int64_t kMs = 1'000'000;

// Frames at `times` (ms) drawing `versions`.
std::vector<node::FrameInfo> frames(std::vector<std::int64_t> times, std::vector<std::uint64_t> versions) {
  std::vector<node::FrameInfo> out;
  for (std::size_t i = 0; i < times.size(); ++i) out.push_back({.frame = i, .present_time_ns = times[i] * kMs, .version = versions[i]});
  return out;
}

std::vector<DisplayView> live(std::size_t n) {
  std::vector<DisplayView> views(n);
  for (auto& v : views) v.stale = false;
  return views;
}

TEST(StepWatchTest, DisplaysShowingTheSameVersionAtOneInstantAreInStep) {
  StepWatch watch;
  auto views = live(3);
  // Each display's newest frame differs, but at 20 ms (the oldest newest frame) all showed version 2.
  watch.check(views, {frames({10, 20}, {1, 2}), frames({15, 25}, {2, 3}), frames({5, 30}, {2, 3})}, 100 * kMs);
  for (const auto& v : views) EXPECT_FALSE(v.out_of_step);
  EXPECT_EQ(watch.count().checks_last_minute, 1u);
  EXPECT_EQ(watch.count().out_of_step_last_minute, 0u);
}

TEST(StepWatchTest, TheDisplayNotShowingWhatMostShowIsOutOfStep) {
  StepWatch watch;
  auto views = live(3);
  // At 20 ms the first two showed version 2, the third still version 1.
  watch.check(views, {frames({10, 20}, {1, 2}), frames({20}, {2}), frames({15, 25}, {1, 2})}, 100 * kMs);
  EXPECT_FALSE(views[0].out_of_step);
  EXPECT_FALSE(views[1].out_of_step);
  EXPECT_TRUE(views[2].out_of_step);
  EXPECT_EQ(watch.count().out_of_step_last_minute, 1u);
}

TEST(StepWatchTest, StaleDisplaysTakeNoPartAndOneDisplaySaysNothing) {
  StepWatch watch;
  auto views = live(2);
  views[1].stale = true;
  watch.check(views, {frames({10}, {1}), frames({10}, {7})}, 100 * kMs);
  EXPECT_FALSE(views[0].out_of_step);
  EXPECT_FALSE(views[1].out_of_step);
  EXPECT_EQ(watch.count().checks_total, 0u);
}

TEST(StepWatchTest, AnInstantIsCountedOnceAndTheCountForgetsAfterAMinute) {
  StepWatch watch;
  auto views = live(2);
  const auto apart = std::vector{frames({10}, {1}), frames({10}, {2})};
  watch.check(views, apart, 1000 * kMs);
  watch.check(views, apart, 1100 * kMs);  // the same instant: not a new check, marks kept
  EXPECT_EQ(watch.count().checks_total, 1u);
  EXPECT_TRUE(views[0].out_of_step != views[1].out_of_step);
  watch.check(views, {frames({10, 40}, {1, 3}), frames({10, 40}, {2, 3})}, 2000 * kMs);
  EXPECT_EQ(watch.count().checks_total, 2u);
  EXPECT_EQ(watch.count().out_of_step_last_minute, 1u);
  watch.check(views, {frames({70}, {4}), frames({70}, {4})}, 61'500 * kMs);  // the first check is over a minute old
  EXPECT_EQ(watch.count().checks_last_minute, 2u);
  EXPECT_EQ(watch.count().out_of_step_last_minute, 0u);
  EXPECT_EQ(watch.count().out_of_step_total, 1u);
}

}  // namespace
}  // namespace aquapool::console
