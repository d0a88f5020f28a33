#pragma once
// Estimate of the offset between this process's steady clock and the server's, from
// NTP-style ping samples. Pure arithmetic: the client schedules the pings.
//
// offset = ((t2 − t1) + (t3 − t4)) / 2 is exact when the request and the reply take
// equally long; an asymmetric delay biases it by at most half the round trip. So the
// estimate uses the sample with the smallest round trip among the last `window`
// samples (the minimum-RTT filter): the quickest exchange had the least room for
// queueing on either leg, and a late, delayed sample cannot drag the offset away.
//
// A server on this process's own clock (same kernel and time namespace, which its
// pong says: protocol/clock_domain.hpp) needs no estimate: the offset is exactly 0.
// ClockMode::Estimate estimates it anyway, as across hosts; the clock bench measures
// the estimate that way.
//
// Not thread-safe; the owner serialises access.

#include <cstddef>
#include <cstdint>
#include <deque>
#include <optional>

namespace aquapool::client {

// t1 client send, t2 server receive, t3 server send, t4 client receive (ns).
struct ClockSample {
  std::int64_t t1 = 0;
  std::int64_t t2 = 0;
  std::int64_t t3 = 0;
  std::int64_t t4 = 0;
  bool same_clock = false;  // the server's clock is this process's (its pong said so)

  std::int64_t rtt_ns() const { return (t4 - t1) - (t3 - t2); }
  std::int64_t offset_ns() const { return ((t2 - t1) + (t3 - t4)) / 2; }
};

struct ClockEstimate {
  std::int64_t offset_ns = 0;  // server clock − client clock
  std::int64_t rtt_ns = 0;     // round trip of the sample the offset came from
  std::size_t samples = 0;     // samples in the window; 0: no estimate yet
  bool same_clock = false;     // offset 0 because the clocks are one, not estimated
};

enum class ClockMode { Auto, Estimate };

class ClockSync {
 public:
  explicit ClockSync(std::size_t window = 16, ClockMode mode = ClockMode::Auto)
      : window_(window == 0 ? 1 : window), mode_(mode) {}

  // Samples with a negative round trip (a clock that went backwards, a bogus pong)
  // are dropped: they would win the minimum-RTT filter for the wrong reason.
  void add(const ClockSample& sample);
  void reset() { samples_.clear(); }

  ClockEstimate estimate() const;

 private:
  std::size_t window_;
  ClockMode mode_;
  std::deque<ClockSample> samples_;
};

}  // namespace aquapool::client
