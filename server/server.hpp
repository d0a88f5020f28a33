#pragma once
// aquapoold as an object: binds on construction, serves on the caller's io_context,
// stops on stop(). It runs on ONE I/O thread (the caller runs io_context::run() on a
// single thread): pools, sessions and barriers are then only ever touched by that
// thread and need no locks.

#include <boost/asio/io_context.hpp>
#include <cstdint>
#include <memory>

#include "protocol/access_rights.hpp"
#include "server/authenticator.hpp"
#include "server/barrier_service.hpp"
#include "server/journal.hpp"
#include "server/listener.hpp"
#include "server/metrics.hpp"
#include "server/pool_registry.hpp"
#include "server/send_batch.hpp"
#include "server/server_config.hpp"
#include "server/server_context.hpp"
#include "server/session_manager.hpp"
#include "server/timeout_sweep.hpp"

namespace aquapool::server {

class Server {
 public:
  // Restores the journal (with --journal-dir), declares the config's pools and binds.
  // Throws std::runtime_error when asked to listen beyond loopback without a token or
  // when the journal or snapshot is corrupt, boost::system::system_error when the
  // address cannot be bound.
  Server(boost::asio::io_context& io, ServerOptions options, const ServerConfig& config);

  std::uint16_t port() const { return listener_.port(); }
  const Metrics& metrics() const { return metrics_; }

  // Stops accepting and closes every session; io_context::run() then returns.
  void stop();

 private:
  ServerOptions options_;
  Metrics metrics_;
  Authenticator authenticator_;
  protocol::AccessRights rights_;
  PoolRegistry pools_;
  SessionManager sessions_;
  BarrierService barriers_;
  SendBatch fanout_sends_;
  ServerContext context_;
  Listener listener_;
  TimeoutSweep sweep_;
  std::unique_ptr<Journal> journal_;
};

}  // namespace aquapool::server
