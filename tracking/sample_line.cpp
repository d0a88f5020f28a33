#include "tracking/sample_line.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <vector>

namespace aquapool::tracking {
namespace {

constexpr std::array<std::string_view, 10> kFields{"time_s", "sensor", "x",  "y",  "z",
                                                   "qx",     "qy",     "qz", "qw", "buttons"};
constexpr std::size_t kMaxLineLength = 512;

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r' || s.back() == '\n')) s.remove_suffix(1);
  return s;
}

template <typename T>
bool parse_number(std::string_view text, T& out) {
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), out);
  return error == std::errc{} && end == text.data() + text.size();
}

}  // namespace

ParsedLine parse_sample_line(std::string_view line, std::uint32_t sensor_count) {
  if (line.size() > kMaxLineLength) return "longer than " + std::to_string(kMaxLineLength) + " characters";
  line = trim(line);
  if (line.empty() || line.front() == '#' || line.starts_with(kFields[0])) return NoSample{};
  std::vector<std::string_view> cells;
  for (std::size_t start = 0;;) {
    const auto comma = line.find(',', start);
    cells.push_back(trim(line.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start)));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  if (cells.size() != kFields.size()) {
    return std::to_string(cells.size()) + " fields, expected " + std::to_string(kFields.size()) +
           " (time_s,sensor,x,y,z,qx,qy,qz,qw,buttons)";
  }
  std::array<double, 8> reals{};  // time_s, x, y, z, qx, qy, qz, qw
  Sample sample;
  for (std::size_t i = 0, r = 0; i < cells.size(); ++i) {
    const bool integral = kFields[i] == "sensor" || kFields[i] == "buttons";
    const bool ok = integral ? parse_number(cells[i], kFields[i] == "sensor" ? sample.sensor : sample.buttons)
                             : parse_number(cells[i], reals[r++]);
    if (!ok) return "field '" + std::string(kFields[i]) + "': not a number: '" + std::string(cells[i]) + "'";
  }
  if (sample.sensor >= sensor_count) {
    return "field 'sensor': " + std::to_string(sample.sensor) + " is not below the pool's " +
           std::to_string(sensor_count) + " sensors";
  }
  sample.time_s = reals[0];
  if (!std::isfinite(sample.time_s)) return "field 'time_s': not finite";
  try {
    sample.pose = validated_pose(
        {static_cast<float>(reals[1]), static_cast<float>(reals[2]), static_cast<float>(reals[3])},
        {static_cast<float>(reals[4]), static_cast<float>(reals[5]), static_cast<float>(reals[6]),
         static_cast<float>(reals[7])});
  } catch (const TrackingError& e) {
    return e.what();
  }
  return sample;
}

pools::SensorElement to_sensor_element(const Sample& sample, std::int64_t timestamp_ns) {
  pools::SensorElement e;
  e.id = sample.sensor;
  e.buttons = sample.buttons;
  e.timestamp_ns = timestamp_ns;
  const auto& p = sample.pose.position;
  const auto& q = sample.pose.orientation;
  e.position = {static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z())};
  e.orientation = {static_cast<float>(q.x()), static_cast<float>(q.y()), static_cast<float>(q.z()),
                   static_cast<float>(q.w())};
  return e;
}

}  // namespace aquapool::tracking
