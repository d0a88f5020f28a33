#pragma once
// A daemon's opt-in Prometheus endpoint (aquapoold and aquapool-agent, --metrics-port),
// through prometheus-cpp's exposer: GET /metrics answers the daemon's figures in the
// text exposition format. Bound to 127.0.0.1 only, whatever --listen says: metrics
// are for a local scraper or an SSH tunnel, not the network.
//
// The figures belong to the daemon's one I/O thread (plain integers, no locks). A
// scrape runs on the exposer's own thread, so it asks the I/O thread for them — a
// posted handler, waited for at most a second — instead of reading them under its
// feet; a daemon too busy to answer in time is scraped as empty.

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <boost/asio/io_context.hpp>

#include "server/metrics.hpp"

namespace prometheus {
class Exposer;
struct MetricFamily;
}  // namespace prometheus

namespace aquapool::server {

// Samples as Prometheus families: one a base name (the part before '{'), its labels
// parsed from `name{key="value",...}`, counter or gauge as the sample says. Throws
// std::invalid_argument naming a sample whose labels are malformed.
std::vector<prometheus::MetricFamily> metric_families(const std::vector<Metrics::Sample>& samples);

class MetricsExporter {
 public:
  // Runs on the I/O thread at each scrape.
  using Collect = std::function<std::vector<Metrics::Sample>()>;

  // Listens on 127.0.0.1:port (0: ephemeral); throws std::runtime_error naming the
  // port when it cannot.
  MetricsExporter(boost::asio::io_context& io, std::uint16_t port, Collect collect);
  ~MetricsExporter();
  MetricsExporter(const MetricsExporter&) = delete;
  MetricsExporter& operator=(const MetricsExporter&) = delete;

  std::uint16_t port() const { return port_; }

 private:
  struct State;
  class Families;

  std::shared_ptr<State> state_;
  std::shared_ptr<Families> families_;
  std::unique_ptr<prometheus::Exposer> exposer_;
  std::uint16_t port_ = 0;
};

}  // namespace aquapool::server
