#pragma once
// aquapool-ctl's subcommands, each on a connected Client, writing to `out`. They
// throw protocol::ProtocolError with the server's code and message on failure.

#include <cstdint>
#include <iosfwd>
#include <optional>
#include <string>

#include "client/client.hpp"

namespace aquapool::client::ctl {

void list_pools(Client& client, std::ostream& out);
// One "NAME VALUE" line per counter and gauge, in the server's order.
void print_stats(Client& client, std::ostream& out);
void dump_pool(Client& client, const std::string& pool, std::ostream& out);
void write_element(Client& client, const std::string& pool, std::uint32_t index, const std::string& json,
                   std::ostream& out);

struct WatchLimits {
  std::optional<std::uint64_t> count;  // updates to print before returning
  std::optional<double> seconds;       // how long to watch
};
// Unbounded (both limits empty) watches until the process is stopped.
void watch_pool(Client& client, const std::string& pool, const WatchLimits& limits, std::ostream& out);

}  // namespace aquapool::client::ctl
