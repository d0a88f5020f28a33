#include "client/clock_sync.hpp"

#include <algorithm>
#include <limits>

namespace aquapool::client {

void ClockSync::add(const ClockSample& sample) {
  if (sample.rtt_ns() < 0) return;
  samples_.push_back(sample);
  while (samples_.size() > window_) samples_.pop_front();
}

ClockEstimate ClockSync::estimate() const {
  if (samples_.empty()) return {};
  // The newest pong speaks for the server now (one that restarted on another host
  // says so), and only samples against the same kind of clock are compared.
  const bool same_clock = mode_ == ClockMode::Auto && samples_.back().same_clock;
  const auto rtt = [&](const ClockSample& s) {
    const bool comparable = mode_ == ClockMode::Estimate || s.same_clock == samples_.back().same_clock;
    return comparable ? s.rtt_ns() : std::numeric_limits<std::int64_t>::max();
  };
  const auto best = std::min_element(samples_.begin(), samples_.end(),
                                     [&](const ClockSample& a, const ClockSample& b) { return rtt(a) < rtt(b); });
  return {same_clock ? 0 : best->offset_ns(), best->rtt_ns(), samples_.size(), same_clock};
}

}  // namespace aquapool::client
