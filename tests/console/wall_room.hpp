#pragma once
// A room as `room up` takes it (room/room_config.hpp), for the console's tests: a
// wall of one-unit screens facing the same way, `columns` to a row, listed bottom row
// first, each display's pipe `width` × `height`. Its scene is the repository's fan, by
// its absolute path, so that the room parses wherever the file is written.

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace aquapool::console::test {

inline nlohmann::json wall_room(const std::vector<std::string>& names, int columns, std::uint32_t width,
                                std::uint32_t height) {
  using nlohmann::json;
  const auto count = static_cast<int>(names.size());
  json room = {{"server",
                {{"pools",
                  {{{"name", "projectors"}, {"kind", "projector"}, {"element_count", count}},
                   {{"name", "pipes"}, {"kind", "pipe"}, {"element_count", count}}}}}},
               {"displays", names},
               {"scene", AQUAPOOL_SOURCE_DIR "/scenes/fan.json"},
               {"pipes", json::array()},
               {"projectors", json::array()}};
  for (int i = 0; i < count; ++i) {
    const double x = i % columns, y = i / columns;
    room["pipes"].push_back({{"width", width},
                             {"height", height},
                             {"channels", {{{"viewport", {0, 0, width, height}}, {"projector", i}}}}});
    room["projectors"].push_back({{"eye", {x + 0.5, y + 0.5, 2}},
                                  {"lower_left", {x, y, 0}},
                                  {"lower_right", {x + 1, y, 0}},
                                  {"upper_left", {x, y + 1, 0}}});
  }
  return room;
}

}  // namespace aquapool::console::test
