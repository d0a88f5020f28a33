// The TCP transport's event loop on its own: posts in order and on the loop's thread,
// timers by deadline, level-triggered watches whose events change only when asked, a
// watch dropped in the middle of a turn, and an inbox that outlives the loop. Every
// timer here is due when armed, so nothing depends on how fast the machine is.

#include "client/tcp/event_loop.hpp"

#include <gtest/gtest.h>
#include <sys/epoll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <future>
#include <optional>
#include <string>
#include <thread>
#include <vector>

namespace aquapool::client::tcp {
namespace {

using namespace std::chrono_literals;
using Clock = EventLoop::Clock;

// Two connected sockets, closed with the test.
struct SocketPair {
  int ends[2] = {-1, -1};
  SocketPair() { EXPECT_EQ(::socketpair(AF_UNIX, SOCK_STREAM | SOCK_NONBLOCK, 0, ends), 0); }
  ~SocketPair() {
    for (const int end : ends) ::close(end);
  }
  void put_byte() const { ASSERT_EQ(::write(ends[1], "x", 1), 1); }
};

TEST(EventLoopTest, HandlersPostedFromAnotherThreadRunOnTheLoopsThreadInOrder) {
  EventLoop loop;
  std::vector<int> ran;
  std::vector<std::thread::id> threads;
  std::thread poster([&] {
    for (int i = 0; i < 100; ++i) {
      loop.post([&, i] {
        ran.push_back(i);
        threads.push_back(std::this_thread::get_id());
      });
    }
    loop.post([&] { loop.stop(); });
  });
  loop.run();
  poster.join();
  ASSERT_EQ(ran.size(), 100u);
  for (int i = 0; i < 100; ++i) EXPECT_EQ(ran[static_cast<std::size_t>(i)], i);
  for (const auto& id : threads) EXPECT_EQ(id, std::this_thread::get_id());
}

TEST(EventLoopTest, AHandlerThatPostsRunsItsPostAfterItself) {
  EventLoop loop;
  std::vector<std::string> ran;
  loop.post([&] {
    loop.post([&] {
      ran.emplace_back("second");
      loop.stop();
    });
    ran.emplace_back("first");
  });
  loop.run();
  EXPECT_EQ(ran, (std::vector<std::string>{"first", "second"}));
}

TEST(EventLoopTest, TimersDueTogetherRunInTheOrderOfTheirDeadlines) {
  EventLoop loop;
  EventLoop::Timer late(loop), early(loop), middle(loop), last(loop);
  std::vector<std::string> ran;
  const auto now = Clock::now();
  late.arm(now - 1ms, [&] { ran.emplace_back("late"); });
  early.arm(now - 3ms, [&] { ran.emplace_back("early"); });
  middle.arm(now - 2ms, [&] { ran.emplace_back("middle"); });
  last.arm(now, [&] { loop.stop(); });
  loop.run();
  EXPECT_EQ(ran, (std::vector<std::string>{"early", "middle", "late"}));
  EXPECT_FALSE(early.armed());
}

TEST(EventLoopTest, ADisarmedTimerDoesNotRunAndARearmedOneRunsOnlyItsLastHandler) {
  EventLoop loop;
  EventLoop::Timer disarmed(loop), rearmed(loop), last(loop);
  std::vector<std::string> ran;
  const auto now = Clock::now();
  disarmed.arm(now - 2ms, [&] { ran.emplace_back("disarmed"); });
  disarmed.disarm();
  rearmed.arm(now - 2ms, [&] { ran.emplace_back("first arming"); });
  rearmed.arm(now - 1ms, [&] { ran.emplace_back("second arming"); });
  last.arm(now, [&] { loop.stop(); });
  loop.run();
  EXPECT_EQ(ran, (std::vector<std::string>{"second arming"}));
}

TEST(EventLoopTest, ATimerRearmedWhileDueWaitsForTheNextTurn) {
  // Or a timer that re-arms itself in the past would hold the loop in one pass.
  EventLoop loop;
  EventLoop::Timer timer(loop);
  std::vector<std::string> ran;
  int left = 3;
  std::function<void()> tick = [&] {
    ran.emplace_back("timer");
    if (--left == 0) return loop.stop();
    loop.post([&] { ran.emplace_back("post"); });
    timer.arm(Clock::now() - 1ms, tick);
  };
  timer.arm(Clock::now() - 1ms, tick);
  loop.run();
  EXPECT_EQ(ran, (std::vector<std::string>{"timer", "post", "timer", "post", "timer"}));
}

TEST(EventLoopTest, AWatchReportsItsDescriptorOnEveryTurnUntilItIsDrained) {
  EventLoop loop;
  SocketPair pair;
  pair.put_byte();
  int reports = 0;
  const EventLoop::Watch watch(loop, pair.ends[0], EPOLLIN, [&](std::uint32_t events) {
    EXPECT_TRUE(events & EPOLLIN);
    if (++reports < 3) return;  // left unread: level-triggered, it comes again
    char byte = 0;
    EXPECT_EQ(::read(pair.ends[0], &byte, 1), 1);
    loop.stop();
  });
  // A bound, so that a loop that reports once and never again ends all the same.
  EventLoop::Timer bound(loop);
  int turns = 0;
  std::function<void()> count_turn = [&] {
    if (++turns == 100) return loop.stop();
    bound.arm(Clock::now(), count_turn);
  };
  bound.arm(Clock::now(), count_turn);
  loop.run();
  EXPECT_EQ(reports, 3);
}

TEST(EventLoopTest, AWatchGetsOnlyTheEventsItsOwnerWantsNow) {
  EventLoop loop;
  SocketPair pair;  // writable from the start
  std::vector<std::string> ran;
  std::optional<EventLoop::Watch> watch;
  watch.emplace(loop, pair.ends[0], 0u, [&](std::uint32_t events) {
    EXPECT_TRUE(events & EPOLLOUT);
    ran.emplace_back("writable");
    watch->want(0);
    loop.stop();
  });
  EventLoop::Timer turn_on(loop);
  // Posted first, so that a turn passes with no events wanted before the timer wants them.
  loop.post([&] { ran.emplace_back("post"); });
  turn_on.arm(Clock::now(), [&] {
    ran.emplace_back("timer");
    watch->want(EPOLLOUT);
  });
  loop.run();
  EXPECT_EQ(ran, (std::vector<std::string>{"post", "timer", "writable"}));
}

TEST(EventLoopTest, AWatchDroppedByAnotherHandlerOfTheSameTurnDoesNotRun) {
  EventLoop loop;
  SocketPair first, second;
  first.put_byte();
  second.put_byte();
  std::optional<EventLoop::Watch> watches[2];
  int ran = 0;
  for (int i = 0; i < 2; ++i) {
    const int fd = i == 0 ? first.ends[0] : second.ends[0];
    watches[i].emplace(loop, fd, EPOLLIN, [&, i](std::uint32_t) {
      ++ran;
      // Both were ready in the same wait; whichever runs first drops both, itself too.
      watches[0].reset();
      watches[1].reset();
      loop.post([&] { loop.stop(); });
    });
  }
  loop.run();
  EXPECT_EQ(ran, 1);
}

TEST(EventLoopTest, StopFromAnotherThreadWakesTheWaitAndEndsRun) {
  EventLoop loop;
  std::promise<void> running;
  loop.post([&] { running.set_value(); });
  std::thread runner([&] { loop.run(); });
  running.get_future().wait();  // past its handlers: the loop waits with nothing armed
  loop.stop();
  runner.join();  // a stop that did not wake the wait hangs here, and the test times out
}

TEST(EventLoopTest, HandlersLeftUnrunThatOwnAWatchAreDroppedWhileTheLoopIsWhole) {
  // As a connection's last write, posted by the loop to itself, owns the connection
  // and so its watch. Under ASan a watch that leaves a loop already taken apart fails.
  SocketPair pair;
  {
    EventLoop loop;
    loop.post([&] {
      auto watch = std::make_shared<EventLoop::Watch>(loop, pair.ends[0], EPOLLIN, [](std::uint32_t) {});
      auto timer = std::make_shared<EventLoop::Timer>(loop);
      loop.post([watch, timer] {});  // never runs: the loop stops first
      loop.stop();
    });
    loop.run();
  }
  SUCCEED();
}

TEST(EventLoopTest, AnInboxThatOutlivesTheLoopDropsWhatIsPostedToIt) {
  auto kept = std::make_shared<int>(0);
  std::shared_ptr<EventLoop::Inbox> inbox;
  {
    EventLoop loop;
    inbox = loop.inbox();
    EXPECT_TRUE(inbox->post([kept] {}));  // never run: the loop goes first
  }
  EXPECT_EQ(kept.use_count(), 1) << "what was queued is dropped with the loop";
  EXPECT_FALSE(inbox->post([kept] {}));
  EXPECT_EQ(kept.use_count(), 1);
}

}  // namespace
}  // namespace aquapool::client::tcp
