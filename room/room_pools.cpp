#include "room/room_pools.hpp"

#include <string>
#include <vector>

#include "pools/elements.hpp"

namespace aquapool::room {
namespace {

template <typename Element>
void write_elements(client::Client& writer, const std::string& pool_name, protocol::PoolKind kind,
                    const std::vector<Element>& elements, RoomPools how) {
  const auto pool = how == RoomPools::Allocate
                        ? writer.allocate(pool_name, kind, static_cast<std::uint32_t>(elements.size()))
                        : writer.attach(pool_name);
  std::vector<protocol::ElementRange> ranges;
  for (std::uint32_t i = 0; i < elements.size(); ++i) ranges.push_back({i, 1, pools::encode(elements[i])});
  writer.write(pool, std::move(ranges));
}

}  // namespace

void write_room_pools(client::Client& writer, const RoomConfig& config, RoomPools how) {
  write_elements(writer, "projectors", protocol::PoolKind::Projector, config.projectors, how);
  write_elements(writer, "pipes", protocol::PoolKind::Pipe, config.pipes, how);
}

}  // namespace aquapool::room
