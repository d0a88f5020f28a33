#pragma once
// The clock of every stamp the protocol carries: steady_clock (CLOCK_MONOTONIC) in
// nanoseconds. The server stamps commits and ClockPong t2/t3 with it, clients stamp
// t1/t4 and map commit times onto their own with it, and the benches measure every
// latency with it. In protocol/ because the server and the client library both need
// it and neither may include the other.

#include <chrono>
#include <cstdint>

namespace aquapool::protocol {

inline std::int64_t steady_now_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

}  // namespace aquapool::protocol
