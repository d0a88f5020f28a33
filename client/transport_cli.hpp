#pragma once
// What every aquapool client command line takes to reach the pools, chosen by
// "--transport tcp|dds": over TCP "--server HOST:PORT" and "--token-file FILE"
// (aquapoold), over DDS "--dds-domain N" and "--dds-config loopback|lan|FILE" (no
// server; docs/DDS.md). One function adds them and one turns them into ClientOptions,
// so every binary accepts the same flags and says the same thing about bad ones.

#include <cstdint>
#include <string>
#include <vector>

#include "client/client.hpp"

namespace CLI {
class App;
}

namespace aquapool::client {

inline constexpr const char* kDefaultServer = "127.0.0.1:7400";

struct TransportFlags {
  std::string transport = "tcp";
  std::string server;  // empty: kDefaultServer over TCP; refused over DDS
  std::string token_file;
  std::uint32_t dds_domain = 0;
  std::string dds_config;  // empty or "loopback": deploy/cyclonedds-loopback.xml
};

// Adds --transport, --server, --token-file, --dds-domain and --dds-config to `app`.
void add_transport_options(CLI::App& app, TransportFlags& flags);
// Only --transport, --dds-domain and --dds-config: for aquapool-bench, which starts
// its own aquapoold over TCP and so takes no --server.
void add_transport_choice(CLI::App& app, TransportFlags& flags);

// The options the flags ask for. Throws ProtocolError(InvalidArgument) naming the
// flag: a bad address, an unreadable token file, a --dds-config that is neither a
// known name nor a file, --server with --transport dds (there is no server to reach).
ClientOptions client_options(const TransportFlags& flags);

// "loopback" and "lan" name deploy/cyclonedds-<name>.xml of the data directory
// (client/data_files.hpp); empty means loopback; anything else is a file path and
// must exist.
std::string resolve_dds_config(const std::string& name_or_path);

// The same flags as arguments for a child process (the bench's animator and nodes),
// with `server` for TCP; over DDS no --server is passed.
std::vector<std::string> transport_args(const TransportFlags& flags, const std::string& server);

}  // namespace aquapool::client
