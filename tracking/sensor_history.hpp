#pragma once
// The recent versions of the sensor pool, as a render node's sync modes pick them
// (the same choices as node/state_history.hpp makes for data pools: newest, newest
// stamped at or before a time, a released version), plus each sensor's recent
// distinct samples for prediction. Filled by the update callback (event thread), read
// by the render thread; the lock guards a deque of pointers, never a copy of samples.

#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <vector>

#include "pools/elements.hpp"
#include "tracking/prediction.hpp"

namespace aquapool::tracking {

struct SensorVersion {
  std::uint64_t version = 0;
  std::int64_t present_at_ns = 0;  // server clock; the tracker stamps its sample time
  std::vector<pools::SensorElement> sensors;
};

using SensorVersionPtr = std::shared_ptr<const SensorVersion>;

class SensorHistory {
 public:
  explicit SensorHistory(std::size_t capacity = 512) : capacity_(capacity) {}

  // Versions must arrive in increasing order; an older or equal one is ignored.
  void push(SensorVersionPtr version);

  SensorVersionPtr newest() const;
  SensorVersionPtr newest_stamped_before(std::int64_t time_ns) const;
  SensorVersionPtr at_version(std::uint64_t version) const;

  // Up to `count` samples of `sensor` as of `version` (oldest first), one per distinct
  // time stamp, skipping those whose pose is invalid (validated_pose throws). Empty
  // when the sensor never had a valid sample.
  std::vector<TimedPose> samples(std::uint32_t sensor, std::uint64_t version, std::size_t count) const;

 private:
  mutable std::mutex mutex_;
  std::deque<SensorVersionPtr> versions_;
  std::size_t capacity_;
};

}  // namespace aquapool::tracking
