#include "server/timeout_sweep.hpp"

#include <algorithm>

#include "protocol/steady_clock.hpp"
#include "server/session_manager.hpp"

namespace aquapool::server {

std::chrono::milliseconds sweep_period(const ServerOptions& options) {
  const auto shortest = std::min({options.handshake_timeout, options.idle_timeout, options.write_timeout});
  return std::clamp(shortest / 10, std::chrono::milliseconds{1}, std::chrono::milliseconds{100});
}

TimeoutSweep::TimeoutSweep(boost::asio::io_context& io, SessionManager& sessions, std::chrono::milliseconds period)
    : timer_(io), sessions_(sessions), period_(period) {}

void TimeoutSweep::stop() {
  stopped_ = true;
  timer_.cancel();
}

void TimeoutSweep::schedule() {
  timer_.expires_after(period_);
  timer_.async_wait([this](const boost::system::error_code& ec) {
    if (ec || stopped_) return;
    sessions_.check_timeouts(protocol::steady_now_ns());
    schedule();
  });
}

}  // namespace aquapool::server
