#pragma once
// aquapool-ctl room up|status|logs|restart|down FILE (docs/ROOM.md): the room's
// lifecycle through its hosts' agents (room/room_control.hpp), printed for a person.

#include <cstdint>
#include <filesystem>
#include <ostream>
#include <string>

namespace aquapool::client::ctl {

struct RoomCommand {
  std::string op;  // up, status, logs, restart, down
  std::filesystem::path file;
  std::string name;             // logs, restart
  std::uint64_t bytes = 16384;  // logs
  bool follow = false;          // logs: keep printing what comes
  double seconds = 0;           // logs --follow: stop after this long (0: until interrupted)
  double timeout_s = 30;        // up: until every display draws; down: until nothing runs
  double update_hz = 30;        // up: the animator's rate
};

// Returns the exit code: 0, or 1 when `down` left something running or could not
// reach a host. Throws std::runtime_error naming what failed.
int run_room_command(const RoomCommand& command, const std::string& token, std::ostream& out);

}  // namespace aquapool::client::ctl
