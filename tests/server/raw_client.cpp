#include "tests/server/raw_client.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <memory>
#include <stdexcept>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include "protocol/auth_proof.hpp"
#include "tests/support/server_stats.hpp"

namespace aquapool::test {

RawClient::RawClient(std::uint16_t port, int receive_buffer) {
  fd_ = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (fd_ < 0) throw std::runtime_error("socket failed");
  if (receive_buffer > 0) ::setsockopt(fd_, SOL_SOCKET, SO_RCVBUF, &receive_buffer, sizeof receive_buffer);
  const int one = 1;
  ::setsockopt(fd_, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(port);
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (::connect(fd_, reinterpret_cast<const sockaddr*>(&address), sizeof address) != 0) {
    const std::string error = std::strerror(errno);
    ::close(fd_);
    throw std::runtime_error("connect to 127.0.0.1:" + std::to_string(port) + " failed: " + error);
  }
}

RawClient::~RawClient() {
  if (fd_ >= 0) ::close(fd_);
}

void RawClient::send(std::uint32_t request_id, protocol::Message message) {
  const auto bytes = protocol::encode(protocol::Envelope{request_id, std::move(message)});
  send_raw(bytes);
}

void RawClient::send_raw(std::span<const std::byte> bytes) {
  std::size_t sent = 0;
  while (sent < bytes.size()) {
    const auto n = ::send(fd_, bytes.data() + sent, bytes.size() - sent, MSG_NOSIGNAL);
    if (n < 0) {
      if (errno == EINTR) continue;
      throw std::runtime_error(std::string("send failed: ") + std::strerror(errno));
    }
    sent += static_cast<std::size_t>(n);
  }
}

void RawClient::shutdown_send() { ::shutdown(fd_, SHUT_WR); }

// Reads what is available into buffer_; false when the peer closed or the deadline passed.
bool RawClient::fill(std::chrono::steady_clock::time_point deadline) {
  const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
  if (left.count() <= 0) return false;
  pollfd p{fd_, POLLIN, 0};
  const int ready = ::poll(&p, 1, static_cast<int>(left.count()));
  if (ready <= 0) return false;
  std::byte chunk[65536];
  const auto n = ::recv(fd_, chunk, sizeof chunk, 0);
  if (n <= 0) return false;
  buffer_.insert(buffer_.end(), chunk, chunk + n);
  return true;
}

protocol::Envelope RawClient::receive(std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  // The client accepts anything up to 64 MiB: it checks the server, not itself.
  const protocol::DecodeLimits limits{64u << 20};
  while (true) {
    auto result = protocol::decode(buffer_, limits);
    if (result.status == protocol::DecodeStatus::Good) {
      buffer_.erase(buffer_.begin(), buffer_.begin() + static_cast<std::ptrdiff_t>(result.consumed));
      return std::move(result.envelope);
    }
    if (result.status == protocol::DecodeStatus::Bad) throw std::runtime_error("bad frame: " + result.error.message);
    if (!fill(deadline)) throw std::runtime_error("no complete message: timeout or connection closed");
  }
}

bool RawClient::wait_closed(std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < deadline) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    pollfd p{fd_, POLLIN, 0};
    if (::poll(&p, 1, static_cast<int>(std::max<long>(left.count(), 1))) <= 0) continue;
    std::byte chunk[65536];
    const auto n = ::recv(fd_, chunk, sizeof chunk, 0);
    if (n <= 0) return true;  // EOF or reset
  }
  return false;
}

protocol::Challenge RawClient::read_challenge() { return receive_as<protocol::Challenge>(); }

protocol::Handshake RawClient::make_handshake(const protocol::Challenge& challenge, const std::string& token,
                                              const std::string& name, const std::string& role) const {
  protocol::Handshake h;
  h.client_name = name;
  h.role = role;
  for (std::size_t i = 0; i < h.client_nonce.size(); ++i) h.client_nonce[i] = static_cast<std::uint8_t>(i * 7 + 3);
  h.proof = protocol::client_proof(token, challenge.server_nonce, h.client_nonce, name, role);
  return h;
}

protocol::Message RawClient::handshake(const std::string& token, const std::string& name, const std::string& role) {
  const auto challenge = read_challenge();
  send(next_request_id_++, make_handshake(challenge, token, name, role));
  return receive().message;
}

protocol::Message RawClient::call(protocol::Message request, std::chrono::milliseconds timeout) {
  const std::uint32_t id = next_request_id_++;
  send(id, std::move(request));
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (true) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    auto envelope = receive(left);
    if (envelope.request_id == id) return std::move(envelope.message);
  }
}

std::unique_ptr<RawClient> connect_as(std::uint16_t port, const std::string& token, const std::string& role,
                                      const std::string& name, int receive_buffer) {
  auto client = std::make_unique<RawClient>(port, receive_buffer);
  const auto answer = client->handshake(token, name, role);
  if (!std::holds_alternative<protocol::Welcome>(answer)) throw std::runtime_error("handshake refused");
  return client;
}

std::uint64_t server_stat(RawClient& client, std::string_view name) {
  const auto reply = client.call(protocol::StatsRequest{});
  const auto* stats = std::get_if<protocol::Stats>(&reply);
  if (stats == nullptr) throw std::runtime_error("the server did not answer the Stats request with its counters");
  return stat_value(stats->entries, name);
}

}  // namespace aquapool::test
