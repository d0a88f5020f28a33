#include "client/tcp/event_loop.hpp"

#include <sys/epoll.h>
#include <sys/eventfd.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <climits>
#include <optional>
#include <system_error>
#include <utility>

namespace aquapool::client::tcp {

namespace {

std::system_error system_error(const char* what) { return {errno, std::system_category(), what}; }

}  // namespace

EventLoop::EventLoop() {
  set_ = ::epoll_create1(EPOLL_CLOEXEC);
  if (set_ < 0) throw system_error("epoll_create1");
  const int wake = ::eventfd(0, EFD_NONBLOCK | EFD_CLOEXEC);
  epoll_event watch{};
  watch.events = EPOLLIN;
  watch.data.u64 = kWakeId;
  if (wake < 0 || ::epoll_ctl(set_, EPOLL_CTL_ADD, wake, &watch) != 0) {
    const auto error = system_error("the event loop's wake-up");
    if (wake >= 0) ::close(wake);
    ::close(set_);
    throw error;
  }
  inbox_.reset(new Inbox(wake));
}

EventLoop::~EventLoop() {
  // Handlers never run may own Watches and Timers, which leave the loop as they go:
  // dropped while the loop is whole.
  local_.clear();
  running_.clear();
  inbox_->close();
  ::close(set_);
}

void EventLoop::stop() {
  stopped_ = true;
  post([] {});  // wakes the wait
}

void EventLoop::post(std::function<void()> handler) {
  // The loop's own handlers post to it most (a connection's first write): they need
  // no lock, nor a wake-up through the eventfd.
  if (std::this_thread::get_id() == loop_thread_.load()) {
    local_.push_back(std::move(handler));
    return;
  }
  inbox_->post(std::move(handler));
}

bool EventLoop::Inbox::post(std::function<void()> handler) {
  std::lock_guard lock(mutex_);
  if (wake_fd_ < 0) return false;
  const bool was_empty = queue_.empty();
  queue_.push_back(std::move(handler));
  if (was_empty) {
    // Only the first of a batch wakes the loop: it takes the whole queue.
    const std::uint64_t one = 1;
    [[maybe_unused]] const auto written = ::write(wake_fd_, &one, sizeof one);
  }
  return true;
}

void EventLoop::Inbox::take(std::vector<std::function<void()>>& into) {
  std::uint64_t count = 0;
  [[maybe_unused]] const auto read = ::read(wake_fd_, &count, sizeof count);
  std::lock_guard lock(mutex_);
  into.swap(queue_);
}

void EventLoop::Inbox::close() {
  std::vector<std::function<void()>> dropped;
  {
    std::lock_guard lock(mutex_);
    if (wake_fd_ >= 0) ::close(wake_fd_);
    wake_fd_ = -1;
    dropped.swap(queue_);
  }
  // Destroyed outside the lock: a handler's captures may post in their destructors.
}

void EventLoop::run() {
  loop_thread_ = std::this_thread::get_id();
  static constexpr int kEventsPerWait = 16;
  epoll_event events[kEventsPerWait];
  while (!stopped_) {
    run_local();
    if (stopped_) break;
    const int ready = ::epoll_wait(set_, events, kEventsPerWait, local_.empty() ? wait_timeout_ms() : 0);
    if (ready < 0 && errno == EINTR) continue;
    if (ready < 0) throw system_error("epoll_wait");
    for (int i = 0; i < ready && !stopped_; ++i) {
      if (events[i].data.u64 == kWakeId) {
        inbox_->take(running_);
        for (auto& handler : running_) {
          handler();
          if (stopped_) break;
        }
        running_.clear();
      } else {
        dispatch(events[i].data.u64, events[i].events);
      }
    }
    if (!stopped_) run_due_timers();
  }
  loop_thread_ = std::thread::id{};
}

void EventLoop::run_local() {
  // Handlers may post more: those run on the next turn, after the wait has looked at
  // the sockets, so that a handler that posts itself cannot starve them.
  running_.swap(local_);
  for (auto& handler : running_) {
    handler();
    if (stopped_) break;
  }
  running_.clear();
}

int EventLoop::wait_timeout_ms() const {
  std::optional<Clock::time_point> next;
  for (const auto* timer : timers_) {
    if (timer->armed_ && (!next || timer->at_ < *next)) next = timer->at_;
  }
  if (!next) return -1;
  const auto left = *next - Clock::now();
  if (left <= Clock::duration::zero()) return 0;
  // Rounded up: a wait that ended early would find nothing due and spin until it is.
  const auto ms = std::chrono::ceil<std::chrono::milliseconds>(left).count();
  return static_cast<int>(std::min<decltype(ms)>(ms, INT_MAX));
}

void EventLoop::dispatch(std::uint64_t id, std::uint32_t events) {
  const auto it = watches_.find(id);
  if (it == watches_.end()) return;  // dropped by a handler earlier this turn
  // The handler runs from here, not from the Watch, which it may drop.
  auto handler = std::move(it->second->on_events_);
  handler(events);
  const auto still = watches_.find(id);
  if (still != watches_.end()) still->second->on_events_ = std::move(handler);
}

void EventLoop::run_due_timers() {
  const auto now = Clock::now();
  const auto armed_before = arm_sequence_;
  while (true) {
    Timer* due = nullptr;
    for (auto* timer : timers_) {
      if (!timer->armed_ || timer->at_ > now || timer->sequence_ > armed_before) continue;
      if (due == nullptr || timer->at_ < due->at_) due = timer;
    }
    if (due == nullptr || stopped_) return;
    due->armed_ = false;
    std::exchange(due->on_expiry_, nullptr)();
  }
}

EventLoop::Timer::Timer(EventLoop& loop) : loop_(loop) { loop_.timers_.push_back(this); }

EventLoop::Timer::~Timer() { std::erase(loop_.timers_, this); }

void EventLoop::Timer::arm(Clock::time_point at, std::function<void()> on_expiry) {
  armed_ = true;
  at_ = at;
  sequence_ = ++loop_.arm_sequence_;
  on_expiry_ = std::move(on_expiry);
}

void EventLoop::Timer::disarm() {
  armed_ = false;
  on_expiry_ = nullptr;
}

EventLoop::Watch::Watch(EventLoop& loop, int fd, std::uint32_t events, std::function<void(std::uint32_t)> on_events)
    : loop_(loop), fd_(fd), id_(loop.next_watch_id_++), on_events_(std::move(on_events)) {
  epoll_event watch{};
  watch.events = events;
  watch.data.u64 = id_;
  if (::epoll_ctl(loop_.set_, EPOLL_CTL_ADD, fd_, &watch) != 0) throw system_error("epoll_ctl(ADD)");
  loop_.watches_.emplace(id_, this);
}

EventLoop::Watch::~Watch() {
  ::epoll_ctl(loop_.set_, EPOLL_CTL_DEL, fd_, nullptr);
  loop_.watches_.erase(id_);
}

void EventLoop::Watch::want(std::uint32_t events) {
  epoll_event watch{};
  watch.events = events;
  watch.data.u64 = id_;
  ::epoll_ctl(loop_.set_, EPOLL_CTL_MOD, fd_, &watch);
}

}  // namespace aquapool::client::tcp
