#pragma once
// The recent versions of the sensor pool, as a render node's sync modes pick them
// (pools/version_history.hpp: newest, newest stamped at or before a time, a released
// version), plus each sensor's recent distinct samples for prediction.

#include <cstdint>
#include <memory>
#include <vector>

#include "pools/elements.hpp"
#include "pools/version_history.hpp"
#include "tracking/prediction.hpp"

namespace aquapool::tracking {

struct SensorVersion {
  std::uint64_t version = 0;
  std::int64_t present_at_ns = 0;  // server clock; the tracker stamps its sample time
  std::vector<pools::SensorElement> sensors;
};

using SensorVersionPtr = std::shared_ptr<const SensorVersion>;

class SensorHistory : public pools::VersionHistory<SensorVersion> {
 public:
  using VersionHistory::VersionHistory;

  // Up to `count` samples of `sensor` as of `version` (oldest first), one per distinct
  // time stamp, skipping those whose pose is invalid (validated_pose throws). Empty
  // when the sensor never had a valid sample.
  std::vector<TimedPose> samples(std::uint32_t sensor, std::uint64_t version, std::size_t count) const;
};

}  // namespace aquapool::tracking
