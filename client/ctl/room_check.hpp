#pragma once
// `aquapool-ctl room check FILE`: the room config checked without starting anything
// (room/room_config.hpp); prints what the room is, one line a display.

#include <filesystem>
#include <ostream>

namespace aquapool::client::ctl {

// Throws room::RoomConfigError naming the file and the JSON path that is wrong.
void check_room(const std::filesystem::path& file, std::ostream& out);

}  // namespace aquapool::client::ctl
