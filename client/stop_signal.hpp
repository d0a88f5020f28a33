#pragma once
// The stop of a client process whose main loop polls a flag (the render node, the
// relay, the tracker, the animator): SIGINT and SIGTERM only set it, which is all a
// signal handler may safely do, and the loop ends its work and returns.

#include <atomic>
#include <csignal>

namespace aquapool::client {

inline std::atomic<bool> stop_requested{false};

// From now on SIGINT and SIGTERM set stop_requested.
inline void stop_on_signals() {
  static_assert(std::atomic<bool>::is_always_lock_free, "a signal handler may only touch a lock-free atomic");
  const auto request_stop = [](int) { stop_requested = true; };
  std::signal(SIGINT, request_stop);
  std::signal(SIGTERM, request_stop);
}

}  // namespace aquapool::client
