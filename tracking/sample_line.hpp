#pragma once
// The one text form of a tracker sample, shared by replay files and UDP datagrams
// (docs/TRACKING.md):
//
//   time_s,sensor,x,y,z,qx,qy,qz,qw,buttons
//
// time_s: seconds (replay: since the recording started; UDP: the bridge's own clock,
// kept for its log, the receiver stamps arrival), sensor: element of the sensor pool,
// position in world units, orientation a quaternion (normalised if within
// kQuaternionNormTolerance of unit length, else rejected), buttons a bit mask.

#include <cstdint>
#include <string>
#include <string_view>
#include <variant>

#include "tracking/pose.hpp"

namespace aquapool::tracking {

struct Sample {
  double time_s = 0;
  std::uint32_t sensor = 0;
  Pose pose;
  std::uint32_t buttons = 0;
};

// A line that is blank, a comment (starting with '#') or the header (starting with
// "time_s") holds no sample.
struct NoSample {};

// The sample, NoSample, or the reason the line is malformed (naming the field).
using ParsedLine = std::variant<Sample, NoSample, std::string>;

ParsedLine parse_sample_line(std::string_view line, std::uint32_t sensor_count);

// The sample as a sensor element stamped `timestamp_ns` (server clock).
pools::SensorElement to_sensor_element(const Sample& sample, std::int64_t timestamp_ns);

}  // namespace aquapool::tracking
