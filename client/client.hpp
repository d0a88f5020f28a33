#pragma once
// The client library's facade: connect to a pool server, allocate or attach pools,
// keep replicas of subscribed pools, write atomic batches, share the server's clock
// and meet at swap barriers. How the messages travel is the Transport's business
// (TCP today); nothing here depends on it.
//
// Threading: every method is safe to call from any thread except from inside an
// update callback or connection handler (those run on the transport's event thread;
// a blocking call there throws std::logic_error). Blocking calls wait at most the
// request timeout and throw protocol::ProtocolError carrying the server's error code
// and message, Timeout when no reply came, or ConnectionClosed when the connection
// closed before the reply. The render thread reads a replica
// through a ReplicaReader without locks (see client/replica.hpp).
//
// Reconnect: after a drop the transport reconnects with backoff (100 ms doubling to
// 2 s), re-attaches every pool by name and resumes every subscription from the
// version its replica holds: the replica gets the changes since as one update, or a
// fresh snapshot where the server no longer has them. Versions never go backwards
// against the same server; a server that lost
// its state (restarted without journal) may restart at a lower version: the replica
// then takes that snapshot anyway and the epoch change is logged. A write issued
// while disconnected waits for the connection at most the request timeout, then
// fails; nothing is queued behind the caller's back.

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <span>
#include <string>
#include <thread>
#include <vector>

#include "client/clock_sync.hpp"
#include "client/replica.hpp"
#include "client/transport.hpp"

namespace aquapool::client {

// Where and as whom to connect (the transport's options), plus what the Client adds
// on top: which transport, clock sync and a connection handler.
struct ClientOptions : TransportOptions {
  std::string transport = "tcp";
  // Clock sync: a burst of pings when (re)connected, then one per interval; the
  // offset comes from the fastest of the last `clock_window` exchanges.
  bool clock_sync = true;
  std::size_t clock_burst = 8;
  std::chrono::milliseconds clock_interval{1000};
  std::size_t clock_window = 16;
  // Auto: a server on this host's clock is taken at offset 0 (clock_sync.hpp).
  ClockMode clock_mode = ClockMode::Auto;
  // Runs on the event thread on every connection change; must not block.
  std::function<void(const ConnectionEvent&)> on_connection;
};

// Names a pool. Handles hold the name, not the server's id, so they stay valid across
// reconnects and server restarts.
class PoolHandle {
 public:
  const std::string& name() const { return info_.name; }
  protocol::PoolKind kind() const { return info_.kind; }
  std::uint32_t element_size() const { return info_.element_size; }
  std::uint32_t element_count() const { return info_.element_count; }
  // The pool as it was when attached (its version then, not now).
  const protocol::PoolInfo& info_at_attach() const { return info_; }

 private:
  friend class Client;
  explicit PoolHandle(protocol::PoolInfo info) : info_(std::move(info)) {}
  protocol::PoolInfo info_;
};

// Called on the event thread after each change to a replica: `state` is the pool
// right after it (valid during the call only), `update` what changed. A snapshot (on
// subscribe, and after a reconnect the server had no history for) arrives as an
// update with commits == 0 covering every element; the changes a resume brings after
// a reconnect arrive as one update whose commits counts the commits they cover.
using UpdateCallback = std::function<void(const pools::Pool& state, const protocol::Update& update)>;

class Client {
 public:
  // Connects and authenticates; throws ProtocolError (auth_failed, timeout, ...).
  explicit Client(ClientOptions options);
  // The same over a given transport (another kind, or a test double).
  Client(ClientOptions options, std::unique_ptr<Transport> transport);
  ~Client();
  Client(const Client&) = delete;
  Client& operator=(const Client&) = delete;

  // element_size 0: the kind's size. Allocating an existing pool of the same shape
  // attaches to it.
  PoolHandle allocate(const std::string& name, protocol::PoolKind kind, std::uint32_t count,
                      std::uint32_t element_size = 0);
  PoolHandle attach(const std::string& name);
  std::vector<protocol::PoolInfo> list_pools();
  // The server's counters and gauges by name (aquapool-ctl stats).
  std::vector<protocol::StatsEntry> stats();

  // Applies the snapshot to the local replica before returning; then every update
  // is applied and passed to `callback`.
  void subscribe(const PoolHandle& pool, UpdateCallback callback = {});
  void unsubscribe(const PoolHandle& pool);
  // The render thread's lock-free view of a subscribed pool (one reader per pool).
  ReplicaReader reader(const PoolHandle& pool);

  // One atomic commit; blocks until the server acknowledged it.
  protocol::WriteAck write(const PoolHandle& pool, std::vector<protocol::ElementRange> ranges,
                           std::int64_t present_at_ns = 0);
  protocol::WriteAck write_element(const PoolHandle& pool, std::uint32_t index, std::span<const std::byte> bytes,
                                   std::int64_t present_at_ns = 0);

  // Arrives at swap barrier `group` for `frame` having drawn `version`; returns the
  // release (the version all members hold, the common present time) once the server
  // released the frame, nullopt when none came within `timeout`.
  std::optional<protocol::BarrierRelease> barrier(const std::string& group, std::uint64_t frame, std::uint64_t version, std::uint32_t expected,
               std::chrono::milliseconds timeout);

  // The server's steady clock as estimated here (local clock + offset), in ns.
  std::int64_t server_now_ns() const;
  ClockEstimate clock_estimate() const;

  bool connected() const { return transport_->connected(); }

 private:
  ClientOptions options_;
  std::unique_ptr<Transport> transport_;

  std::mutex replicas_mutex_;
  std::map<std::string, std::shared_ptr<Replica>> replicas_;

  mutable std::mutex clock_mutex_;
  std::condition_variable clock_cv_;
  ClockSync clock_;
  bool clock_burst_due_ = false;
  bool stopping_ = false;
  std::thread clock_thread_;

  void on_connection(const ConnectionEvent& event);
  void ping(std::size_t count);
  void clock_loop();
  std::shared_ptr<Replica> replica_of(const std::string& pool);
};

}  // namespace aquapool::client
