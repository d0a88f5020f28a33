#pragma once
// What each render node publishes about itself in the node-status data pool: its
// frame times, the grid multiple it needs in locked mode, what it drew and how it is
// doing. Locked nodes derive their common grid from it (locked_grid.hpp); an operator
// reads it (`aquapool-ctl dump node-status`, later the console).
//
// One element per node, at its status slot (--status-slot, by default its display);
// the element is kNodeStatusElementSize bytes of fixed little-endian fields, the
// rest zero, so fields can be added without reshaping the pool.

#include <cstdint>
#include <optional>
#include <span>
#include <string_view>

#include "node/sync_mode.hpp"
#include "protocol/access_rights.hpp"
#include "protocol/messages.hpp"

namespace aquapool::node {

using protocol::kNodeStatusPool;
inline constexpr std::uint32_t kNodeStatusSlots = 64;
inline constexpr std::uint32_t kNodeStatusElementSize = 64;

struct NodeStatus {
  std::int64_t written_at_ns = 0;        // server clock; 0: the slot was never written
  std::int64_t frame_time_p95_ns = 0;    // last second's, from when each frame was due to start to its draw's end
  std::uint64_t drawn_version = 0;       // data-pool version of the newest frame
  std::uint64_t frames = 0;              // presented so far
  std::uint64_t missed_presents = 0;     // frames shown after their scheduled time
  float fps = 0;                         // presented frames per second, last second
  SyncMode sync = SyncMode::Free;
  std::uint32_t grid_multiple = 1;       // locked: display periods its frames need
  bool stopped = false;                  // written once when the node stops cleanly
  std::int64_t update_lag_max_ns = 0;    // last second's longest, from a version's stamp to its arrival here
  std::uint32_t lag_multiple = 1;        // locked: display periods its updates need to arrive

  bool operator==(const NodeStatus&) const = default;
};

// Whether a node-owned element of `size` bytes (a status, the grid plan) was never
// written: all zero. Throws protocol::ProtocolError(WrongElementSize) naming `what`
// for an element of another size.
bool unwritten_element(std::span<const std::byte> bytes, std::uint32_t size, std::string_view what);

protocol::Bytes encode_node_status(const NodeStatus& status);
// nullopt for an element that was never written (all zero); throws
// protocol::ProtocolError(WrongElementSize or InvalidArgument) naming the field for
// a malformed one.
std::optional<NodeStatus> decode_node_status(std::span<const std::byte> bytes);

}  // namespace aquapool::node
