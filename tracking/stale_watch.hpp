#pragma once
// Tells when a sensor stops updating and when it comes back, once per change, so a
// render node can say so without logging every frame. The pose itself is not touched:
// a stale sensor's last pose stays in use.

#include <cstdint>
#include <optional>
#include <vector>

namespace aquapool::tracking {

enum class Freshness { Fresh, Stale };

class StaleWatch {
 public:
  explicit StaleWatch(std::int64_t timeout_ns) : timeout_ns_(timeout_ns) {}

  // `sample_ns`: the sensor's newest time stamp, `now_ns`: the same clock's now. Returns
  // the new state when it differs from the last one reported for this sensor (a sensor
  // starts out fresh).
  std::optional<Freshness> observe(std::uint32_t sensor, std::int64_t sample_ns, std::int64_t now_ns);

 private:
  std::int64_t timeout_ns_;
  std::vector<Freshness> state_;
};

}  // namespace aquapool::tracking
