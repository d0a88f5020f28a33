#include "server/listener.hpp"

#include <boost/asio/write.hpp>
#include <memory>
#include <spdlog/spdlog.h>

#include "protocol/codec.hpp"
#include "protocol/steady_clock.hpp"
#include "server/metrics.hpp"
#include "server/session.hpp"
#include "server/session_manager.hpp"

namespace aquapool::server {

namespace asio = boost::asio;
using asio::ip::tcp;

Listener::Listener(asio::io_context& io, const tcp::endpoint& endpoint, ServerContext& context)
    : io_(io), acceptor_(io, endpoint, /*reuse_address=*/true), retry_timer_(io), context_(context) {
  port_ = acceptor_.local_endpoint().port();
}

void Listener::stop() {
  stopped_ = true;
  boost::system::error_code ec;
  acceptor_.close(ec);
  retry_timer_.cancel();
}

void Listener::do_accept() {
  acceptor_.async_accept([this](const boost::system::error_code& ec, tcp::socket socket) {
    on_accept(ec, std::move(socket));
  });
}

void Listener::on_accept(const boost::system::error_code& ec, tcp::socket socket) {
  if (stopped_ || ec == asio::error::operation_aborted) return;
  if (ec) {
    // Typically out of file descriptors: wait a little instead of spinning.
    spdlog::warn("accept failed: {}; retrying in 100 ms", ec.message());
    retry_timer_.expires_after(std::chrono::milliseconds(100));
    retry_timer_.async_wait([this](const boost::system::error_code& wait_ec) {
      if (!wait_ec && !stopped_) do_accept();
    });
    return;
  }
  ++context_.metrics.connections_accepted;
  if (context_.sessions.size() >= context_.options.max_connections) {
    refuse(std::move(socket));
  } else {
    boost::system::error_code option_ec;
    socket.set_option(tcp::no_delay(true), option_ec);
    context_.sessions.start(std::make_shared<Session>(std::move(socket), context_, context_.sessions.next_id()));
  }
  do_accept();
}

void Listener::refuse(tcp::socket socket) {
  ++context_.metrics.connections_refused;
  context_.metrics.count_error(protocol::ErrorCode::LimitExceeded);
  context_.metrics.count_breach("max_connections");
  const std::string message = "the server already has " + std::to_string(context_.options.max_connections) +
                              " connections, the limit of --max-connections";
  if (const auto line = refusal_log_.refused(protocol::steady_now_ns(), message)) spdlog::warn("{}", *line);
  auto shared_socket = std::make_shared<tcp::socket>(std::move(socket));
  auto frame = std::make_shared<const protocol::Bytes>(
      protocol::encode(protocol::Envelope{0, protocol::ErrorMessage{protocol::ErrorCode::LimitExceeded, message}}));
  // The frame is tiny and fits an empty socket buffer, so this completes at once.
  asio::async_write(*shared_socket, asio::buffer(*frame),
                    [shared_socket, frame](const boost::system::error_code&, std::size_t) {
                      boost::system::error_code ec;
                      shared_socket->shutdown(tcp::socket::shutdown_send, ec);
                      shared_socket->close(ec);
                    });
}

}  // namespace aquapool::server
