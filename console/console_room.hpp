#pragma once
// The room a console shows, from the room config (deploy/aqua-room.json) as `room up`
// and `room check` read it (room/room_config.hpp, strictly): the displays in the
// config's order, each with its pipe's size and its place on the page as the room's
// geometry says. The config itself is kept as written for /api/room.
//
// The place comes from the screen of each display's first channel (its projector's
// corners). When every screen faces the same way (a wall), the screens are laid out
// as seen from the front; otherwise (a CAVE, the AQUA room's table and corners) as
// seen from above. Distinct positions along each page axis become grid columns and
// rows, so the AQUA room is a 3×3 grid with the table in the middle cell.
//
// layout_console_room is a pure function of the parsed room; load_console_room reads
// the file once.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "room/room_config.hpp"

namespace aquapool::console {

struct GridPlace {
  std::uint32_t column = 0, row = 0;  // from 0, left to right and top to bottom
};

struct ConsoleDisplay {
  std::string name{};
  std::uint32_t width = 0, height = 0;  // its pipe's frame size; 0: the config gives none
  GridPlace place{};
};

struct ConsoleRoom {
  std::vector<ConsoleDisplay> displays;
  std::uint32_t columns = 1, rows = 1;
  bool plan_view = false;  // laid out from above (screens facing different ways)
  nlohmann::json config;   // as written
};

// `config` is left empty.
ConsoleRoom layout_console_room(const room::RoomConfig& room);
// Throws room::RoomConfigError, which names the file and the field.
ConsoleRoom load_console_room(const std::filesystem::path& path);

}  // namespace aquapool::console
