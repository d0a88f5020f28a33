#pragma once
// Tells systemd how a daemon (aquapoold, aquapool-agent) is (a Type=notify unit,
// deploy/systemd/): READY=1 once it listens, WATCHDOG=1 every half watchdog period from the I/O thread — so an I/O thread
// that hangs stops the pings and systemd restarts the daemon — and STOPPING=1 when it
// shuts down. Outside systemd ($NOTIFY_SOCKET unset) every call does nothing.

#include <chrono>
#include <string>

#include <boost/asio/io_context.hpp>
#include <boost/asio/steady_timer.hpp>

namespace aquapool::server {

class ServiceNotifier {
 public:
  explicit ServiceNotifier(boost::asio::io_context& io);

  // READY=1 with a status line, and the watchdog's pings from now on if the unit has
  // one (WatchdogSec=, passed as $WATCHDOG_USEC).
  void ready(const std::string& status);
  void stopping();

 private:
  void ping();

  boost::asio::steady_timer timer_;
  std::chrono::microseconds watchdog_{0};  // 0: no watchdog
  bool stopped_ = false;
};

}  // namespace aquapool::server
