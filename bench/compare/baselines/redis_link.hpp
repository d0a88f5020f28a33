#pragma once
// Redis pub/sub as a compared system: the bench starts its own redis-server (Debian's
// redis-server binary, not the system service) on an ephemeral loopback port with
// persistence off, publishes with hiredis, and each receiver SUBSCRIBEs to one
// channel. Built only where hiredis was found (AQUAPOOL_WITH_REDIS).

#include <memory>
#include <optional>
#include <string>

#include "bench/compare/link.hpp"

namespace aquapool::bench::compare::baselines {

// Why the Redis rows cannot run on this host (redis-server not on PATH), or nullopt.
std::optional<std::string> redis_unavailable();
std::unique_ptr<PublishingSide> start_redis_side(const LinkOptions& options);
std::unique_ptr<ReceivingSide> connect_redis_receiver(const LinkOptions& options, const std::string& address,
                                                      PayloadHandler handler);

}  // namespace aquapool::bench::compare::baselines
