// The TCP transport's errors when the other end goes away, against a stand-in server
// on 127.0.0.1 that closes the connection at the moment a test chooses, and against
// addresses nobody answers at. Each failure has the code that says what happened,
// never Timeout unless something took too long. Timeouts are hang guards only.

#include "client/tcp_transport.hpp"

#include <gtest/gtest.h>

#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/read.hpp>
#include <boost/asio/write.hpp>
#include <array>
#include <atomic>
#include <functional>
#include <future>
#include <mutex>
#include <optional>
#include <thread>

#include "protocol/auth_proof.hpp"
#include "protocol/byte_io.hpp"
#include "protocol/codec.hpp"
#include "client/tcp/request_table.hpp"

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
  // `receive_buffer` (bytes, 0 for the system's default) is set on the listening
  // socket, so the accepted one has it from the start: a small one makes the client's
  // big frames go out in parts.
  explicit FakeServer(std::function<void(tcp::socket&)> script, int receive_buffer = 0)
      : acceptor_(listening(io_, receive_buffer)), thread_([this, script = std::move(script)] {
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
  static tcp::acceptor listening(asio::io_context& io, int receive_buffer) {
    tcp::acceptor acceptor(io);
    const tcp::endpoint endpoint{asio::ip::make_address("127.0.0.1"), 0};
    acceptor.open(endpoint.protocol());
    if (receive_buffer > 0) acceptor.set_option(asio::socket_base::receive_buffer_size(receive_buffer));
    acceptor.bind(endpoint);
    acceptor.listen();
    return acceptor;
  }

  asio::io_context io_;
  tcp::acceptor acceptor_;
  std::thread thread_;  // last: starts once the acceptor listens
};

void send(tcp::socket& socket, std::uint32_t request_id, protocol::Message message) {
  asio::write(socket, asio::buffer(protocol::encode({request_id, std::move(message)})));
}

protocol::Envelope receive(tcp::socket& socket, std::uint32_t max_message_size = protocol::kDefaultMaxMessageSize) {
  protocol::Bytes frame(protocol::kHeaderSize);
  asio::read(socket, asio::buffer(frame));
  protocol::ByteReader header(frame);
  header.fixed<12>("magic, version, type and request id");
  frame.resize(protocol::kHeaderSize + header.integer<std::uint32_t>("payload_length"));
  asio::read(socket, asio::buffer(frame.data() + protocol::kHeaderSize, frame.size() - protocol::kHeaderSize));
  return protocol::decode_exact(frame, {max_message_size}).envelope;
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

// The server's side of an Attach of a one-element data pool `name`, id 7.
void attach_reply(tcp::socket& socket, std::uint32_t element_size) {
  const auto attach = receive(socket);
  const auto& name = std::get<protocol::Attach>(attach.message).name;
  send(socket, attach.request_id, protocol::PoolInfo{7, name, protocol::PoolKind::Data, element_size, 1, 0});
}

bool sent_by_the_caller(std::uint32_t request_id) { return request_id >= client::tcp::kFirstDirectId; }

TEST(TcpTransportIntegrationTest, ACallersRequestGoesStraightToTheSocketOnceItsPoolsIdIsKnown) {
  FakeServer server([](tcp::socket& socket) {
    welcome(socket);
    attach_reply(socket, 4);
    // The first write to the pool goes through the I/O thread, which knows its id...
    const auto first = receive(socket);
    EXPECT_FALSE(sent_by_the_caller(first.request_id)) << first.request_id;
    EXPECT_EQ(std::get<protocol::WriteBatch>(first.message).pool_id, 7u);
    send(socket, first.request_id, protocol::WriteAck{7, 1, 0});
    // ...and the next one the caller sends itself, as it does a request with no pool.
    const auto second = receive(socket);
    EXPECT_TRUE(sent_by_the_caller(second.request_id)) << second.request_id;
    EXPECT_EQ(std::get<protocol::WriteBatch>(second.message).pool_id, 7u);
    send(socket, second.request_id, protocol::WriteAck{7, 2, 0});
    const auto list = receive(socket);
    EXPECT_TRUE(sent_by_the_caller(list.request_id)) << list.request_id;
    send(socket, list.request_id, protocol::PoolList{{protocol::PoolInfo{7, "p", protocol::PoolKind::Data, 4, 1, 2}}});
    receive(socket);  // Bye
  });
  TcpTransport transport(options_for(server.port()));
  transport.connect();
  transport.attach("p");
  const protocol::Bytes element{std::byte{1}, std::byte{2}, std::byte{3}, std::byte{4}};
  EXPECT_EQ(transport.write("p", 0, {{0, 1, element}}).version, 1u);
  EXPECT_EQ(transport.write("p", 0, {{0, 1, element}}).version, 2u);
  const auto pools = transport.list_pools();
  ASSERT_EQ(pools.size(), 1u);
  EXPECT_EQ(pools[0].version, 2u);
  transport.close();
}

TEST(TcpTransportIntegrationTest, ADirectRequestNobodyAnswersTimesOutAndItsLateReplyIsDropped) {
  std::promise<void> timed_out;
  auto client_timed_out = timed_out.get_future();
  FakeServer server([&client_timed_out](tcp::socket& socket) {
    welcome(socket);
    const auto unanswered = receive(socket);
    EXPECT_TRUE(sent_by_the_caller(unanswered.request_id)) << unanswered.request_id;
    client_timed_out.wait();
    send(socket, unanswered.request_id, protocol::PoolList{{protocol::PoolInfo{1, "late", protocol::PoolKind::Data, 4, 1, 0}}});
    const auto next = receive(socket);
    send(socket, next.request_id, protocol::PoolList{{protocol::PoolInfo{2, "fresh", protocol::PoolKind::Data, 4, 1, 0}}});
    receive(socket);  // Bye
  });
  auto options = options_for(server.port());
  options.request_timeout = 300ms;  // the server never answers in time: no race with it
  TcpTransport transport(options);
  transport.connect();
  const auto failed = error_of([&] { transport.list_pools(); });
  EXPECT_EQ(failed.code(), ErrorCode::Timeout) << failed.what();
  EXPECT_TRUE(mentions(failed, "no reply to ListPools from 127.0.0.1:")) << failed.what();
  timed_out.set_value();
  const auto pools = transport.list_pools();
  ASSERT_EQ(pools.size(), 1u);
  EXPECT_EQ(pools[0].name, "fresh");
  transport.close();
}

// Frames sent back to back in one write, so that whoever reads the socket next reads
// them all at once.
void send_together(tcp::socket& socket, const std::vector<protocol::Envelope>& envelopes) {
  protocol::Bytes bytes;
  for (const auto& envelope : envelopes) {
    const auto frame = protocol::encode(envelope);
    bytes.insert(bytes.end(), frame.begin(), frame.end());
  }
  asio::write(socket, asio::buffer(bytes));
}

TEST(TcpTransportIntegrationTest, AnUpdateReadAlongWithACallersReplyStillReachesItsHandlerOnTheIoThread) {
  const protocol::Bytes element{std::byte{1}, std::byte{2}, std::byte{3}, std::byte{4}};
  FakeServer server([&element](tcp::socket& socket) {
    welcome(socket);
    attach_reply(socket, 4);
    const auto resume = receive(socket);
    protocol::Resumed resumed{protocol::ResumeMode::FullSnapshot, 1, 0, protocol::Update{7, 1, 0, 0, 1, {{0, 1, element}}}};
    send(socket, resume.request_id, resumed);
    // The subscribe taught the client the pool's id: the write comes from the caller,
    // which waits for its reply reading the socket itself. Another writer's update
    // comes before the reply in the same read, and the caller's own after it.
    const auto write = receive(socket);
    EXPECT_TRUE(sent_by_the_caller(write.request_id)) << write.request_id;
    send_together(socket, {{0, protocol::Update{7, 2, 0, 0, 1, {{0, 1, element}}}},
                           {write.request_id, protocol::WriteAck{7, 3, 0}},
                           {0, protocol::Update{7, 3, 0, 0, 1, {{0, 1, element}}}}});
    receive(socket);  // Bye
  });
  TcpTransport transport(options_for(server.port()));
  transport.connect();
  transport.attach("p");
  std::mutex mutex;
  std::vector<std::uint64_t> versions;
  std::vector<std::thread::id> threads;
  std::promise<void> both;
  transport.subscribe("p", {[](const protocol::Snapshot&, bool) {},
                            [&](const protocol::Update& update) {
                              std::lock_guard lock(mutex);
                              versions.push_back(update.version);
                              threads.push_back(std::this_thread::get_id());
                              if (versions.size() == 2) both.set_value();
                            }});
  EXPECT_EQ(transport.write("p", 0, {{0, 1, element}}).version, 3u);
  ASSERT_EQ(both.get_future().wait_for(30s), std::future_status::ready) << "the updates never reached the handler";
  std::lock_guard lock(mutex);
  EXPECT_EQ(versions, (std::vector<std::uint64_t>{2, 3}));
  for (const auto& thread : threads) EXPECT_NE(thread, std::this_thread::get_id()) << "a handler ran on the caller";
  transport.close();
}

// One caller at a time reads the socket; the others' replies reach them through it
// or through the I/O thread. Each write names its caller and its turn in its bytes,
// and the stand-in server answers with that as the version, now and then two
// replies in one send with an update between them, so that a reader also meets a
// reply that is not its own and a frame it leaves to the I/O thread. Without a
// subscription the connection has no read interest of its own: a reply that the
// reading caller leaves behind must still reach its caller.
void callers_on_several_threads_each_get_their_own_reply(bool subscribed) {
  static constexpr int kCallers = 4;
  static constexpr int kWrites = 150;
  const protocol::Bytes element{std::byte{1}, std::byte{2}, std::byte{3}, std::byte{4}};
  const auto version_of = [](const protocol::Bytes& bytes) {
    return std::uint64_t{1000} * std::to_integer<std::uint8_t>(bytes[0]) + std::to_integer<std::uint8_t>(bytes[1]) +
           std::uint64_t{256} * std::to_integer<std::uint8_t>(bytes[2]);
  };
  std::atomic<std::uint64_t> updates_sent{0};
  FakeServer server([&](tcp::socket& socket) {
    welcome(socket);
    attach_reply(socket, 4);
    if (subscribed) {
      const auto resume = receive(socket);
      send(socket, resume.request_id,
           protocol::Resumed{protocol::ResumeMode::FullSnapshot, 1, 0, protocol::Update{7, 1, 0, 0, 1, {{0, 1, element}}}});
    }
    std::array<int, kCallers> left;
    left.fill(kWrites);
    std::optional<protocol::Envelope> held;
    for (int received = 0; received < kCallers * kWrites; ++received) {
      const auto write = receive(socket);
      const auto& bytes = std::get<protocol::WriteBatch>(write.message).ranges.at(0).bytes;
      const auto caller = std::to_integer<std::size_t>(bytes[0]);
      left.at(caller) -= 1;
      protocol::Envelope reply{write.request_id, protocol::WriteAck{7, version_of(bytes), 0}};
      if (held) {
        const auto version = 2 + updates_sent++;
        send_together(socket, {*held, {0, protocol::Update{7, version, 0, 0, 1, {{0, 1, element}}}}, reply});
        held.reset();
        continue;
      }
      // Held back only while another caller is sure to send again.
      bool another_comes = false;
      for (std::size_t other = 0; other < left.size(); ++other) another_comes |= other != caller && left[other] > 0;
      if (received % 3 == 0 && another_comes) held = std::move(reply);
      else send_together(socket, {reply});
    }
    receive(socket);  // Bye
  });
  TcpTransport transport(options_for(server.port()));
  transport.connect();
  transport.attach("p");
  std::atomic<std::uint64_t> updates_received{0};
  if (subscribed) {
    transport.subscribe("p", {[](const protocol::Snapshot&, bool) {},
                              [&updates_received](const protocol::Update&) { updates_received += 1; }});
  }
  std::vector<std::future<int>> callers;
  for (int caller = 0; caller < kCallers; ++caller) {
    callers.push_back(std::async(std::launch::async, [&, caller] {
      int wrong = 0;
      for (int turn = 0; turn < kWrites; ++turn) {
        const protocol::Bytes bytes{static_cast<std::byte>(caller), static_cast<std::byte>(turn % 256),
                                    static_cast<std::byte>(turn / 256), std::byte{0}};
        if (transport.write("p", 0, {{0, 1, bytes}}).version != version_of(bytes)) wrong += 1;
      }
      return wrong;
    }));
  }
  for (std::size_t caller = 0; caller < callers.size(); ++caller) EXPECT_EQ(callers[caller].get(), 0) << "caller " << caller;
  // Every update went out before the reply beside it, so all are sent by now.
  EXPECT_GT(updates_sent.load(), 0u) << "no two replies ever went out together";
  if (subscribed) {
    const auto patience = std::chrono::steady_clock::now() + 30s;
    while (updates_received < updates_sent && std::chrono::steady_clock::now() < patience) {
      std::this_thread::sleep_for(1ms);
    }
    EXPECT_EQ(updates_received.load(), updates_sent.load()) << "updates read by a caller never reached their handler";
  }
  transport.close();
}

TEST(TcpTransportIntegrationTest, CallersOnSeveralThreadsEachGetTheReplyToTheirOwnRequest) {
  callers_on_several_threads_each_get_their_own_reply(/*subscribed=*/true);
}

TEST(TcpTransportIntegrationTest, CallersOfAConnectionThatOnlyWritesEachGetTheReplyToTheirOwnRequest) {
  callers_on_several_threads_each_get_their_own_reply(/*subscribed=*/false);
}

TEST(TcpTransportIntegrationTest, AConnectionThatOnlyWritesSeesTheServerCloseWithNothingInFlight) {
  // Expecting no frame, the connection reads only when a caller does; it still
  // watches for the end of the stream, so the drop is reported with no call to find it.
  std::promise<void> writes_done;
  auto go = writes_done.get_future();
  FakeServer server([&go](tcp::socket& socket) {
    welcome(socket);
    attach_reply(socket, 4);
    for (std::uint64_t version = 1; version <= 2; ++version) {
      const auto write = receive(socket);
      send(socket, write.request_id, protocol::WriteAck{7, version, 0});
    }
    go.wait_for(30s);
    socket.close();
  });
  TcpTransport transport(options_for(server.port()));
  std::promise<void> dropped;
  std::atomic<bool> reported{false};
  transport.set_connection_handler([&](const ConnectionEvent& event) {
    if (event.state == ConnectionState::Disconnected && !reported.exchange(true)) dropped.set_value();
  });
  transport.connect();
  transport.attach("p");
  const protocol::Bytes element{std::byte{1}, std::byte{2}, std::byte{3}, std::byte{4}};
  EXPECT_EQ(transport.write("p", 0, {{0, 1, element}}).version, 1u);
  EXPECT_EQ(transport.write("p", 0, {{0, 1, element}}).version, 2u);  // the caller's own read
  writes_done.set_value();
  EXPECT_EQ(dropped.get_future().wait_for(30s), std::future_status::ready)
      << "the server's close was not seen while nothing was in flight";
  transport.close();
}

TEST(TcpTransportIntegrationTest, ABadFrameInPlaceOfACallersReplyFailsTheConnectionSayingSo) {
  FakeServer server([](tcp::socket& socket) {
    welcome(socket);
    receive(socket);  // the caller's request; what comes back is no frame
    const std::string garbage = "this is not an aquapool frame at all";
    asio::write(socket, asio::buffer(garbage));
    boost::system::error_code ignored;
    protocol::Bytes rest(1);
    asio::read(socket, asio::buffer(rest), ignored);  // until the client closes
  });
  TcpTransport transport(options_for(server.port()));
  transport.connect();
  const auto failed = error_of([&] { transport.list_pools(); });
  EXPECT_EQ(failed.code(), ErrorCode::ConnectionClosed) << failed.what();
  EXPECT_TRUE(mentions(failed, "the server sent a bad frame")) << failed.what();
}

TEST(TcpTransportIntegrationTest, ClosingTheTransportEndsACallWaitingForItsReply) {
  std::promise<void> received;
  FakeServer server([&received](tcp::socket& socket) {
    welcome(socket);
    receive(socket);  // never answered
    received.set_value();
    boost::system::error_code ignored;
    protocol::Bytes rest(64);
    while (!ignored) asio::read(socket, asio::buffer(rest), ignored);  // the Bye, then the close
  });
  auto options = options_for(server.port());
  // Longer than ctest lets a test run: a call that only its own deadline ends fails
  // the test by hanging it.
  options.request_timeout = std::chrono::hours(1);
  TcpTransport transport(options);
  transport.connect();
  auto call = std::async(std::launch::async, [&] { return error_of([&] { transport.list_pools(); }); });
  received.get_future().wait();
  transport.close();
  const auto failed = call.get();
  EXPECT_EQ(failed.code(), ErrorCode::ShuttingDown) << failed.what();
}

TEST(TcpTransportIntegrationTest, AFrameTheSocketTakesOnlyInPartsArrivesWholeBeforeTheNextOne) {
  // More than the client's send buffer holds (on loopback it grows to about 1.3 MB)
  // and the server's 4 KB window: the send takes only part of it.
  constexpr std::uint32_t kElementSize = 4 * 1024 * 1024;
  auto pattern = [](std::uint32_t salt) {
    protocol::Bytes bytes(kElementSize);
    for (std::size_t i = 0; i < bytes.size(); ++i) bytes[i] = static_cast<std::byte>((i * 7 + salt) % 251);
    return bytes;
  };
  FakeServer server(
      [&pattern](tcp::socket& socket) {
        welcome(socket);
        attach_reply(socket, kElementSize);
        for (std::uint32_t salt = 0; salt < 3; ++salt) {
          const auto write = receive(socket, 2 * kElementSize);
          const auto& batch = std::get<protocol::WriteBatch>(write.message);
          ASSERT_EQ(batch.ranges.size(), 1u);
          EXPECT_TRUE(batch.ranges[0].bytes == pattern(salt)) << "write " << salt << " arrived changed";
          send(socket, write.request_id, protocol::WriteAck{7, salt + 1, 0});
        }
        receive(socket);  // Bye
      },
      4096);
  TcpTransport transport(options_for(server.port()));
  transport.connect();
  transport.attach("big");
  for (std::uint32_t salt = 0; salt < 3; ++salt) {
    EXPECT_EQ(transport.write("big", 0, {{0, 1, pattern(salt)}}).version, salt + 1);
  }
  transport.close();
}

TEST(TcpTransportIntegrationTest, AClientThatSendsNothingPingsWithinTheIdleTimeoutTheWelcomeGave) {
  std::promise<void> pinged_twice;
  FakeServer server([&pinged_twice](tcp::socket& socket) {
    const protocol::Nonce server_nonce{4, 5, 6};
    send(socket, 0, protocol::Challenge{server_nonce, "fake"});
    const auto hello = receive(socket);
    const auto& handshake = std::get<protocol::Handshake>(hello.message);
    send(socket, hello.request_id,
         protocol::Welcome{1, protocol::server_proof("", handshake.client_nonce, server_nonce), 300});
    // Nobody calls: the client's first frame is its keep-alive, twice.
    for (int twice = 0; twice < 2; ++twice) {
      const auto ping = receive(socket);
      ASSERT_TRUE(std::holds_alternative<protocol::ClockPing>(ping.message)) << protocol::message_type_name(
          protocol::type_of(ping.message));
      send(socket, ping.request_id, protocol::ClockPong{std::get<protocol::ClockPing>(ping.message).t1, 1, 2, {}});
    }
    pinged_twice.set_value();
    receive(socket);  // Bye
  });
  TcpTransport transport(options_for(server.port()));
  transport.connect();
  EXPECT_EQ(pinged_twice.get_future().wait_for(30s), std::future_status::ready) << "no keep-alive came";
  transport.close();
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
