#include "tracking/stale_watch.hpp"

namespace aquapool::tracking {

std::optional<Freshness> StaleWatch::observe(std::uint32_t sensor, std::int64_t sample_ns, std::int64_t now_ns) {
  if (sensor >= state_.size()) state_.resize(sensor + std::size_t{1}, Freshness::Fresh);
  const Freshness now = now_ns - sample_ns > timeout_ns_ ? Freshness::Stale : Freshness::Fresh;
  if (now == state_[sensor]) return std::nullopt;
  state_[sensor] = now;
  return now;
}

}  // namespace aquapool::tracking
