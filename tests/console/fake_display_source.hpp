#pragma once
// A DisplaySource whose readings the test sets, display by display.

#include <map>
#include <string>

#include "console/display_source.hpp"

namespace aquapool::console {

class FakeDisplaySource : public DisplaySource {
 public:
  DisplayReading read(const std::string& display) override {
    const auto it = readings.find(display);
    return it == readings.end() ? DisplayReading{.host = "fake", .problem = "not set"} : it->second;
  }
  // A 64x32 grey frame `frame` presented at `present_ns`, version `version`.
  void show(const std::string& display, std::uint64_t frame, std::int64_t present_ns, std::uint64_t version) {
    node::TappedFrame f;
    f.info = {.frame = frame, .present_time_ns = present_ns, .version = version};
    f.width = 64;
    f.height = 32;
    f.rgba.assign(64 * 32 * 4, 128);
    readings[display] = {.host = "fake", .frame = f, .recent = {f.info}};
  }

  std::map<std::string, DisplayReading> readings;
};

}  // namespace aquapool::console
