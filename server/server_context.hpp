#pragma once
// What every session shares: the options, the token, the rights, the pools, the
// barriers, the other sessions and the counters. All of it lives in Server and is
// touched from the one I/O thread only.

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

#include "protocol/messages.hpp"

namespace aquapool::protocol {
class AccessRights;
}

namespace aquapool::server {

class Authenticator;
class PoolRegistry;
class BarrierService;
class SessionManager;
class SendBatch;
struct Metrics;

// When the journal is fsynced, as Redis's appendfsync: every commit before its ack,
// every fsync_interval on a timer, or never (the kernel writes back when it likes).
// Every policy survives a crash of aquapoold; only `always` survives a power loss.
enum class FsyncPolicy { Always, EverySecond, Never };

// The policy's name on aquapoold's command line (--fsync).
constexpr const char* fsync_policy_name(FsyncPolicy policy) {
  switch (policy) {
    case FsyncPolicy::Always: return "always";
    case FsyncPolicy::EverySecond: return "everysec";
    case FsyncPolicy::Never: return "never";
  }
  return "?";
}

struct ServerOptions {
  std::string listen_address = "127.0.0.1";
  std::uint16_t port = 7400;  // 0: an ephemeral port, see Server::port()
  std::string token;          // empty: the empty HMAC key, loopback only
  std::string server_name = "aquapoold";
  std::uint32_t max_message_size = protocol::kDefaultMaxMessageSize;
  std::chrono::milliseconds handshake_timeout{5000};
  std::chrono::milliseconds write_timeout{10000};
  std::chrono::milliseconds idle_timeout{30000};
  std::chrono::milliseconds barrier_timeout{1000};
  std::chrono::milliseconds barrier_present_lead{5};  // release time → present_at: time for a release to reach every member
  std::size_t max_connections = 256;
  std::size_t max_pools_per_client = 64;  // pools one client name may allocate
  std::string journal_dir;                // empty: no persistence
  FsyncPolicy fsync = FsyncPolicy::EverySecond;
  std::chrono::milliseconds fsync_interval{1000};
  std::uint64_t journal_compact_bytes = 64u << 20;  // compact into a snapshot beyond this
};

struct ServerContext {
  const ServerOptions& options;
  const Authenticator& authenticator;
  const protocol::AccessRights& rights;
  PoolRegistry& pools;
  BarrierService& barriers;
  SessionManager& sessions;
  Metrics& metrics;
  SendBatch& fanout_sends;  // the sends of one commit's fan-out, made together
};

}  // namespace aquapool::server
