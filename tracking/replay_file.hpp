#pragma once
// A recorded tracking file: one sample line (tracking/sample_line.hpp) per line, times
// not decreasing. Malformed lines are kept as messages, never fatal: a recording with
// a few bad lines still replays.

#include <filesystem>
#include <string>
#include <vector>

#include "tracking/sample_line.hpp"

namespace aquapool::tracking {

struct Recording {
  std::vector<Sample> samples;      // in file order
  std::vector<std::string> malformed;  // "FILE:LINE: why", one per rejected line
};

// Throws TrackingError if the file cannot be read; a line whose time goes backwards
// counts as malformed.
Recording load_recording(const std::filesystem::path& path, std::uint32_t sensor_count);

}  // namespace aquapool::tracking
