#pragma once
// The server clock: steady_clock (CLOCK_MONOTONIC) in nanoseconds. Commit stamps and
// ClockPong t2/t3 use it, so clients can map commit times onto their own clocks.

#include <chrono>
#include <cstdint>

namespace aquapool::server {

inline std::int64_t now_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

}  // namespace aquapool::server
