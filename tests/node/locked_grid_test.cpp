#include "node/locked_grid.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "protocol/error.hpp"
#include "protocol/rate_grid.hpp"

namespace aquapool::node {
namespace {

constexpr std::int64_t kMs = 1'000'000;
constexpr std::int64_t kSec = 1'000 * kMs;
const protocol::RateGrid kDisplay(60);
// The k-th display instant, at exactly k / 60 s.
std::int64_t display(std::int64_t k) { return kDisplay.at(k); }
GridRule rule() {
  GridRule r;
  r.fps = 60;
  r.budget_ns = 50 * kMs;
  return r;
}

SlotStatus locked(std::uint32_t slot, std::uint32_t multiple, std::int64_t written_at, std::uint32_t lag = 1) {
  SlotStatus s;
  s.slot = slot;
  s.status.sync = SyncMode::Locked;
  s.status.grid_multiple = multiple;
  s.status.lag_multiple = lag;
  s.status.written_at_ns = written_at;
  return s;
}

TEST(LockedGridTest, TheSlowestLiveLockedNodeSetsTheGrid) {
  const std::int64_t now = 100 * kSec;
  SlotStatus stopped = locked(3, 5, now);
  stopped.status.stopped = true;
  SlotStatus free_node = locked(4, 4, now);
  free_node.status.sync = SyncMode::Free;
  struct Case {
    const char* name;
    std::vector<SlotStatus> statuses;
    Grid grid;
  };
  const Case cases[] = {
      {"no node", {}, {1, 1}},
      {"largest of each wins", {locked(0, 1, now, 4), locked(1, 3, now), locked(2, 2, now, 2)}, {3, 4}},
      {"a node silent for longer than 3 s is dead", {locked(0, 1, now), locked(1, 6, now - 4 * kSec)}, {1, 1}},
      {"a node that stopped is gone", {locked(0, 2, now), stopped}, {2, 1}},
      {"free and barrier nodes do not share the grid", {locked(0, 2, now), free_node}, {2, 1}},
  };
  for (const auto& c : cases) EXPECT_EQ(needed_grid(rule(), c.statuses, now), c.grid) << c.name;
}

TEST(LockedGridTest, TheBudgetLeavesHalfOfDOrTheUpdateLagAfterADrawOnePeriodAhead) {
  // In whole display periods, rounded up: D = 50 ms is 3, D/2 = 25 ms rounds to 2.
  EXPECT_EQ(decision_of(rule(), {1, 1}).budget_periods, 3u);
  EXPECT_EQ(decision_of(rule(), {1, 1}).budget_ns, 50 * kMs);
  EXPECT_EQ(decision_of(rule(), {4, 1}).budget_periods, 4u + 2u);
  EXPECT_EQ(decision_of(rule(), {4, 1}).budget_ns, 100 * kMs);
  EXPECT_EQ(decision_of(rule(), {2, 3}).budget_periods, 2u + 3u) << "a lag longer than D/2";
  EXPECT_EQ(decision_of(rule(), {2, 3}).budget_ns, display(5));
  GridRule odd = rule();
  odd.budget_ns = 40 * kMs;
  EXPECT_EQ(decision_of(odd, {1, 1}).budget_periods, 3u) << "40 ms is not a whole number of periods: 3 of them";
}

// The animator commits at 30 Hz on the same exact instants (rate_grid.hpp): the commit
// due at a slot's T − D is the one drawn, however long the host has been up, so a
// frame's state is D or D + one period old and never a commit period older.
TEST(LockedGridTest, ACommitOnARateThatDividesTheDisplaysIsDrawnAtTheSlotItIsDueFor) {
  const LockedGrid grid(rule());
  const protocol::RateGrid commits(30);
  for (const std::int64_t k : {std::int64_t{1}, std::int64_t{1'000'003}, std::int64_t{30} * 86'400 * 30}) {
    const GridSlot slot = grid.next_slot(display(2 * k + 3) - 1);
    EXPECT_EQ(slot.time_ns, display(2 * k + 3));
    EXPECT_EQ(slot.stamp_limit_ns, commits.at(k)) << "commit " << k << ", " << k / 30 / 86'400 << " days up";
    EXPECT_EQ(slot.time_ns - slot.stamp_limit_ns, 50 * kMs);
  }
}

TEST(LockedGridTest, OnlyTheLowestLiveSlotPlansAndOnlyForAChange) {
  const std::int64_t now = 50 * kSec;
  const std::vector<SlotStatus> statuses{locked(5, 1, now), locked(2, 3, now), locked(0, 9, now - 10 * kSec)};
  EXPECT_FALSE(replan(rule(), statuses, std::nullopt, now, 5)) << "slot 5 does not lead while slot 2 lives";
  const auto plan = replan(rule(), statuses, std::nullopt, now, 2);
  ASSERT_TRUE(plan) << "slot 0 is dead, so slot 2 leads";
  EXPECT_EQ(plan->now, (Grid{1, 1}));
  EXPECT_EQ(plan->next, (Grid{3, 1}));
  EXPECT_EQ(plan->planned_by, 2u);
  EXPECT_EQ(protocol::RateGrid(60, 3).first_at_or_after(plan->switch_at_ns), plan->switch_at_ns)
      << "the switch is a slot of the new grid";
  EXPECT_GE(plan->switch_at_ns, now + rule().min_switch_delay_ns);
  EXPECT_FALSE(replan(rule(), statuses, plan, now + 5 * kSec, 2)) << "the plan already leads there";
}

TEST(LockedGridTest, APlanWaitsForTheLastSwitchToStandAndReachesTheSlowestNodeFirst) {
  const std::int64_t now = 50 * kSec;
  GridPlan current{{1, 1}, {3, 1}, now + 200 * kMs, 0};
  std::vector<SlotStatus> statuses{locked(0, 2, now, 1)};
  statuses[0].status.update_lag_max_ns = 400 * kMs;
  EXPECT_FALSE(replan(rule(), statuses, current, now, 0)) << "the switch to 3 has not happened yet";
  EXPECT_FALSE(replan(rule(), statuses, current, now + 1100 * kMs, 0)) << "nor stood for a second";
  const std::int64_t later = now + 1300 * kMs;
  const auto plan = replan(rule(), statuses, current, later, 0);
  ASSERT_TRUE(plan);
  EXPECT_EQ(plan->now, (Grid{3, 1})) << "the grid in force is the last plan's next";
  EXPECT_EQ(plan->next, (Grid{2, 1}));
  EXPECT_GE(plan->switch_at_ns, later + 2 * 400 * kMs) << "twice the longest update lag ahead";
}

TEST(LockedGridTest, SlotsFollowThePlanAndSwitchAtItsSlot) {
  LockedGrid grid(rule());
  EXPECT_EQ(grid.next_slot(display(10) + 1).time_ns, display(11)) << "before any plan: the display's grid";
  EXPECT_EQ(grid.next_slot(display(11)).time_ns, display(11)) << "a slot at the instant asked is that slot";
  const std::int64_t switch_at = display(3000);  // every third display instant
  grid.on_plan({{1, 1}, {3, 1}, switch_at, 0});
  EXPECT_EQ(grid.next_slot(display(2995) + 1).time_ns, display(2996));
  EXPECT_EQ(grid.next_slot(display(2999) + 1).time_ns, switch_at);
  EXPECT_EQ(grid.next_slot(display(2999) + 1).grid.grid.multiple, 3u);
  EXPECT_EQ(grid.next_slot(switch_at + 1).time_ns, display(3003));
  EXPECT_EQ(grid.next_slot(switch_at + 1).stamp_limit_ns, display(3003 - 5)) << "D: 3 + 2 periods on that grid";
}

TEST(LockedGridTest, ANodeThatMissedAPlanAgreesFromNowOnWithOneThatSawEvery) {
  // Plans are replaced only after their switch stood: the newest alone gives every
  // slot from now on, so a node that missed the middle one (a coalesced update)
  // holds the same slots as one that saw all three.
  LockedGrid every(rule()), missed(rule());
  const GridPlan first{{1, 1}, {2, 1}, display(600), 0};
  const GridPlan second{{2, 1}, {4, 1}, display(1200), 0};
  const GridPlan third{{4, 1}, {3, 2}, display(1800), 0};
  every.on_plan(first);
  every.on_plan(second);
  every.on_plan(third);
  missed.on_plan(first);
  missed.on_plan(third);
  for (std::int64_t t = display(1300); t < display(2500); t += 3 * kMs) {
    ASSERT_EQ(every.next_slot(t).time_ns, missed.next_slot(t).time_ns) << t;
    ASSERT_EQ(every.next_slot(t).grid, missed.next_slot(t).grid) << t;
  }
}

TEST(LockedGridTest, APlanRoundTripsAndAMalformedOneNamesTheField) {
  const GridPlan plan{{2, 3}, {4, 1}, 123456789012345, 7};
  EXPECT_EQ(decode_grid_plan(encode_grid_plan(plan)), plan);
  EXPECT_EQ(decode_grid_plan(protocol::Bytes(64)), std::nullopt);
  auto bad = encode_grid_plan(plan);
  bad[8] = std::byte{0};  // next.multiple
  try {
    decode_grid_plan(bad);
    ADD_FAILURE() << "accepted a grid of 0 periods";
  } catch (const protocol::ProtocolError& e) {
    EXPECT_NE(std::string(e.what()).find("node-grid next.multiple: 0 is not within 1..600"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(decode_grid_plan(protocol::Bytes(63)), protocol::ProtocolError);
}

}  // namespace
}  // namespace aquapool::node
