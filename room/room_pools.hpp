#pragma once
// The room's projectors and pipes, written into their pools for the render nodes to
// read: element i of each pool is the config's entry i.

#include "client/client.hpp"
#include "room/room_config.hpp"

namespace aquapool::room {

// Attach: a server's config declares both pools (the room check made sure the counts
// agree). Allocate: nothing holds them yet (over DDS, with no server).
enum class RoomPools { Attach, Allocate };

void write_room_pools(client::Client& writer, const RoomConfig& config, RoomPools how);

}  // namespace aquapool::room
