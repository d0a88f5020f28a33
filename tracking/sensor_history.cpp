#include "tracking/sensor_history.hpp"

#include <algorithm>

namespace aquapool::tracking {

void SensorHistory::push(SensorVersionPtr version) {
  std::lock_guard lock(mutex_);
  if (!versions_.empty() && version->version <= versions_.back()->version) return;
  versions_.push_back(std::move(version));
  if (versions_.size() > capacity_) versions_.pop_front();
}

SensorVersionPtr SensorHistory::newest() const {
  std::lock_guard lock(mutex_);
  return versions_.empty() ? nullptr : versions_.back();
}

SensorVersionPtr SensorHistory::newest_stamped_before(std::int64_t time_ns) const {
  std::lock_guard lock(mutex_);
  for (auto it = versions_.rbegin(); it != versions_.rend(); ++it) {
    if ((*it)->present_at_ns <= time_ns) return *it;
  }
  return nullptr;
}

SensorVersionPtr SensorHistory::at_version(std::uint64_t version) const {
  std::lock_guard lock(mutex_);
  for (auto it = versions_.rbegin(); it != versions_.rend(); ++it) {
    if ((*it)->version <= version) return *it;
  }
  return nullptr;
}

std::vector<TimedPose> SensorHistory::samples(std::uint32_t sensor, std::uint64_t version, std::size_t count) const {
  std::vector<TimedPose> out;
  std::lock_guard lock(mutex_);
  for (auto it = versions_.rbegin(); it != versions_.rend() && out.size() < count; ++it) {
    const SensorVersion& v = **it;
    if (v.version > version || sensor >= v.sensors.size()) continue;
    const auto& element = v.sensors[sensor];
    if (!out.empty() && element.timestamp_ns >= out.back().time_ns) continue;  // the same sample, unchanged
    try {
      out.push_back({element.timestamp_ns, validated_pose(element)});
    } catch (const TrackingError&) {
      // A rejected pose is not a sample: the one before it stands.
    }
  }
  std::reverse(out.begin(), out.end());
  return out;
}

}  // namespace aquapool::tracking
