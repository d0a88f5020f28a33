#pragma once
// Accepts connections and hands each to a new Session, or refuses it with
// Error{limit_exceeded} when --max-connections sessions are live.

#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/steady_timer.hpp>
#include <cstdint>

#include "server/refusal_log.hpp"
#include "server/server_context.hpp"

namespace aquapool::server {

class Listener {
 public:
  // Binds and listens at once; throws boost::system::system_error if it cannot.
  Listener(boost::asio::io_context& io, const boost::asio::ip::tcp::endpoint& endpoint, ServerContext& context);

  std::uint16_t port() const { return port_; }
  void start() { do_accept(); }
  void stop();

 private:
  void do_accept();
  void on_accept(const boost::system::error_code& ec, boost::asio::ip::tcp::socket socket);
  void refuse(boost::asio::ip::tcp::socket socket);

  boost::asio::io_context& io_;
  boost::asio::ip::tcp::acceptor acceptor_;
  boost::asio::steady_timer retry_timer_;
  ServerContext& context_;
  std::uint16_t port_ = 0;
  bool stopped_ = false;
  RefusalLog refusal_log_;
};

}  // namespace aquapool::server
