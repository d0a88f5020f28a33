#include "client/clock_sync.hpp"

#include <algorithm>

namespace aquapool::client {

void ClockSync::add(const ClockSample& sample) {
  if (sample.rtt_ns() < 0) return;
  samples_.push_back(sample);
  while (samples_.size() > window_) samples_.pop_front();
}

ClockEstimate ClockSync::estimate() const {
  if (samples_.empty()) return {};
  const auto best = std::min_element(samples_.begin(), samples_.end(),
                                     [](const ClockSample& a, const ClockSample& b) { return a.rtt_ns() < b.rtt_ns(); });
  return {best->offset_ns(), best->rtt_ns(), samples_.size()};
}

}  // namespace aquapool::client
