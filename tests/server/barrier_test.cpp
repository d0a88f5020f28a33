#include "server/barrier.hpp"

#include <gtest/gtest.h>

namespace aquapool::server {
namespace {

using namespace std::chrono_literals;

class BarrierTest : public ::testing::Test {
 protected:
  BarrierBoard board{1s};
  BarrierClock::time_point t0 = BarrierClock::time_point{} + 100s;
};

TEST_F(BarrierTest, ReleasesWhenExpectedMembersArriveWithTheSmallestVersion) {
  EXPECT_TRUE(board.arrive(1, "wall", 10, 7, 3, t0).empty());
  EXPECT_TRUE(board.arrive(2, "wall", 10, 5, 3, t0).empty());
  const auto events = board.arrive(3, "wall", 10, 9, 3, t0);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].group, "wall");
  EXPECT_EQ(events[0].frame, 10u);
  EXPECT_EQ(events[0].version, 5u);
  EXPECT_EQ(events[0].members, (std::vector<MemberId>{1, 2, 3}));
  EXPECT_FALSE(events[0].timed_out);
  EXPECT_EQ(board.pending_count(), 0u);
}

TEST_F(BarrierTest, ArrivingTwiceCountsOnce) {
  EXPECT_TRUE(board.arrive(1, "g", 1, 0, 2, t0).empty());
  EXPECT_TRUE(board.arrive(1, "g", 1, 0, 2, t0).empty());
  EXPECT_EQ(board.arrive(2, "g", 1, 0, 2, t0).size(), 1u);
}

TEST_F(BarrierTest, GroupsAreIndependent) {
  EXPECT_TRUE(board.arrive(1, "left", 1, 0, 2, t0).empty());
  EXPECT_TRUE(board.arrive(2, "right", 1, 0, 2, t0).empty());
  EXPECT_EQ(board.pending_count(), 2u);
}

TEST_F(BarrierTest, AMemberThatLeavesReleasesTheOthers) {
  board.arrive(1, "g", 1, 0, 3, t0);
  board.arrive(2, "g", 1, 0, 3, t0);
  board.arrive(3, "g", 1, 0, 3, t0);  // frame 1 released; all three are members now
  EXPECT_TRUE(board.arrive(1, "g", 2, 0, 3, t0).empty());
  EXPECT_TRUE(board.arrive(2, "g", 2, 0, 3, t0).empty());
  const auto events = board.remove_member(3);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].frame, 2u);
  EXPECT_EQ(events[0].members, (std::vector<MemberId>{1, 2}));
  // And the next frames do not wait for it either.
  EXPECT_TRUE(board.arrive(1, "g", 3, 0, 3, t0).empty());
  EXPECT_EQ(board.arrive(2, "g", 3, 0, 3, t0).size(), 1u);
}

TEST_F(BarrierTest, AnArrivedMemberThatLeavesIsNotReleasedAndStillCounted) {
  board.arrive(1, "g", 1, 0, 2, t0);
  board.arrive(2, "g", 1, 0, 2, t0);
  board.arrive(1, "g", 2, 0, 2, t0);
  const auto events = board.remove_member(1);
  EXPECT_TRUE(events.empty());  // member 2 has not arrived for frame 2 yet
  const auto released = board.arrive(2, "g", 2, 0, 2, t0);
  ASSERT_EQ(released.size(), 1u);
  EXPECT_EQ(released[0].members, (std::vector<MemberId>{2}));
}

TEST_F(BarrierTest, ANewMemberReplacesOneThatLeft) {
  board.arrive(1, "g", 1, 0, 2, t0);
  board.arrive(2, "g", 1, 0, 2, t0);
  board.remove_member(2);
  // Member 3 (node 2 restarted) joins: the group waits for two members again.
  EXPECT_TRUE(board.arrive(3, "g", 2, 0, 2, t0).empty());
  EXPECT_EQ(board.arrive(1, "g", 2, 0, 2, t0).size(), 1u);
}

TEST_F(BarrierTest, TimesOutWithWhoeverArrived) {
  board.arrive(1, "g", 1, 4, 3, t0);
  board.arrive(2, "g", 1, 6, 3, t0 + 500ms);
  ASSERT_EQ(board.next_deadline(), t0 + 1s);  // measured from the first arrival
  EXPECT_TRUE(board.expire(t0 + 999ms).empty());
  const auto events = board.expire(t0 + 1s);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_TRUE(events[0].timed_out);
  EXPECT_EQ(events[0].version, 4u);
  EXPECT_EQ(events[0].members, (std::vector<MemberId>{1, 2}));
  EXPECT_FALSE(board.next_deadline().has_value());
}

TEST_F(BarrierTest, ALateArrivalForAReleasedFrameIsReleasedAtOnce) {
  board.arrive(1, "g", 5, 0, 2, t0);
  board.expire(t0 + 2s);
  const auto events = board.arrive(2, "g", 5, 3, 2, t0 + 3s);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].members, (std::vector<MemberId>{2}));
  EXPECT_EQ(board.pending_count(), 0u);
}

TEST_F(BarrierTest, AHungMemberCostsOneTimeoutAndIsReadmittedWhenItArrivesAgain) {
  board.arrive(1, "g", 1, 0, 3, t0);
  board.arrive(2, "g", 1, 0, 3, t0);
  board.arrive(3, "g", 1, 0, 3, t0);  // all three once
  board.arrive(1, "g", 2, 0, 3, t0 + 10ms);
  board.arrive(2, "g", 2, 0, 3, t0 + 10ms);  // 3 hangs
  const auto timed_out = board.expire(t0 + 1010ms);
  ASSERT_EQ(timed_out.size(), 1u);
  EXPECT_TRUE(timed_out[0].timed_out);

  board.arrive(1, "g", 3, 0, 3, t0 + 1020ms);
  const auto without_it = board.arrive(2, "g", 3, 0, 3, t0 + 1020ms);
  ASSERT_EQ(without_it.size(), 1u) << "frame 3 must not wait for the lapsed member";
  EXPECT_FALSE(without_it[0].timed_out);
  EXPECT_EQ(without_it[0].members, (std::vector<MemberId>{1, 2}));

  EXPECT_EQ(board.arrive(3, "g", 4, 0, 3, t0 + 1030ms).size(), 0u);
  EXPECT_EQ(board.arrive(1, "g", 4, 0, 3, t0 + 1030ms).size(), 0u) << "re-admitted: frame 4 waits for all three";
  const auto all_three = board.arrive(2, "g", 4, 0, 3, t0 + 1030ms);
  ASSERT_EQ(all_three.size(), 1u);
  EXPECT_EQ(all_three[0].members, (std::vector<MemberId>{3, 1, 2}));
}

TEST_F(BarrierTest, AnExpectedMemberThatNeverJoinedIsWaitedForOnlyOnce) {
  board.arrive(1, "g", 1, 0, 2, t0);
  ASSERT_EQ(board.expire(t0 + 1s).size(), 1u);
  EXPECT_EQ(board.arrive(1, "g", 2, 0, 2, t0 + 1s).size(), 1u);
}

TEST_F(BarrierTest, AMemberThatRestartsFromFrameZeroIsToldTheGroupsFrameAndVersion) {
  board.arrive(1, "g", 7, 5, 1, t0);
  const auto events = board.arrive(2, "g", 0, 9, 2, t0 + 1ms);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].frame, 7u);
  EXPECT_EQ(events[0].version, 5u) << "the version frame 7 drew, not the newcomer's own";
  EXPECT_EQ(events[0].members, (std::vector<MemberId>{2}));
  board.arrive(1, "g", 8, 0, 2, t0 + 2ms);
  EXPECT_EQ(board.arrive(2, "g", 8, 0, 2, t0 + 2ms).size(), 1u) << "both meet at the next frame";
}

TEST_F(BarrierTest, ExpectingOneReleasesImmediately) {
  EXPECT_EQ(board.arrive(1, "solo", 1, 0, 1, t0).size(), 1u);
}

}  // namespace
}  // namespace aquapool::server
