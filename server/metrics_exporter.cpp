#include "server/metrics_exporter.hpp"

#include <algorithm>
#include <chrono>
#include <future>
#include <stdexcept>

#include <boost/asio/post.hpp>
#include <prometheus/collectable.h>
#include <prometheus/exposer.h>
#include <prometheus/metric_family.h>

namespace aquapool::server {

namespace {

// `name{a="x",b="y"}` → its labels; throws naming the sample otherwise.
std::vector<prometheus::ClientMetric::Label> labels_of(const std::string& name) {
  std::vector<prometheus::ClientMetric::Label> labels;
  const auto open = name.find('{');
  if (open == std::string::npos) return labels;
  if (name.back() != '}') throw std::invalid_argument("metric " + name + ": labels do not end with '}'");
  const std::string body = name.substr(open + 1, name.size() - open - 2);
  for (std::size_t at = 0; at < body.size();) {
    const auto equals = body.find("=\"", at);
    const auto close = equals == std::string::npos ? std::string::npos : body.find('"', equals + 2);
    if (close == std::string::npos || equals == at) {
      throw std::invalid_argument("metric " + name + ": a label is not key=\"value\"");
    }
    labels.push_back({body.substr(at, equals - at), body.substr(equals + 2, close - equals - 2)});
    at = close + 1;
    if (at < body.size() && body[at] == ',') ++at;
  }
  return labels;
}

}  // namespace

std::vector<prometheus::MetricFamily> metric_families(const std::vector<Metrics::Sample>& samples) {
  std::vector<prometheus::MetricFamily> families;
  for (const auto& sample : samples) {
    const std::string base = sample.name.substr(0, sample.name.find('{'));
    auto family = std::find_if(families.begin(), families.end(), [&](const auto& f) { return f.name == base; });
    if (family == families.end()) {
      families.push_back({base, sample.help, sample.counter ? prometheus::MetricType::Counter : prometheus::MetricType::Gauge, {}});
      family = std::prev(families.end());
    }
    prometheus::ClientMetric metric;
    metric.label = labels_of(sample.name);
    if (sample.counter) metric.counter.value = sample.value;
    else metric.gauge.value = sample.value;
    family->metric.push_back(std::move(metric));
  }
  return families;
}

// What a handler on the I/O thread reaches: the collect function, while the exporter
// lives.
struct MetricsExporter::State {
  boost::asio::io_context& io;
  Collect collect;
};

class MetricsExporter::Families : public prometheus::Collectable {
 public:
  explicit Families(std::weak_ptr<State> state) : state_(std::move(state)) {}

  std::vector<prometheus::MetricFamily> Collect() const override {
    const auto state = state_.lock();
    if (!state) return {};
    auto promise = std::make_shared<std::promise<std::vector<Metrics::Sample>>>();
    auto answer = promise->get_future();
    boost::asio::post(state->io, [weak = state_, promise] {
      const auto alive = weak.lock();
      promise->set_value(alive ? alive->collect() : std::vector<Metrics::Sample>{});
    });
    if (answer.wait_for(std::chrono::seconds(1)) != std::future_status::ready) return {};
    return metric_families(answer.get());
  }

 private:
  std::weak_ptr<State> state_;
};

MetricsExporter::MetricsExporter(boost::asio::io_context& io, std::uint16_t port, Collect collect)
    : state_(std::make_shared<State>(State{io, std::move(collect)})), families_(std::make_shared<Families>(state_)) {
  try {
    // One thread: a scrape is small, and one at a time keeps the I/O thread's share low.
    exposer_ = std::make_unique<prometheus::Exposer>("127.0.0.1:" + std::to_string(port), 1);
  } catch (const std::exception& e) {
    throw std::runtime_error("metrics: cannot listen on 127.0.0.1:" + std::to_string(port) + ": " + e.what());
  }
  exposer_->RegisterCollectable(families_);
  const auto ports = exposer_->GetListeningPorts();
  if (ports.empty()) throw std::runtime_error("metrics: listening on no port");
  port_ = static_cast<std::uint16_t>(ports.front());
}

MetricsExporter::~MetricsExporter() {
  // A scrape in flight may wait on a handler of the I/O thread, which is this one and
  // cannot run it now: that scrape waits its second out and answers empty. Dropping
  // the state first keeps the handler, should it run later, off the daemon's figures.
  state_.reset();
  exposer_.reset();
}

}  // namespace aquapool::server
