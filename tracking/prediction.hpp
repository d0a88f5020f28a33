#pragma once
// Head-pose prediction over the motion-to-photon latency: the accuracy knob between a
// lagging picture (none) and one that overshoots on noise (constant acceleration).
// aquapool-bench tracking measures each one's eye error and cost.

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "tracking/pose.hpp"

namespace aquapool::tracking {

enum class Prediction { None, ConstantVelocity, ConstantAcceleration };

std::string_view prediction_name(Prediction p);  // "none", "velocity", "acceleration"
std::optional<Prediction> prediction_from_name(std::string_view name);

struct TimedPose {
  std::int64_t time_ns = 0;
  Pose pose;
};

// No extrapolation reaches farther than this past the newest sample: a sensor that
// stopped updating holds its last pose instead of drifting off along its last velocity.
inline constexpr std::int64_t kMaxPredictionNs = 200'000'000;

// The pose at `at_ns` from `samples` (oldest first, times strictly increasing; at
// least one). ConstantVelocity extrapolates the last two samples, ConstantAcceleration
// the parabola through the last three (position; orientation turns at the last two
// samples' angular velocity in both). Falls back to a lower order when there are too
// few samples or two share a time stamp, and to the newest pose when `at_ns` is before
// it or more than kMaxPredictionNs after it. Throws TrackingError on no samples.
Pose predict(std::span<const TimedPose> samples, std::int64_t at_ns, Prediction method);

}  // namespace aquapool::tracking
