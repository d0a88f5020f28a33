#include "node/locked_grid.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace aquapool::node {
namespace {

constexpr std::int64_t kMs = 1'000'000;
constexpr std::int64_t kSec = 1'000 * kMs;
const GridRule kRule{16'666'667, 50 * kMs, 300 * kMs, 3 * kSec};

NodeStatus locked(std::uint32_t multiple, std::int64_t written_at) {
  NodeStatus s;
  s.sync = SyncMode::Locked;
  s.grid_multiple = multiple;
  s.written_at_ns = written_at;
  return s;
}

TEST(LockedGridTest, TheSlowestLiveLockedNodeSetsTheGrid) {
  struct Case {
    const char* name;
    std::vector<NodeStatus> statuses;
    std::uint32_t multiple;
  };
  const std::int64_t c = 100 * kSec;
  NodeStatus stopped = locked(5, c);
  stopped.stopped = true;
  NodeStatus free_node = locked(4, c);
  free_node.sync = SyncMode::Free;
  const Case cases[] = {
      {"no node", {}, 1},
      {"largest wins", {locked(1, c), locked(3, c), locked(2, c)}, 3},
      {"a node silent for longer than 3 s is dead", {locked(1, c), locked(6, c - 4 * kSec)}, 1},
      {"a node that stopped is gone", {locked(2, c), stopped}, 2},
      {"free and barrier nodes do not share the grid", {locked(2, c), free_node}, 2},
  };
  for (const auto& k : cases) {
    const auto d = decide_grid(kRule, k.statuses, c);
    EXPECT_EQ(d.multiple, k.multiple) << k.name;
    EXPECT_EQ(d.period_ns, k.multiple * kRule.base_period_ns) << k.name;
    EXPECT_EQ(d.switch_at_ns % d.period_ns, 0) << k.name << ": the switch is a slot of the new grid";
    EXPECT_GE(d.switch_at_ns, c + kRule.switch_delay_ns) << k.name;
    EXPECT_LT(d.switch_at_ns, c + kRule.switch_delay_ns + d.period_ns) << k.name;
  }
}

TEST(LockedGridTest, TheBudgetGrowsSoADrawOnePeriodAheadLeavesHalfOfDForTheState) {
  EXPECT_EQ(decide_grid(kRule, {}, 0).budget_ns, 50 * kMs);
  const std::vector<NodeStatus> slow{locked(4, 0)};
  const auto d = decide_grid(kRule, slow, 0);
  EXPECT_EQ(d.budget_ns, d.period_ns + 25 * kMs);
}

TEST(LockedGridTest, SlotsFollowTheGridInForceAndSwitchAtTheAgreedSlot) {
  LockedGrid grid(kRule);
  const std::int64_t base = kRule.base_period_ns;
  EXPECT_EQ(grid.next_slot(10 * base + 1).time_ns, 11 * base);
  const std::int64_t c = 1000 * base;
  const std::vector<NodeStatus> slow{locked(3, c)};
  grid.on_status(slow, c);
  const auto switch_at = decide_grid(kRule, slow, c).switch_at_ns;
  // Before the switch the old grid's slots, from it on the new grid's.
  EXPECT_EQ(grid.next_slot(c + base / 2).time_ns, c + base);
  EXPECT_EQ(grid.next_slot(switch_at - base + 1).time_ns, switch_at);
  EXPECT_EQ(grid.next_slot(switch_at + 1).time_ns, switch_at + 3 * base);
  EXPECT_EQ(grid.next_slot(switch_at + 1).grid.multiple, 3u);
}

TEST(LockedGridTest, TwoNodesFedTheSameVersionsHoldTheSameSlotsAcrossSwitches) {
  // One node saw an early version the other missed (it subscribed later), and one
  // saw a version twice (a replay after a reconnect).
  LockedGrid a(kRule), b(kRule);
  const std::int64_t base = kRule.base_period_ns;
  std::int64_t c = 5000 * base;
  const std::vector<NodeStatus> one{locked(1, c)};
  a.on_status(one, c);
  for (int step = 0; step < 6; ++step) {
    c += 700 * kMs;
    const std::vector<NodeStatus> statuses{locked(step % 2 == 0 ? 2u : 4u, c), locked(1, c)};
    a.on_status(statuses, c);
    b.on_status(statuses, c);
    if (step == 3) b.on_status(statuses, c);  // a replay changes nothing
  }
  for (std::int64_t t = c - 3 * kSec; t < c + 2 * kSec; t += 3 * kMs) {
    const auto sa = a.next_slot(t), sb = b.next_slot(t);
    ASSERT_EQ(sa.time_ns, sb.time_ns) << "at " << t;
    ASSERT_EQ(sa.grid, sb.grid) << "at " << t;
  }
}

TEST(LockedGridTest, AStatusThatChangesNothingAddsNoSwitch) {
  LockedGrid grid(kRule);
  const std::int64_t base = kRule.base_period_ns;
  const std::vector<NodeStatus> same{locked(1, 0)};
  for (int i = 0; i < 10; ++i) grid.on_status(same, i * kSec);
  for (std::int64_t t = 0; t < 12 * kSec; t += 7 * kMs) {
    ASSERT_EQ(grid.next_slot(t).grid.multiple, 1u);
    ASSERT_EQ(grid.next_slot(t).time_ns % base, 0);
  }
}

}  // namespace
}  // namespace aquapool::node
