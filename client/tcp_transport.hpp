#pragma once
// Transport over TCP to aquapoold (docs/PROTOCOL.md). One I/O thread per transport
// runs its event loop (client/tcp/event_loop.hpp) and wires the parts in client/tcp/:
// the Connection (the socket: resolve, connect, framing, write queue, read loop), the
// ClientHandshake, the RequestTable (replies matched to requests by id, deadlines,
// barrier releases) and the Resync machine (pools by name; attach again, resume and
// retry after a drop).
// It reconnects with bounded backoff after a drop. Callers block on their reply
// with a timeout.

#include <memory>

#include "client/transport.hpp"

namespace aquapool::client {

class TcpTransport final : public Transport {
 public:
  explicit TcpTransport(TransportOptions options);
  ~TcpTransport() override;
  TcpTransport(const TcpTransport&) = delete;
  TcpTransport& operator=(const TcpTransport&) = delete;

  void connect() override;
  void close() override;
  bool connected() const override;
  void set_connection_handler(std::function<void(const ConnectionEvent&)> handler) override;

  protocol::PoolInfo allocate(const protocol::Allocate& request) override;
  protocol::PoolInfo attach(const std::string& pool) override;
  std::vector<protocol::PoolInfo> list_pools() override;
  std::vector<protocol::StatsEntry> stats() override;
  void subscribe(const std::string& pool, SubscriptionHandlers handlers) override;
  void unsubscribe(const std::string& pool) override;
  protocol::WriteAck write(const std::string& pool, std::int64_t present_at_ns,
                           std::vector<protocol::ElementRange> ranges) override;
  ClockSample clock_ping() override;
  std::optional<protocol::BarrierRelease> barrier(const protocol::BarrierArrive& arrive,
                                                  std::chrono::milliseconds timeout) override;

 private:
  class Session;
  std::unique_ptr<Session> session_;
};

}  // namespace aquapool::client
