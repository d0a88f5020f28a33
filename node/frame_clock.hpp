#pragma once
// The clocks a frame scheduler reads and the sleep it waits with, injected so that
// the schedulers run on synthetic timelines in tests (tests/node/) exactly as they
// run against the steady clock and the server-clock estimate in a node.

#include <cstdint>

namespace aquapool::node {

class FrameClock {
 public:
  virtual ~FrameClock() = default;
  // This host's steady clock, ns.
  virtual std::int64_t local_now_ns() const = 0;
  // The server's clock minus this host's as this node knows it, ns (the grid and the
  // barrier's present times are in the server's clock).
  virtual std::int64_t server_offset_ns() const = 0;
  virtual void sleep_until_local(std::int64_t local_ns) = 0;

  std::int64_t server_now_ns() const { return local_now_ns() + server_offset_ns(); }
  // From the offset alone, not from two clock reads a moment apart: nodes on one clock
  // map one present time to the very same local instant.
  std::int64_t to_local(std::int64_t server_ns) const { return server_ns - server_offset_ns(); }
  std::int64_t to_server(std::int64_t local_ns) const { return local_ns + server_offset_ns(); }
};

}  // namespace aquapool::node
