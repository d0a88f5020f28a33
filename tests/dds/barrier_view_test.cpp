// The release rule each member applies on its own (client/dds/barrier_view.hpp),
// fed by hand: no DDS.
#include "client/dds/barrier_view.hpp"

#include <gtest/gtest.h>

namespace aquapool::client::dds {
namespace {

BarrierArrivalSample at(const std::string& member, std::uint64_t frame, std::uint64_t version = 0,
                        std::uint32_t expected = 3, std::vector<BarrierLapse> lapsed = {}) {
  return {member, frame, version, expected, 0, std::move(lapsed), std::nullopt};
}

BarrierArrivalSample stamped(const std::string& member, std::uint64_t frame, std::int64_t arrived_at_ns) {
  auto sample = at(member, frame);
  sample.arrived_at_ns = arrived_at_ns;
  return sample;
}

constexpr std::int64_t kLead = 5'000'000;

TEST(BarrierViewTest, AReleasePresentsALeadAfterTheLatestCountedArrival) {
  BarrierView view("a", kLead);
  view.arrival(stamped("a", 7, 1'000'000));
  view.arrival(stamped("b", 7, 3'000'000));
  view.arrival(stamped("c", 7, 2'000'000));
  const auto release = view.decide(7);
  ASSERT_TRUE(release);
  EXPECT_EQ(release->present_at_ns, 3'000'000 + kLead);
}

TEST(BarrierViewTest, TheSameArrivalsInAnotherOrderGiveTheSamePresentTime) {
  // What every member sees, each in its own order: the instant must not depend on it.
  BarrierView first("a", kLead), second("c", kLead);
  for (const auto& sample : {stamped("a", 2, 10), stamped("b", 2, 40), stamped("c", 2, 30)}) first.arrival(sample);
  for (const auto& sample : {stamped("c", 2, 30), stamped("b", 2, 40), stamped("a", 2, 10)}) second.arrival(sample);
  ASSERT_TRUE(first.decide(2) && second.decide(2));
  EXPECT_EQ(first.decide(2)->present_at_ns, second.decide(2)->present_at_ns);
}

TEST(BarrierViewTest, AMemberBehindTakesThePresentTimeOfTheReleaseAheadOfIt) {
  BarrierView view("a", kLead);
  view.arrival(stamped("a", 5, 100));
  auto ahead = stamped("b", 6, 900);
  ahead.released = BarrierDecision{5, 0, 3, false, 777};
  view.arrival(ahead);
  const auto release = view.decide(5);
  ASSERT_TRUE(release);
  EXPECT_EQ(release->present_at_ns, 777);
}

TEST(BarrierViewTest, AReleaseAfterATimeoutHasNoCommonPresentTime) {
  BarrierView view("a", kLead);
  view.arrival(stamped("a", 3, 100));
  view.arrival(stamped("b", 3, 200));
  const auto release = view.expire(3);
  EXPECT_TRUE(release.timed_out);
  EXPECT_EQ(release.present_at_ns, 0);
}

TEST(BarrierViewTest, ReleasesOnlyOnceEveryExpectedMemberArrivedWithTheSmallestVersion) {
  BarrierView view("a");
  view.arrival(at("a", 5, 40));
  EXPECT_FALSE(view.decide(5));
  view.arrival(at("b", 5, 38));
  EXPECT_FALSE(view.decide(5));
  view.arrival(at("b", 5, 38));  // a replay counts once
  EXPECT_FALSE(view.decide(5));
  view.arrival(at("c", 5, 41));
  const auto release = view.decide(5);
  ASSERT_TRUE(release);
  EXPECT_EQ(release->frame, 5u);
  EXPECT_EQ(release->version, 38u);
  EXPECT_EQ(release->members, 3u);
  EXPECT_FALSE(release->timed_out);
}

TEST(BarrierViewTest, AnEarlierFrameOfAnotherMemberDoesNotCount) {
  BarrierView view("a");
  view.arrival(at("b", 4));
  view.arrival(at("c", 4));
  view.arrival(at("a", 5));
  EXPECT_FALSE(view.decide(5));
}

TEST(BarrierViewTest, AMemberAlreadyAtTheNextFrameMeansThisOneWasReleased) {
  // b saw everyone at 5 and moved on before this member took c's arrival.
  BarrierView view("a");
  view.arrival(at("a", 5, 10));
  view.arrival(at("b", 5, 9));
  view.arrival(at("b", 6, 11));
  const auto release = view.decide(5);
  ASSERT_TRUE(release);
  EXPECT_EQ(release->frame, 5u);
  EXPECT_EQ(release->version, 9u);  // b's version at 5, not at 6
}

TEST(BarrierViewTest, ALaterMembersReleaseIsAdoptedSoEveryoneDrawsTheSameVersion) {
  // b released 5 having seen c (version 2); this member has not seen c at 5 yet.
  BarrierView view("a");
  view.arrival(at("a", 5, 10));
  view.arrival(at("b", 5, 9));
  auto next = at("b", 6, 11);
  next.released = BarrierDecision{5, 2, 3, false};
  view.arrival(next);
  EXPECT_EQ(view.decide(5), (BarrierDecision{5, 2, 3, false}));
}

TEST(BarrierViewTest, ARestartedMemberCountingFromZeroIsToldWhereTheGroupIs) {
  BarrierView view("new");
  view.arrival(at("a", 120));
  view.arrival(at("b", 120));
  view.arrival(at("new", 0, 7));
  const auto release = view.decide(0);
  ASSERT_TRUE(release);
  EXPECT_EQ(release->frame, 119u);  // its next arrival, 120, meets the others
  EXPECT_EQ(release->version, 7u);
}

TEST(BarrierViewTest, AGoneMemberIsNotWaitedForUntilANewOneJoins) {
  BarrierView view("a");
  for (const auto* member : {"a", "b", "c"}) view.arrival(at(member, 1));
  ASSERT_TRUE(view.decide(1));
  view.arrival(at("a", 2));
  view.arrival(at("b", 2));
  view.gone("c");
  view.gone("c");  // twice counts once
  const auto release = view.decide(2);
  ASSERT_TRUE(release);
  EXPECT_EQ(release->members, 2u);
  // A new member takes c's place: frame 3 waits for it again.
  view.arrival(at("d", 0));
  view.arrival(at("a", 3));
  view.arrival(at("b", 3));
  EXPECT_FALSE(view.decide(3));
  view.arrival(at("d", 3));
  EXPECT_TRUE(view.decide(3));
}

TEST(BarrierViewTest, AMemberThatArrivedAndLeftStillCountsWithItsVersion) {
  // b and c were released at 1 (having seen all three) and closed before this member
  // took b's departure: the release this member makes must be the one they made.
  BarrierView view("c");
  view.arrival(at("a", 1, 10));
  view.arrival(at("b", 1, 11));
  view.gone("a");
  view.arrival(at("c", 1, 12));
  EXPECT_EQ(view.decide(1), (BarrierDecision{1, 10, 3, false}));
}

TEST(BarrierViewTest, AMemberThatLeftBeforeArrivingIsNotCounted) {
  BarrierView view("a");
  for (const auto* member : {"a", "b", "c"}) view.arrival(at(member, 1));
  view.gone("c");
  view.arrival(at("a", 2, 5));
  EXPECT_FALSE(view.decide(2)) << "b has not arrived at 2";
  view.arrival(at("b", 2, 6));
  EXPECT_EQ(view.decide(2), (BarrierDecision{2, 5, 2, false}));
}

TEST(BarrierViewTest, ATimeoutLapsesTheAbsentAndLaterFramesDoNotWaitForThem) {
  BarrierView view("a");
  for (const auto* member : {"a", "b", "c"}) view.arrival(at(member, 1));
  view.arrival(at("a", 2, 5));
  view.arrival(at("b", 2, 6));
  ASSERT_FALSE(view.decide(2));
  const auto expired = view.expire(2);
  EXPECT_TRUE(expired.timed_out);
  EXPECT_EQ(expired.members, 2u);
  EXPECT_EQ(expired.version, 5u);
  EXPECT_EQ(view.lapsed(), (std::vector<BarrierLapse>{{"c", 2}}));
  view.arrival(at("a", 3));
  view.arrival(at("b", 3));
  EXPECT_TRUE(view.decide(3));
  // c arrives again: re-admitted, so frame 4 waits for it.
  view.arrival(at("c", 4));
  EXPECT_TRUE(view.lapsed().empty());
  view.arrival(at("a", 4));
  EXPECT_FALSE(view.decide(4)) << "b has not arrived at 4";
  view.arrival(at("b", 4));
  EXPECT_TRUE(view.decide(4));
}

TEST(BarrierViewTest, AnotherMembersLapseStopsThisOneWaitingAtOnce) {
  // a timed out at 2 and says so in its arrival at 3; b need not time out itself.
  BarrierView view("b");
  for (const auto* member : {"a", "b", "c"}) view.arrival(at(member, 1));
  view.arrival(at("b", 2));
  view.arrival(at("a", 2));
  view.arrival(at("a", 3, 0, 3, {{"c", 2}}));
  ASSERT_TRUE(view.decide(2));  // a is past 2
  view.arrival(at("b", 3));
  EXPECT_TRUE(view.decide(3));
}

TEST(BarrierViewTest, ALapseOlderThanTheMembersNewestArrivalIsIgnored) {
  BarrierView view("b");
  view.arrival(at("c", 3));
  view.arrival(at("a", 3, 0, 3, {{"c", 2}}));  // c came back since
  view.arrival(at("b", 3));
  EXPECT_TRUE(view.decide(3));
  EXPECT_TRUE(view.lapsed().empty());
}

TEST(BarrierViewTest, MembersThatNeverJoinedAreNotWaitedForAfterATimeout) {
  BarrierView view("a");
  view.arrival(at("a", 0, 0, 4));
  view.arrival(at("b", 0, 0, 4));
  EXPECT_FALSE(view.decide(0));
  EXPECT_EQ(view.expire(0).members, 2u);
  view.arrival(at("a", 1, 0, 4));
  view.arrival(at("b", 1, 0, 4));
  EXPECT_TRUE(view.decide(1));
}

TEST(BarrierViewTest, ASilentMemberThatHasNotArrivedIsLapsedAndReadmittedWhenItArrives) {
  BarrierView view("a");
  for (const char* m : {"a", "b", "c"}) view.arrival(at(m, 1));
  view.arrival(at("a", 2));
  view.arrival(at("b", 2));
  EXPECT_FALSE(view.decide(2));
  EXPECT_FALSE(view.lapse_if_behind("b", 2)) << "b has arrived at 2: silence does not lapse it";
  EXPECT_FALSE(view.lapse_if_behind("a", 2)) << "never this member itself";
  EXPECT_FALSE(view.lapse_if_behind("z", 2)) << "nor one never seen";
  EXPECT_TRUE(view.lapse_if_behind("c", 2));
  const auto release = view.decide(2);
  ASSERT_TRUE(release) << "the killed member is not waited for";
  EXPECT_EQ(release->members, 2u);
  EXPECT_FALSE(release->timed_out);
  ASSERT_EQ(view.lapsed().size(), 1u);
  EXPECT_EQ(view.lapsed()[0], (BarrierLapse{"c", 2}));
  view.arrival(at("c", 3));  // it was only busy: its next arrival re-admits it
  view.arrival(at("a", 3));
  view.arrival(at("b", 3));
  ASSERT_TRUE(view.decide(3));
  EXPECT_EQ(view.decide(3)->members, 3u);
}

TEST(BarrierViewTest, ASingleMemberGroupReleasesAtOnce) {
  BarrierView view("a");
  view.arrival(at("a", 0, 3, 1));
  const auto release = view.decide(0);
  ASSERT_TRUE(release);
  EXPECT_EQ(release->version, 3u);
}

}  // namespace
}  // namespace aquapool::client::dds
