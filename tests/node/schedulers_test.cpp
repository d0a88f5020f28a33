// The three sync modes' schedulers on synthetic timelines: no sockets, no GL, no
// wall clock. Barrier members run in threads, each on a FakeFrameClock, meeting at a
// hub that decides releases with the server's own BarrierBoard and stamps them with
// the members' virtual times, so every figure here follows from the timeline alone.

#include <gtest/gtest.h>

#include <condition_variable>
#include <map>
#include <mutex>
#include <thread>
#include <vector>

#include "fake_frame_clock.hpp"
#include "node/barrier_scheduler.hpp"
#include "node/free_scheduler.hpp"
#include "node/locked_scheduler.hpp"
#include "protocol/rate_grid.hpp"
#include "server/barrier.hpp"

namespace aquapool::node {
namespace {

using testing::FakeFrameClock;
constexpr std::int64_t kMs = 1'000'000;
constexpr std::int64_t kPeriod = 16'666'667;
// Locked slots are the display's exact instants, k / 60 s (protocol/rate_grid.hpp).
const protocol::RateGrid kDisplay(60);
bool on_display_grid(std::int64_t t) { return kDisplay.first_at_or_after(t) == t; }

PoolVersionPtr version(std::uint64_t v, std::int64_t stamp) {
  auto p = std::make_shared<PoolVersion>();
  p->version = v;
  p->present_at_ns = stamp;
  return p;
}

TEST(FreeSchedulerTest, StartsAtItsPhaseAndPacesToThePeriod) {
  FakeFrameClock clock;
  const std::int64_t t0 = clock.local_now_ns();
  FreeScheduler s(clock, kPeriod, 5 * kMs);
  for (int i = 0; i < 5; ++i) {
    const auto plan = s.begin_frame();
    EXPECT_EQ(clock.local_now_ns(), t0 + 5 * kMs + i * kPeriod);
    EXPECT_EQ(plan.pick.rule, StatePick::Rule::Newest);
    clock.advance(3 * kMs);
    EXPECT_EQ(s.end_frame(plan), 0) << "shown when drawn";
  }
}

TEST(FreeSchedulerTest, ANodeThatFellBehindTakesUpThePaceWithoutABurst) {
  FakeFrameClock clock;
  FreeScheduler s(clock, kPeriod, 0);
  s.begin_frame();
  clock.advance(10 * kPeriod);  // one very slow frame
  s.begin_frame();
  const std::int64_t after = clock.local_now_ns();
  s.begin_frame();
  EXPECT_EQ(clock.local_now_ns(), after + kPeriod);
}

struct LockedFixture {
  FakeFrameClock clock{123 * kMs};  // the server clock is 123 ms ahead of this host's
  LockedGrid grid{GridRule{60, 50 * kMs, 500 * kMs, 3'000 * kMs, 1'000 * kMs}};
  LockedScheduler scheduler{clock, grid};
};

TEST(LockedSchedulerTest, FramesLieOnTheGridAndDrawTheStateStampedBeforeTheBudget) {
  LockedFixture f;
  std::int64_t previous = 0;
  for (int i = 0; i < 20; ++i) {
    const auto plan = f.scheduler.begin_frame();
    EXPECT_TRUE(on_display_grid(plan.present_server_ns)) << plan.present_server_ns << " is on the grid";
    EXPECT_GT(plan.present_server_ns, previous);
    EXPECT_EQ(plan.pick.rule, StatePick::Rule::StampedBefore);
    EXPECT_EQ(plan.pick.stamp_limit_ns, plan.present_server_ns - 50 * kMs);
    EXPECT_GE(f.clock.server_now_ns(), plan.present_server_ns - kPeriod) << "at most a period ahead";
    EXPECT_LT(f.clock.server_now_ns(), plan.present_server_ns) << "drawing starts before the slot";
    f.clock.advance(4 * kMs);
    const auto present = f.scheduler.end_frame(plan);
    EXPECT_EQ(present, plan.present_server_ns - 123 * kMs) << "the slot in this host's time";
    f.clock.sleep_until_local(present);
    previous = plan.present_server_ns;
  }
}

TEST(LockedSchedulerTest, DrawingStartsAPeriodAheadOfTheNextSlotNotYetPassed) {
  LockedFixture f;
  for (int i = 0; i < 40; ++i) {
    f.clock.advance(i * kMs / 2);  // a frame shown, then anywhere up to 20 ms on
    const std::int64_t asked_at = f.clock.server_now_ns();
    const auto plan = f.scheduler.begin_frame();
    EXPECT_GT(plan.present_server_ns, asked_at);
    EXPECT_LE(plan.present_server_ns - asked_at, kPeriod + kMs) << "the next slot, not a later one";
    EXPECT_EQ(f.clock.server_now_ns(), std::max(asked_at, plan.present_server_ns - kPeriod));
    f.clock.sleep_until_local(f.scheduler.end_frame(plan));
  }
}

TEST(LockedSchedulerTest, AFrameThatMissesItsSlotIsFollowedByTheNextSlotItCanMake) {
  LockedFixture f;
  auto plan = f.scheduler.begin_frame();
  f.clock.advance(2 * kPeriod + 3 * kMs);  // a draw far longer than the grid holds
  const auto late = f.scheduler.end_frame(plan);
  EXPECT_LT(late, f.clock.local_now_ns()) << "its present time has passed: a missed present";
  const auto next = f.scheduler.begin_frame();
  EXPECT_TRUE(on_display_grid(next.present_server_ns)) << "back on the grid, never off it";
  EXPECT_GE(next.present_server_ns, f.clock.server_now_ns());
}

TEST(LockedSchedulerTest, AFastAndASlowNodePresentAtTheSameSlotsAcrossAGridChange) {
  // Two nodes, one drawing in 2 ms and one in 30 ms, holding the same plan: the slow
  // node's needs move both to a grid of three periods.
  FakeFrameClock clock_a, clock_b;
  GridRule rule;
  rule.fps = 60;
  LockedGrid grid_a{rule}, grid_b{rule};
  LockedScheduler a(clock_a, grid_a), b(clock_b, grid_b);
  const std::int64_t switch_at = protocol::RateGrid(60, 3).first_at_or_after(clock_a.server_now_ns() + 300 * kMs);
  const GridPlan plan{{1, 1}, {3, 1}, switch_at, 0};
  grid_a.on_plan(plan);
  grid_b.on_plan(plan);

  std::vector<std::int64_t> slots_a, slots_b;
  const auto run = [](FakeFrameClock& clock, LockedScheduler& s, std::int64_t draw, std::vector<std::int64_t>& slots) {
    while (clock.server_now_ns() < 2'000 * kMs) {
      const auto p = s.begin_frame();
      clock.advance(draw);
      clock.sleep_until_local(s.end_frame(p));
      slots.push_back(p.present_server_ns);
    }
  };
  run(clock_a, a, 2 * kMs, slots_a);
  run(clock_b, b, 30 * kMs, slots_b);
  // Before the switch the slow node is late (it asked for the wider grid for that
  // reason), and the switch slot itself it may still miss, busy with a frame of the
  // old grid; from the next one on both present at exactly the same slots.
  std::vector<std::int64_t> after_a, after_b;
  for (auto t : slots_a) if (t > switch_at) after_a.push_back(t);
  for (auto t : slots_b) if (t > switch_at) after_b.push_back(t);
  ASSERT_GT(after_a.size(), 10u);
  EXPECT_EQ(after_a, after_b);
  for (std::size_t i = 1; i < after_a.size(); ++i) EXPECT_EQ(after_a[i] - after_a[i - 1], 50 * kMs) << "3 / 60 s";
}

// The barrier's members on one synthetic timeline. A member's arrival carries its
// virtual time; a release happens at the latest arrival's time (everyone has
// arrived then) and presents `lead` later, as aquapoold does.
class BarrierHub {
 public:
  explicit BarrierHub(std::int64_t lead_ns) : lead_ns_(lead_ns) {}

  std::optional<protocol::BarrierRelease> meet(server::MemberId member, FakeFrameClock& clock,
                                               const protocol::BarrierArrive& a) {
    std::unique_lock lock(mutex_);
    auto& latest = latest_arrival_[{a.group, a.frame}];
    latest = std::max(latest, clock.local_now_ns());
    deliver(board_.arrive(member, a.group, a.frame, a.version, a.expected, server::BarrierClock::now()));
    cv_.wait(lock, [&] { return released_.count(member) != 0; });
    const auto [release, at] = released_.at(member);
    released_.erase(member);
    clock.sleep_until_local(at);  // waited for the release
    return release;
  }

  void leave(server::MemberId member) {
    std::lock_guard lock(mutex_);
    deliver(board_.remove_member(member));
  }

 private:
  void deliver(const std::vector<server::BarrierReleaseEvent>& events) {
    for (const auto& e : events) {
      const std::int64_t at = latest_arrival_[{e.group, e.frame}];
      const protocol::BarrierRelease release{e.group, e.frame, e.version, at + lead_ns_,
                                             static_cast<std::uint32_t>(e.members.size())};
      for (const auto m : e.members) released_[m] = {release, at};
    }
    cv_.notify_all();
  }

  std::int64_t lead_ns_;
  std::mutex mutex_;
  std::condition_variable cv_;
  server::BarrierBoard board_{std::chrono::hours(1)};
  std::map<std::pair<std::string, std::uint64_t>, std::int64_t> latest_arrival_;
  std::map<server::MemberId, std::pair<protocol::BarrierRelease, std::int64_t>> released_;
};

struct Shown {
  std::uint64_t frame = 0, version = 0;
  std::int64_t drawn_at = 0, present = 0;
};

// One member: `frames` frames, each drawn in draw(frame) ns; after `leave_after`
// frames it dies between drawing and the swap (it never arrives there).
std::vector<Shown> run_member(BarrierHub& hub, server::MemberId id, std::uint32_t members, const StateHistory& held,
                              std::function<std::int64_t(std::uint64_t)> draw, int frames,
                              int leave_after = -1) {
  FakeFrameClock clock;
  auto meet = [&](const protocol::BarrierArrive& a, std::chrono::milliseconds) { return hub.meet(id, clock, a); };
  BarrierScheduler s(clock, &held, meet, BarrierSettings{"frame", members, std::chrono::milliseconds(1000), kPeriod});
  std::vector<Shown> shown;
  for (int i = 0; i < frames; ++i) {
    const auto plan = s.begin_frame();
    const auto drawn = plan.pick.from(held);
    clock.advance(draw(plan.frame));
    if (i == leave_after) {
      hub.leave(id);
      break;
    }
    const std::int64_t drawn_at = clock.local_now_ns();
    const auto present = s.end_frame(plan);
    shown.push_back({plan.frame, drawn ? drawn->version : 0, drawn_at, std::max(present, clock.local_now_ns())});
    clock.sleep_until_local(present);
  }
  return shown;
}

TEST(BarrierSchedulerTest, NoMemberPresentsBeforeTheSlowestHasDrawnAndAllPresentTogether) {
  BarrierHub hub(5 * kMs);
  StateHistory held;
  held.push(version(7, 0));
  std::vector<Shown> fast, slow;
  std::thread a([&] { fast = run_member(hub, 1, 2, held, [](std::uint64_t) { return 3 * kMs; }, 30); });
  std::thread b([&] {
    slow = run_member(hub, 2, 2, held, [](std::uint64_t f) { return (f % 3 == 0 ? 45 : 25) * kMs; }, 30);
  });
  a.join();
  b.join();
  ASSERT_EQ(fast.size(), slow.size());
  for (std::size_t i = 0; i < fast.size(); ++i) {
    EXPECT_EQ(fast[i].frame, slow[i].frame);
    EXPECT_EQ(fast[i].version, slow[i].version);
    EXPECT_EQ(fast[i].present, slow[i].present) << "frame " << fast[i].frame;
    EXPECT_GE(fast[i].present, slow[i].drawn_at) << "frame " << fast[i].frame << " shown before the slow draw ended";
  }
  EXPECT_GE(fast.back().present - fast.front().present, 29 * 25 * kMs) << "the slow member sets the pace";
}

TEST(BarrierSchedulerTest, MembersDrawTheVersionEveryOneHoldsWhenAnUpdateReachedOneLate) {
  BarrierHub hub(5 * kMs);
  StateHistory ahead, behind;  // the update to version 9 has reached only one member
  for (auto* h : {&ahead, &behind}) h->push(version(8, 0));
  ahead.push(version(9, 0));
  std::vector<Shown> x, y;
  std::thread a([&] { x = run_member(hub, 1, 2, ahead, [](std::uint64_t) { return 2 * kMs; }, 5); });
  std::thread b([&] { y = run_member(hub, 2, 2, behind, [](std::uint64_t) { return 2 * kMs; }, 5); });
  a.join();
  b.join();
  for (const auto& s : x) EXPECT_EQ(s.version, 8u);
  for (const auto& s : y) EXPECT_EQ(s.version, 8u);
}

TEST(BarrierSchedulerTest, AMemberThatDiesMidFrameDoesNotStallTheOthers) {
  BarrierHub hub(5 * kMs);
  StateHistory held;
  held.push(version(1, 0));
  std::vector<Shown> a_shown, b_shown, dead;
  const auto draw = [](std::uint64_t) { return 4 * kMs; };
  std::thread a([&] { a_shown = run_member(hub, 1, 3, held, draw, 20); });
  std::thread b([&] { b_shown = run_member(hub, 2, 3, held, draw, 20); });
  std::thread c([&] { dead = run_member(hub, 3, 3, held, draw, 20, 5); });
  a.join();
  b.join();
  c.join();
  EXPECT_EQ(dead.size(), 5u);
  ASSERT_EQ(a_shown.size(), 20u);
  ASSERT_EQ(b_shown.size(), 20u);
  for (std::size_t i = 0; i < a_shown.size(); ++i) {
    EXPECT_EQ(a_shown[i].present, b_shown[i].present);
    if (i > 0) {
      EXPECT_LE(a_shown[i].present - a_shown[i - 1].present, 2 * kPeriod)
          << "frame " << a_shown[i].frame << ": the survivors stalled";
    }
  }
}

}  // namespace
}  // namespace aquapool::node
