#include "tracking/replay_file.hpp"

#include <fstream>

namespace aquapool::tracking {

Recording load_recording(const std::filesystem::path& path, std::uint32_t sensor_count) {
  std::ifstream in(path);
  if (!in) throw TrackingError("cannot read tracking file " + path.string());
  Recording recording;
  std::string line;
  for (std::size_t number = 1; std::getline(in, line); ++number) {
    const std::string where = path.string() + ":" + std::to_string(number) + ": ";
    auto parsed = parse_sample_line(line, sensor_count);
    if (auto* why = std::get_if<std::string>(&parsed)) {
      recording.malformed.push_back(where + *why);
    } else if (auto* sample = std::get_if<Sample>(&parsed)) {
      if (!recording.samples.empty() && sample->time_s < recording.samples.back().time_s) {
        recording.malformed.push_back(where + "time_s " + std::to_string(sample->time_s) + " goes back before " +
                                      std::to_string(recording.samples.back().time_s));
      } else {
        recording.samples.push_back(*sample);
      }
    }
  }
  return recording;
}

}  // namespace aquapool::tracking
