#pragma once
// A small blocking client that speaks the raw protocol to a real aquapoold, for
// integration tests: it sends exactly the bytes a test asks for and hands back every
// message the server sends, so tests can assert on the wire behaviour itself.
// Every wait has a timeout (a hang guard, not a speed requirement).

#include <chrono>
#include <cstdint>
#include <memory>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <variant>

#include "protocol/codec.hpp"
#include "protocol/messages.hpp"

namespace aquapool::test {

// How long each wait lasts unless a test says otherwise.
inline constexpr std::chrono::milliseconds kRawClientWait{10'000};

class RawClient {
 public:
  // Connects to 127.0.0.1:port. receive_buffer > 0 sets SO_RCVBUF before connecting
  // (a subscriber that should fall behind quickly).
  explicit RawClient(std::uint16_t port, int receive_buffer = 0);
  ~RawClient();
  RawClient(const RawClient&) = delete;
  RawClient& operator=(const RawClient&) = delete;

  void send(std::uint32_t request_id, protocol::Message message);
  void send_raw(std::span<const std::byte> bytes);
  // Half-closes: the server sees end of input, the client can still read.
  void shutdown_send();

  // The next message; throws std::runtime_error on timeout, close or a bad frame.
  protocol::Envelope receive(std::chrono::milliseconds timeout = kRawClientWait);
  template <typename T>
  T receive_as(std::chrono::milliseconds timeout = kRawClientWait);

  // Reads and discards until the server closes the connection; false on timeout.
  bool wait_closed(std::chrono::milliseconds timeout = kRawClientWait);

  // Challenge, Handshake with a proof from `token`, and the server's answer.
  protocol::Challenge read_challenge();
  protocol::Handshake make_handshake(const protocol::Challenge& challenge, const std::string& token,
                                     const std::string& name, const std::string& role) const;
  protocol::Message handshake(const std::string& token, const std::string& name, const std::string& role);

  // A request and its reply (an ErrorMessage or the expected reply); pushed
  // messages arriving in between are skipped.
  protocol::Message call(protocol::Message request, std::chrono::milliseconds timeout = kRawClientWait);

 private:
  bool fill(std::chrono::steady_clock::time_point deadline);

  int fd_ = -1;
  std::uint32_t next_request_id_ = 1;
  protocol::Bytes buffer_;
};

template <typename T>
T RawClient::receive_as(std::chrono::milliseconds timeout) {
  auto envelope = receive(timeout);
  if (auto* m = std::get_if<T>(&envelope.message)) return std::move(*m);
  if (auto* e = std::get_if<protocol::ErrorMessage>(&envelope.message)) {
    throw std::runtime_error("expected another message, got Error " +
                             std::string(protocol::error_code_name(e->code)) + ": " + e->message);
  }
  throw std::runtime_error("unexpected message " +
                           std::string(protocol::message_type_name(protocol::type_of(envelope.message))));
}

// One of the server's counters (tests/support/server_stats.hpp), asked with a Stats
// request on `client`'s connection; throws if the server answers with an error.
std::uint64_t server_stat(RawClient& client, std::string_view name);

// A client that has completed the handshake; throws if the server refused it.
std::unique_ptr<RawClient> connect_as(std::uint16_t port, const std::string& token, const std::string& role,
                                      const std::string& name = "test-client", int receive_buffer = 0);

}  // namespace aquapool::test
