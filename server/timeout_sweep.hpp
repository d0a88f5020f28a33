#pragma once
// One periodic timer that checks every session's deadlines (handshake, idle input,
// a write in flight, linger), as Redis's serverCron checks client timeouts, instead
// of a timer armed and disarmed per read and per write. A deadline is acted on at
// most one period late; the period is a tenth of the shortest timeout configured.

#include <boost/asio/io_context.hpp>
#include <boost/asio/steady_timer.hpp>
#include <chrono>

#include "server/server_context.hpp"

namespace aquapool::server {

class SessionManager;

// A tenth of the shortest of the handshake, idle and write timeouts, between 1 ms
// and 100 ms.
std::chrono::milliseconds sweep_period(const ServerOptions& options);

class TimeoutSweep {
 public:
  TimeoutSweep(boost::asio::io_context& io, SessionManager& sessions, std::chrono::milliseconds period);

  void start() { schedule(); }
  void stop();

 private:
  void schedule();

  boost::asio::steady_timer timer_;
  SessionManager& sessions_;
  const std::chrono::milliseconds period_;
  bool stopped_ = false;
};

}  // namespace aquapool::server
