#pragma once
// The pool-level operations a client needs from the network, independent of how they
// travel. TcpTransport (tcp_transport.hpp) speaks the aquapool wire protocol to
// aquapoold; DdsTransport (dds/dds_transport.hpp) the same over Cyclone DDS. Nothing
// here knows about frames, sockets or request ids.
//
// Pools are named, not numbered: a server assigns ids, and a restarted server may
// assign different ones, so the transport keeps the name → id mapping and redoes it
// after every reconnect.
//
// Threading: every method may be called from any thread except the transport's own
// event thread (the one that runs the handlers); blocking calls wait at most the
// request timeout and then throw protocol::ProtocolError(Timeout), or
// ProtocolError(ConnectionClosed) at once when the connection closes under them
// (docs/CLIENT.md, "Errors"). Handlers run on
// the event thread, one at a time, in the order the server sent the messages; they
// must not block or call back into the transport's blocking methods.

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "client/clock_sync.hpp"
#include "protocol/messages.hpp"

namespace aquapool::client {

struct TransportOptions {
  std::string host = "127.0.0.1";
  std::uint16_t port = 7400;
  std::string client_name = "aquapool-client";
  std::string role = "node";
  std::string token;
  std::chrono::milliseconds request_timeout{2000};
  std::chrono::milliseconds connect_timeout{2000};  // TCP connect plus handshake
  bool reconnect = true;
  std::chrono::milliseconds backoff_initial{100};  // doubles after each failed attempt
  std::chrono::milliseconds backoff_max{2000};
  std::uint32_t max_message_size = protocol::kDefaultMaxMessageSize;
  // The DDS transport (docs/DDS.md): which domain, which Cyclone DDS XML (empty: the
  // one in deploy/), how long allocate and list_pools listen for pools published
  // elsewhere, and the KEEP_LAST depth a late joiner is replayed.
  std::uint32_t dds_domain = 0;
  std::string dds_config;
  std::chrono::milliseconds dds_discovery_wait{300};
  std::uint32_t dds_history_depth = 4;
};

enum class ConnectionState { Connecting, Connected, Disconnected, Closed };

struct ConnectionEvent {
  ConnectionState state = ConnectionState::Connecting;
  std::string detail;        // why it dropped, which server it reached
  bool reconnected = false;  // Connected again after a drop (pools re-attached, resubscribed)
};

// A subscription's two inbound streams. on_snapshot runs once when the subscription
// starts (before subscribe() returns); on_update runs for every update pushed after
// it. After a reconnect the subscription resumes from the version it holds, before
// any update of the new connection: the changes since come as one on_update (its
// `commits` counts the commits it covers), or, where the server no longer has them
// (another server run, history too short), the whole pool comes as
// on_snapshot(after_reconnect = true). The DDS transport raises on_snapshot(true)
// after each re-read (docs/DDS.md).
struct SubscriptionHandlers {
  std::function<void(const protocol::Snapshot&, bool after_reconnect)> on_snapshot;
  std::function<void(const protocol::Update&)> on_update;
};

class Transport {
 public:
  virtual ~Transport() = default;

  // Connects and authenticates once; throws ProtocolError (auth_failed, timeout,
  // host_not_found, unreachable, connection_closed, ...) when that first attempt fails. Later drops are retried in the background when
  // reconnect is on.
  virtual void connect() = 0;
  // Says goodbye and stops; later calls throw ProtocolError(ShuttingDown).
  virtual void close() = 0;
  virtual bool connected() const = 0;
  virtual void set_connection_handler(std::function<void(const ConnectionEvent&)> handler) = 0;

  virtual protocol::PoolInfo allocate(const protocol::Allocate& request) = 0;
  virtual protocol::PoolInfo attach(const std::string& pool) = 0;
  virtual std::vector<protocol::PoolInfo> list_pools() = 0;
  // The server's counters and gauges (docs/SERVER.md, "Metrics").
  virtual std::vector<protocol::StatsEntry> stats() = 0;

  // Returns once handlers.on_snapshot has run for the initial snapshot.
  virtual void subscribe(const std::string& pool, SubscriptionHandlers handlers) = 0;
  virtual void unsubscribe(const std::string& pool) = 0;

  // One atomic commit; returns the server's acknowledgement.
  virtual protocol::WriteAck write(const std::string& pool, std::int64_t present_at_ns,
                                   std::vector<protocol::ElementRange> ranges) = 0;

  // One clock exchange, t4 taken when the reply arrived.
  virtual ClockSample clock_ping() = 0;

  // Reports arrival at a swap barrier and waits for the release; nullopt when the
  // release did not come within `timeout`.
  virtual std::optional<protocol::BarrierRelease> barrier(const protocol::BarrierArrive& arrive,
                                                          std::chrono::milliseconds timeout) = 0;
};

// "tcp" → TcpTransport, "dds" → DdsTransport (where built with Cyclone DDS). Throws
// std::invalid_argument for an unknown name.
std::unique_ptr<Transport> make_transport(const std::string& name, const TransportOptions& options);

}  // namespace aquapool::client
