#include "node/node_status.hpp"

#include <algorithm>

#include "protocol/byte_io.hpp"
#include "protocol/error.hpp"

namespace aquapool::node {

using protocol::ErrorCode;
using protocol::ProtocolError;

bool unwritten_element(std::span<const std::byte> bytes, std::uint32_t size, std::string_view what) {
  if (bytes.size() != size) {
    throw ProtocolError(ErrorCode::WrongElementSize, "a " + std::string(what) + " element is " + std::to_string(size) +
                                                         " bytes, got " + std::to_string(bytes.size()));
  }
  return std::all_of(bytes.begin(), bytes.end(), [](std::byte b) { return b == std::byte{0}; });
}

protocol::Bytes encode_node_status(const NodeStatus& s) {
  protocol::Bytes out;
  protocol::ByteWriter w(out);
  w.integer(s.written_at_ns);
  w.integer(s.frame_time_p95_ns);
  w.integer(s.drawn_version);
  w.integer(s.frames);
  w.integer(s.missed_presents);
  w.f32(s.fps);
  w.integer(static_cast<std::uint8_t>(s.sync));
  w.integer(static_cast<std::uint8_t>(s.stopped ? 1 : 0));
  w.integer(s.grid_multiple);
  w.integer(s.update_lag_max_ns);
  w.integer(s.lag_multiple);
  out.resize(kNodeStatusElementSize);
  return out;
}

std::optional<NodeStatus> decode_node_status(std::span<const std::byte> bytes) {
  if (unwritten_element(bytes, kNodeStatusElementSize, "node-status")) return std::nullopt;
  protocol::ByteReader r(bytes);
  NodeStatus s;
  s.written_at_ns = r.integer<std::int64_t>("written_at_ns");
  s.frame_time_p95_ns = r.integer<std::int64_t>("frame_time_p95_ns");
  s.drawn_version = r.integer<std::uint64_t>("drawn_version");
  s.frames = r.integer<std::uint64_t>("frames");
  s.missed_presents = r.integer<std::uint64_t>("missed_presents");
  s.fps = r.f32("fps");
  const auto sync = r.integer<std::uint8_t>("sync");
  const auto stopped = r.integer<std::uint8_t>("stopped");
  s.grid_multiple = r.integer<std::uint32_t>("grid_multiple");
  s.update_lag_max_ns = r.integer<std::int64_t>("update_lag_max_ns");
  s.lag_multiple = r.integer<std::uint32_t>("lag_multiple");
  if (sync > static_cast<std::uint8_t>(SyncMode::Barrier)) {
    throw ProtocolError(ErrorCode::InvalidArgument, "node-status sync: " + std::to_string(sync) +
                                                        " is no sync mode (0 free, 1 locked, 2 barrier)");
  }
  if (stopped > 1) throw ProtocolError(ErrorCode::InvalidArgument, "node-status stopped: expected 0 or 1");
  if (s.grid_multiple == 0) throw ProtocolError(ErrorCode::InvalidArgument, "node-status grid_multiple: 0");
  if (s.lag_multiple == 0) throw ProtocolError(ErrorCode::InvalidArgument, "node-status lag_multiple: 0");
  s.sync = static_cast<SyncMode>(sync);
  s.stopped = stopped == 1;
  return s;
}

}  // namespace aquapool::node
