#pragma once
// The one way a test waits for something it cannot be told about: poll a condition
// until it holds, within a bound that only guards against a hang. The bound is never
// the thing checked, so it is generous (ASan and a busy 2-core machine); a test that
// must see time pass says so with a comment at its own sleep.
//
//   ASSERT_TRUE(test::eventually("the subscriber holds version 6", [&] { return held() == 6; }));
//
// Both run the condition on the calling thread, once per `interval`; a condition that
// blocks counts against the bound.

#include <chrono>
#include <cstddef>
#include <functional>
#include <string_view>

#include <gtest/gtest.h>

namespace aquapool::test {

// How long any test waits for one thing before it gives up.
inline constexpr std::chrono::milliseconds kHangGuard{30000};

struct PollBound {
  std::chrono::milliseconds time = kHangGuard;
  std::chrono::milliseconds interval{5};  // 0: poll without pausing (a race that must really race)
};

// How a poll ended: whether the condition held, and how many times it was asked.
struct PollResult {
  bool held = false;
  std::size_t polls = 0;
};

// Polls `condition` until it holds or `bound.time` has passed; it is asked at least
// once, and once more at the deadline.
PollResult poll_until(const std::function<bool()>& condition, PollBound bound = {});

// poll_until for an assertion: on failure the message names `what` was awaited, for
// how long and how many polls.
::testing::AssertionResult eventually(std::string_view what, const std::function<bool()>& condition,
                                      PollBound bound = {});

}  // namespace aquapool::test
