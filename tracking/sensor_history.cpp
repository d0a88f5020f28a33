#include "tracking/sensor_history.hpp"

#include <algorithm>

namespace aquapool::tracking {

std::vector<TimedPose> SensorHistory::samples(std::uint32_t sensor, std::uint64_t version, std::size_t count) const {
  std::vector<TimedPose> out;
  newest_first([&](const SensorVersion& v) {
    if (out.size() >= count) return false;
    if (v.version > version || sensor >= v.sensors.size()) return true;
    const auto& element = v.sensors[sensor];
    if (!out.empty() && element.timestamp_ns >= out.back().time_ns) return true;  // the same sample, unchanged
    try {
      out.push_back({element.timestamp_ns, validated_pose(element)});
    } catch (const TrackingError&) {
      // A rejected pose is not a sample: the one before it stands.
    }
    return true;
  });
  std::reverse(out.begin(), out.end());
  return out;
}

}  // namespace aquapool::tracking
