#pragma once
// The opt-in Prometheus endpoint (--metrics-port): GET /metrics answers the server's
// counters in the text exposition format 0.0.4. Bound to 127.0.0.1 only, whatever
// --listen says: metrics are for a local scraper or an SSH tunnel, not the network.
// Each request is bounded (8 KiB, 2 s, 16 at once) and answered on the server's one
// I/O thread; the connection closes after one answer.

#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <cstdint>
#include <string>
#include <vector>

#include "server/metrics.hpp"

namespace aquapool::server {

// The exposition text: # HELP and # TYPE once per metric, then its samples.
std::string prometheus_text(const std::vector<Metrics::Sample>& samples);

class MetricsHttp {
 public:
  // Binds 127.0.0.1:port (0: ephemeral) and starts accepting; throws
  // boost::system::system_error when the port cannot be bound.
  MetricsHttp(boost::asio::io_context& io, std::uint16_t port, const Metrics& metrics);

  std::uint16_t port() const { return port_; }
  void stop();

 private:
  void do_accept();

  boost::asio::ip::tcp::acceptor acceptor_;
  const Metrics& metrics_;
  std::uint16_t port_ = 0;
  std::size_t active_ = 0;
  bool stopped_ = false;
};

}  // namespace aquapool::server
