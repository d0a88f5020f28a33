#pragma once
// The TCP transport's I/O thread: one epoll set, level-triggered, waited on once per
// turn; deadlines for its few timers; handlers posted from other threads.
//
// Why not Asio's io_context: an Asio wait on a descriptor re-arms it with epoll_ctl
// before every wait, and an Asio read first tries the socket (a recv that says EAGAIN
// once it is drained). Either way a subscriber made three system calls per update.
// Here a descriptor keeps the events its owner asked for until the owner changes them,
// so an update costs one epoll_wait and one recv, as it does a Redis subscriber.
//
// Threads: run() on the loop's thread; post() and stop() from any; a Watch's want()
// from any. Timers and Watches are made and dropped on the loop's thread (or while it
// does not run), and their handlers run there.

#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <thread>
#include <unordered_map>
#include <vector>

namespace aquapool::client::tcp {

class EventLoop {
 public:
  using Clock = std::chrono::steady_clock;
  class Timer;
  class Watch;
  // What post() hands its handlers to: it may outlive the loop (a resolver thread
  // holds it), and drops what is posted once the loop is gone.
  class Inbox;

  // Throws std::system_error when the epoll set or its wake-up cannot be made.
  EventLoop();
  ~EventLoop();
  EventLoop(const EventLoop&) = delete;
  EventLoop& operator=(const EventLoop&) = delete;

  // Runs handlers until stop(); what a handler throws ends it and reaches the caller.
  void run();
  // Any thread: run() returns after the handler it runs now, if any.
  void stop();
  // Any thread: `handler` runs on the loop's thread, after the handlers posted before it.
  void post(std::function<void()> handler);
  // For a thread that may outlive the loop.
  std::shared_ptr<Inbox> inbox() const { return inbox_; }

 private:
  static constexpr std::uint64_t kWakeId = 0;  // the inbox's eventfd in the set

  int wait_timeout_ms() const;
  void dispatch(std::uint64_t id, std::uint32_t events);
  void run_due_timers();
  void run_local();

  int set_ = -1;
  std::shared_ptr<Inbox> inbox_;
  std::atomic<bool> stopped_{false};
  std::atomic<std::thread::id> loop_thread_{};
  // Loop thread only.
  std::vector<std::function<void()>> local_;  // posted by the loop's own handlers
  std::vector<std::function<void()>> running_;
  std::vector<Timer*> timers_;
  std::uint64_t arm_sequence_ = 0;
  std::unordered_map<std::uint64_t, Watch*> watches_;
  std::uint64_t next_watch_id_ = kWakeId + 1;
};

class EventLoop::Inbox {
 public:
  // Any thread: false once the loop is gone (the handler is dropped).
  bool post(std::function<void()> handler);

 private:
  friend class EventLoop;
  explicit Inbox(int wake_fd) : wake_fd_(wake_fd) {}
  // The loop: takes what was posted (the wake-up read first, so none is missed).
  void take(std::vector<std::function<void()>>& into);
  void close();

  std::mutex mutex_;
  int wake_fd_;  // an eventfd; -1 once the loop is gone
  std::vector<std::function<void()>> queue_;
};

// One deadline. arm() replaces what was armed; the handler runs once, when due,
// unless disarmed first. Timers due together run in the order of their deadlines.
class EventLoop::Timer {
 public:
  explicit Timer(EventLoop& loop);
  ~Timer();
  Timer(const Timer&) = delete;
  Timer& operator=(const Timer&) = delete;

  void arm(Clock::time_point at, std::function<void()> on_expiry);
  void disarm();
  bool armed() const { return armed_; }

 private:
  friend class EventLoop;
  EventLoop& loop_;
  bool armed_ = false;
  Clock::time_point at_{};
  std::uint64_t sequence_ = 0;  // when it was armed: a timer re-armed while due waits a turn
  std::function<void()> on_expiry_;
};

// A descriptor in the set with the events (EPOLLIN, ...) its owner wants; the handler
// gets those that are ready, turn after turn, for as long as they are. Dropping the
// Watch takes the descriptor out of the set (it does not close it); no handler of it
// runs after, not even one the same turn reported.
class EventLoop::Watch {
 public:
  // Throws std::system_error when the descriptor cannot join the set.
  Watch(EventLoop& loop, int fd, std::uint32_t events, std::function<void(std::uint32_t)> on_events);
  ~Watch();
  Watch(const Watch&) = delete;
  Watch& operator=(const Watch&) = delete;

  // Any thread. Cannot fail for a descriptor in the set; a closed one is found by its
  // owner's next read or write.
  void want(std::uint32_t events);

 private:
  friend class EventLoop;
  EventLoop& loop_;
  int fd_;
  std::uint64_t id_;
  std::function<void(std::uint32_t)> on_events_;
};

}  // namespace aquapool::client::tcp
