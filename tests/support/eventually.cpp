#include "tests/support/eventually.hpp"

#include <thread>

namespace aquapool::test {

PollResult poll_until(const std::function<bool()>& condition, PollBound bound) {
  const auto deadline = std::chrono::steady_clock::now() + bound.time;
  PollResult result;
  for (;;) {
    const bool last = std::chrono::steady_clock::now() >= deadline;
    ++result.polls;
    if (condition()) {
      result.held = true;
      return result;
    }
    if (last) return result;
    if (bound.interval.count() > 0) std::this_thread::sleep_for(bound.interval);
  }
}

::testing::AssertionResult eventually(std::string_view what, const std::function<bool()>& condition,
                                      PollBound bound) {
  const auto result = poll_until(condition, bound);
  if (result.held) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "gave up after " << bound.time.count() << " ms (" << result.polls
                                       << " polls) waiting for " << what;
}

}  // namespace aquapool::test
