#pragma once
// A loopback TCP port nobody listens on right now, for servers that cannot pick
// their own and report it (redis-server). Another process may take it before the
// server binds, so callers retry with a fresh one when the server fails to start.

#include <cstdint>

namespace aquapool::bench::compare::baselines {

// Throws std::runtime_error when no socket can be bound.
std::uint16_t free_loopback_port();

}  // namespace aquapool::bench::compare::baselines
