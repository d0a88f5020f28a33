#pragma once
// This process's steady clock (CLOCK_MONOTONIC) in nanoseconds: the time base of clock
// samples, commit stamps mapped onto this host, and every latency a bench measures.

#include <chrono>
#include <cstdint>

namespace aquapool::client {

inline std::int64_t steady_now_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

}  // namespace aquapool::client
