#include "client/ctl/room_check.hpp"

#include "room/room_config.hpp"

namespace aquapool::client::ctl {

void check_room(const std::filesystem::path& file, std::ostream& out) {
  const auto room = room::load_room_config(file);
  out << file.string() << ": a room of " << room.displays.size() << " display(s) on " << room.hosts.size()
      << " host(s); aquapoold on " << room.server_host << "; scene " << room.scene.string()
      << (room.tracking ? "; head-tracked" : "") << "\n";
  for (const auto& display : room.displays) {
    const auto& pipe = room.pipes.at(display.pipe);
    out << "  " << display.name << " on " << display.host << ": " << pipe.width << "x" << pipe.height << ", "
        << pipe.channel_count << " channel(s)\n";
  }
}

}  // namespace aquapool::client::ctl
