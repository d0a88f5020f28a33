// The TCP transport's errors when the other end goes away, against a stand-in server
// on 127.0.0.1 that closes the connection at the moment a test chooses, and against
// addresses nobody answers at. Each failure has the code that says what happened,
// never Timeout unless something took too long. Timeouts are hang guards only.

#include "client/tcp_transport.hpp"

#include <gtest/gtest.h>

#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/read.hpp>
#include <boost/asio/write.hpp>
#include <functional>
#include <thread>

#include "protocol/auth_proof.hpp"
#include "protocol/byte_io.hpp"
#include "protocol/codec.hpp"

namespace aquapool::client {
namespace {

namespace asio = boost::asio;
using namespace std::chrono_literals;
using asio::ip::tcp;
using protocol::ErrorCode;
using protocol::ProtocolError;

// A stand-in for aquapoold that accepts one connection and runs a script on it, on
// its own thread.
class FakeServer {
 public:
  explicit FakeServer(std::function<void(tcp::socket&)> script)
      : acceptor_(io_, {asio::ip::make_address("127.0.0.1"), 0}), thread_([this, script = std::move(script)] {
          try {
            tcp::socket socket(io_);
            acceptor_.accept(socket);
            script(socket);
          } catch (const std::exception& e) {
            ADD_FAILURE() << "the stand-in server: " << e.what();
          }
        }) {}
  ~FakeServer() { thread_.join(); }
  FakeServer(const FakeServer&) = delete;
  FakeServer& operator=(const FakeServer&) = delete;

  std::uint16_t port() const { return acceptor_.local_endpoint().port(); }

 private:
  asio::io_context io_;
  tcp::acceptor acceptor_;
  std::thread thread_;  // last: starts once the acceptor listens
};

void send(tcp::socket& socket, std::uint32_t request_id, protocol::Message message) {
  asio::write(socket, asio::buffer(protocol::encode({request_id, std::move(message)})));
}

protocol::Envelope receive(tcp::socket& socket) {
  protocol::Bytes frame(protocol::kHeaderSize);
  asio::read(socket, asio::buffer(frame));
  protocol::ByteReader header(frame);
  header.fixed<12>("magic, version, type and request id");
  frame.resize(protocol::kHeaderSize + header.integer<std::uint32_t>("payload_length"));
  asio::read(socket, asio::buffer(frame.data() + protocol::kHeaderSize, frame.size() - protocol::kHeaderSize));
  return protocol::decode_exact(frame).envelope;
}

// The server's side of the handshake for a client with the empty token.
void welcome(tcp::socket& socket) {
  const protocol::Nonce server_nonce{4, 5, 6};
  send(socket, 0, protocol::Challenge{server_nonce, "fake"});
  const auto hello = receive(socket);
  const auto& handshake = std::get<protocol::Handshake>(hello.message);
  send(socket, hello.request_id,
       protocol::Welcome{1, protocol::server_proof("", handshake.client_nonce, server_nonce)});
}

TransportOptions options_for(std::uint16_t port) {
  TransportOptions options;
  options.host = "127.0.0.1";
  options.port = port;
  options.client_name = "tcp-errors";
  options.reconnect = false;
  options.request_timeout = 30s;  // hang guards: every failure here is expected long before
  options.connect_timeout = 30s;
  return options;
}

// What `call` threw; a test that expects a failure and gets none fails here.
ProtocolError error_of(const std::function<void()>& call) {
  try {
    call();
  } catch (const ProtocolError& e) {
    return e;
  }
  ADD_FAILURE() << "nothing was thrown";
  return ProtocolError(ErrorCode::Internal, "(nothing thrown)");
}

bool mentions(const ProtocolError& error, const std::string& text) {
  return std::string(error.what()).find(text) != std::string::npos;
}

TEST(TcpTransportIntegrationTest, ARequestPendingWhenTheServerClosesFailsWithConnectionClosed) {
  FakeServer server([](tcp::socket& socket) {
    welcome(socket);
    receive(socket);  // the request, never answered
    socket.close();
  });
  TcpTransport transport(options_for(server.port()));
  transport.connect();

  const auto pending = error_of([&] { transport.list_pools(); });
  EXPECT_EQ(pending.code(), ErrorCode::ConnectionClosed) << pending.what();
  EXPECT_TRUE(mentions(pending, "the server closed the connection")) << pending.what();

  // With reconnect off the transport stays down, and says so rather than waiting.
  const auto after = error_of([&] { transport.list_pools(); });
  EXPECT_EQ(after.code(), ErrorCode::ConnectionClosed) << after.what();
  EXPECT_TRUE(mentions(after, "disconnected from 127.0.0.1:" + std::to_string(server.port()))) << after.what();
}

TEST(TcpTransportIntegrationTest, AServerThatClosesDuringTheHandshakeFailsTheConnectWithConnectionClosed) {
  FakeServer server([](tcp::socket& socket) { socket.close(); });
  TcpTransport transport(options_for(server.port()));
  const auto failed = error_of([&] { transport.connect(); });
  EXPECT_EQ(failed.code(), ErrorCode::ConnectionClosed) << failed.what();
}

TEST(TcpTransportIntegrationTest, AHostNameThatDoesNotResolveFailsWithHostNotFoundNamingTheHost) {
  // RFC 6761: .invalid never resolves.
  auto options = options_for(7400);
  options.host = "nonexistent.invalid";
  TcpTransport transport(options);
  const auto failed = error_of([&] { transport.connect(); });
  EXPECT_EQ(failed.code(), ErrorCode::HostNotFound) << failed.what();
  EXPECT_TRUE(mentions(failed, "'nonexistent.invalid'")) << failed.what();
}

TEST(TcpTransportIntegrationTest, APortNobodyListensOnFailsWithUnreachable) {
  std::uint16_t port = 0;
  {
    asio::io_context io;
    const tcp::acceptor probe(io, {asio::ip::make_address("127.0.0.1"), 0});
    port = probe.local_endpoint().port();
  }  // closed again: connecting there is refused
  TcpTransport transport(options_for(port));
  const auto failed = error_of([&] { transport.connect(); });
  EXPECT_EQ(failed.code(), ErrorCode::Unreachable) << failed.what();
  EXPECT_TRUE(mentions(failed, "127.0.0.1:" + std::to_string(port))) << failed.what();
}

}  // namespace
}  // namespace aquapool::client
