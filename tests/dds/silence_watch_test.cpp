#include "client/dds/silence_watch.hpp"

#include <gtest/gtest.h>

namespace aquapool::client::dds {
namespace {

using namespace std::chrono_literals;
using Clock = SilenceWatch::Clock;

const Clock::time_point t0 = Clock::time_point{} + 100s;

// Signs of life from `member` every `gap`, from `from` up to and including `to`.
void beats(SilenceWatch& w, const std::string& member, Clock::time_point from, Clock::time_point to,
           Clock::duration gap) {
  for (auto t = from; t <= to; t += gap) w.heard(member, t);
}

bool is_silent(const SilenceWatch& w, const std::string& member, Clock::time_point now) {
  for (const auto& s : w.silent(now)) {
    if (s.member == member) return true;
  }
  return false;
}

TEST(SilenceWatchTest, AMemberKilledOnAQuietHostIsSilentAfterTheQuickestAllowance) {
  SilenceWatch w;
  beats(w, "a", t0, t0 + 2s, 10ms);
  const auto last = t0 + 2s;
  EXPECT_EQ(w.allowance("a"), Clock::duration{60ms});
  EXPECT_FALSE(is_silent(w, "a", last + 60ms));
  EXPECT_TRUE(is_silent(w, "a", last + 61ms));
  EXPECT_EQ(w.silent(last + 70ms).at(0).for_how_long, Clock::duration{70ms});
}

TEST(SilenceWatchTest, AMemberHeldUpOnABusyHostGetsThreeTimesItsLongestRecentGap) {
  SilenceWatch w;
  beats(w, "busy", t0, t0 + 500ms, 10ms);
  w.heard("busy", t0 + 545ms);  // held up for 45 ms once
  beats(w, "busy", t0 + 555ms, t0 + 1200ms, 10ms);
  const auto last = t0 + 1195ms;
  EXPECT_EQ(w.allowance("busy"), Clock::duration{135ms});
  EXPECT_FALSE(is_silent(w, "busy", last + 130ms)) << "alive but slow: not let go";
  EXPECT_TRUE(is_silent(w, "busy", last + 136ms));
}

TEST(SilenceWatchTest, ALongGapIsForgottenAfterTwoQuietWindows) {
  SilenceWatch w;
  beats(w, "a", t0, t0 + 200ms, 10ms);
  w.heard("a", t0 + 300ms);  // 100 ms gap
  EXPECT_EQ(w.allowance("a"), Clock::duration{300ms});
  beats(w, "a", t0 + 310ms, t0 + 1500ms, 10ms);  // the window of the gap is now the previous one
  EXPECT_EQ(w.allowance("a"), Clock::duration{300ms});
  beats(w, "a", t0 + 1510ms, t0 + 2500ms, 10ms);
  EXPECT_EQ(w.allowance("a"), Clock::duration{60ms});
}

TEST(SilenceWatchTest, AMemberHeardForLessThanAWindowGetsTheUnlearnedAllowance) {
  SilenceWatch w;
  beats(w, "new", t0, t0 + 500ms, 10ms);
  EXPECT_EQ(w.allowance("new"), Clock::duration{150ms});
  EXPECT_FALSE(is_silent(w, "new", t0 + 500ms + 100ms)) << "a start-up stall is not a kill";
  EXPECT_TRUE(is_silent(w, "new", t0 + 500ms + 151ms));
  beats(w, "new", t0 + 510ms, t0 + 1s, 10ms);
  EXPECT_EQ(w.allowance("new"), Clock::duration{60ms});
}

TEST(SilenceWatchTest, AMemberNeverHeardFromIsNeverSilentAndEachMemberHasItsOwnAllowance) {
  SilenceWatch w;
  EXPECT_TRUE(w.silent(t0 + 10s).empty());
  beats(w, "quiet-host", t0, t0 + 1s, 10ms);
  beats(w, "busy-host", t0, t0 + 1s, 40ms);
  const auto silent = w.silent(t0 + 1s + 100ms);
  ASSERT_EQ(silent.size(), 1u);
  EXPECT_EQ(silent[0].member, "quiet-host");
}

TEST(SilenceWatchTest, ASignTakenOutOfOrderTeachesNoGap) {
  SilenceWatch w;
  beats(w, "a", t0, t0 + 1s, 10ms);
  w.heard("a", t0 + 1s - 5ms);  // an arrival stamped before a heartbeat taken in the same poll
  EXPECT_EQ(w.allowance("a"), Clock::duration{60ms});
  EXPECT_FALSE(is_silent(w, "a", t0 + 1s + 60ms));
}

}  // namespace
}  // namespace aquapool::client::dds
