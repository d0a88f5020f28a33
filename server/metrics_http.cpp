#include "server/metrics_http.hpp"

#include <boost/asio/read_until.hpp>
#include <boost/asio/steady_timer.hpp>
#include <boost/asio/streambuf.hpp>
#include <boost/asio/write.hpp>
#include <istream>
#include <memory>
#include <fmt/format.h>
#include <spdlog/spdlog.h>

namespace aquapool::server {

namespace asio = boost::asio;
using asio::ip::tcp;

namespace {

constexpr std::size_t kMaxRequestBytes = 8 * 1024;
constexpr std::chrono::seconds kRequestTimeout{2};
constexpr std::size_t kMaxActive = 16;

std::string base_name(const std::string& name) { return name.substr(0, name.find('{')); }

std::string response(const std::string& status, const std::string& content_type, const std::string& body) {
  return "HTTP/1.0 " + status + "\r\nContent-Type: " + content_type + "\r\nContent-Length: " +
         std::to_string(body.size()) + "\r\nConnection: close\r\n\r\n" + body;
}

// One scrape: read the request head, answer, close. Holds itself alive through its handlers.
struct Exchange : std::enable_shared_from_this<Exchange> {
  Exchange(tcp::socket s, const Metrics& m, std::size_t& a)
      : socket(std::move(s)), metrics(m), active(a), request(kMaxRequestBytes), timer(socket.get_executor()) {
    ++active;
  }
  ~Exchange() { --active; }

  void start() {
    timer.expires_after(kRequestTimeout);
    timer.async_wait([self = shared_from_this()](const boost::system::error_code& ec) {
      if (ec) return;
      boost::system::error_code ignored;
      self->socket.close(ignored);
    });
    asio::async_read_until(socket, request, "\r\n\r\n",
                           [self = shared_from_this()](const boost::system::error_code& ec, std::size_t) {
                             self->on_request(ec);
                           });
  }

  void on_request(const boost::system::error_code& ec) {
    if (ec == asio::error::operation_aborted) return;
    std::string line;
    if (!ec) {
      std::istream in(&request);
      std::getline(in, line);
    }
    if (ec) {
      answer = response("400 Bad Request", "text/plain", "the request head is over 8 KiB or incomplete\n");
    } else if (line.rfind("GET /metrics ", 0) == 0) {
      answer = response("200 OK", "text/plain; version=0.0.4", prometheus_text(metrics.samples()));
    } else {
      answer = response("404 Not Found", "text/plain", "only GET /metrics is served here\n");
    }
    asio::async_write(socket, asio::buffer(answer), [self = shared_from_this()](const boost::system::error_code&, std::size_t) {
      boost::system::error_code ignored;
      self->socket.shutdown(tcp::socket::shutdown_send, ignored);
      self->socket.close(ignored);
      self->timer.cancel();
    });
  }

  tcp::socket socket;
  const Metrics& metrics;
  std::size_t& active;
  asio::streambuf request;
  asio::steady_timer timer;
  std::string answer;
};

}  // namespace

std::string prometheus_text(const std::vector<Metrics::Sample>& samples) {
  std::string text;
  std::string previous;
  for (const auto& sample : samples) {
    const auto base = base_name(sample.name);
    if (base != previous) {
      text += "# HELP " + base + " " + sample.help + "\n# TYPE " + base + (sample.counter ? " counter\n" : " gauge\n");
      previous = base;
    }
    text += fmt::format("{} {}\n", sample.name, sample.value);
  }
  return text;
}

MetricsHttp::MetricsHttp(asio::io_context& io, std::uint16_t port, const Metrics& metrics)
    : acceptor_(io, tcp::endpoint(asio::ip::address_v4::loopback(), port), /*reuse_address=*/true), metrics_(metrics) {
  port_ = acceptor_.local_endpoint().port();
  spdlog::info("metrics on http://127.0.0.1:{}/metrics", port_);
  do_accept();
}

void MetricsHttp::stop() {
  stopped_ = true;
  boost::system::error_code ec;
  acceptor_.close(ec);
}

void MetricsHttp::do_accept() {
  acceptor_.async_accept([this](const boost::system::error_code& ec, tcp::socket socket) {
    if (stopped_ || ec == asio::error::operation_aborted) return;
    if (!ec) {
      if (active_ < kMaxActive) {
        std::make_shared<Exchange>(std::move(socket), metrics_, active_)->start();
      } else {
        boost::system::error_code ignored;
        socket.close(ignored);
      }
    }
    do_accept();
  });
}

}  // namespace aquapool::server
