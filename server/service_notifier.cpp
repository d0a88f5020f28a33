#include "server/service_notifier.hpp"

#include <systemd/sd-daemon.h>

#include <cstdint>

#include <spdlog/spdlog.h>

namespace aquapool::server {

ServiceNotifier::ServiceNotifier(boost::asio::io_context& io) : timer_(io) {
  std::uint64_t usec = 0;
  if (sd_watchdog_enabled(0, &usec) > 0) watchdog_ = std::chrono::microseconds(usec);
}

void ServiceNotifier::ready(const std::string& status) {
  sd_notifyf(0, "READY=1\nSTATUS=%s", status.c_str());
  if (watchdog_.count() > 0) {
    spdlog::info("systemd watchdog: every {} ms", watchdog_.count() / 2000);
    ping();
  }
}

void ServiceNotifier::stopping() {
  stopped_ = true;
  timer_.cancel();
  sd_notify(0, "STOPPING=1");
}

void ServiceNotifier::ping() {
  sd_notify(0, "WATCHDOG=1");
  timer_.expires_after(watchdog_ / 2);
  timer_.async_wait([this](const boost::system::error_code& ec) {
    if (!ec && !stopped_) ping();
  });
}

}  // namespace aquapool::server
