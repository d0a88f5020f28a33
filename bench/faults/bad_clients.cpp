#include "bench/faults/bad_clients.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <random>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include "protocol/codec.hpp"
#include "protocol/messages.hpp"

namespace aquapool::bench::faults {
namespace {

using Clock = std::chrono::steady_clock;
constexpr auto kAnswerLimit = std::chrono::seconds(3);  // a hang guard, far above any close we expect

int connect_to(std::uint16_t port) {
  const int fd = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (fd < 0) return -1;
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(port);
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (::connect(fd, reinterpret_cast<const sockaddr*>(&address), sizeof address) != 0) {
    ::close(fd);
    return -1;
  }
  return fd;
}

void send_all(int fd, const std::vector<std::byte>& bytes) {
  std::size_t sent = 0;
  while (sent < bytes.size()) {
    const auto n = ::send(fd, bytes.data() + sent, bytes.size() - sent, MSG_NOSIGNAL);
    if (n <= 0) return;
    sent += static_cast<std::size_t>(n);
  }
}

// Reads until the server closes (true) or `limit` passes (false).
bool wait_closed(int fd, std::chrono::milliseconds limit) {
  const auto deadline = Clock::now() + limit;
  std::byte buffer[4096];
  while (Clock::now() < deadline) {
    pollfd p{fd, POLLIN, 0};
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
    if (::poll(&p, 1, static_cast<int>(std::max<long>(1, left))) <= 0) continue;
    const auto n = ::recv(fd, buffer, sizeof buffer, 0);
    if (n <= 0) return true;
  }
  return false;
}

// A WriteBatch header that announces a 4 GiB payload: the server must refuse it on
// the header, before it buffers anything.
std::vector<std::byte> oversized_header() {
  std::vector<std::byte> out;
  protocol::encode_header(protocol::MessageType::WriteBatch, /*request_id=*/1, /*payload_length=*/0xffffffffu, out);
  return out;
}


}  // namespace

std::string bad_client_name(BadClientKind kind) {
  switch (kind) {
    case BadClientKind::OversizedLength: return "oversized length";
    case BadClientKind::Garbage: return "1 KiB garbage";
    case BadClientKind::SilentHandshake: return "silent handshake";
    case BadClientKind::ConnectionFlood: return "connection flood";
  }
  return "?";
}

BadClients::BadClients(std::uint16_t port, std::vector<BadClientKind> kinds, std::size_t flood_connections)
    : port_(port), flood_connections_(flood_connections) {
  for (const auto kind : kinds) threads_.emplace_back([this, kind] { run(kind); });
}

BadClients::~BadClients() { stop(); }

void BadClients::stop() {
  stopping_ = true;
  for (auto& t : threads_) {
    if (t.joinable()) t.join();
  }
}

const BadClientCounts& BadClients::counts(BadClientKind kind) const { return counts_[static_cast<int>(kind)]; }

void BadClients::run(BadClientKind kind) {
  auto& counts = counts_[static_cast<int>(kind)];
  std::mt19937 noise_source(static_cast<unsigned>(kind) + 1);
  const auto note_close = [&](int fd, std::chrono::milliseconds limit) {
    const auto sent = Clock::now();
    if (wait_closed(fd, limit)) {
      ++counts.closed_by_server;
      const auto ms = static_cast<std::uint64_t>(
          std::chrono::duration_cast<std::chrono::milliseconds>(Clock::now() - sent).count());
      std::uint64_t seen = counts.close_ms_max;
      while (ms > seen && !counts.close_ms_max.compare_exchange_weak(seen, ms)) {
      }
    } else {
      ++counts.unanswered;
    }
  };
  if (kind == BadClientKind::ConnectionFlood) return flood(counts);
  while (!stopping_) {
    const int fd = connect_to(port_);
    ++counts.attempts;
    if (fd < 0) {
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
      continue;
    }
    switch (kind) {
      case BadClientKind::OversizedLength: send_all(fd, oversized_header()); break;
      case BadClientKind::Garbage: {
        std::vector<std::byte> noise(1024);
        for (auto& b : noise) b = static_cast<std::byte>(noise_source());
        noise[0] = std::byte{0};  // never the magic's first byte by chance
        send_all(fd, noise);
        break;
      }
      default: break;  // SilentHandshake: send nothing at all
    }
    note_close(fd, kind == BadClientKind::SilentHandshake ? kAnswerLimit * 3 : kAnswerLimit);
    ::close(fd);
  }
}

void BadClients::flood(BadClientCounts& counts) {
  // Holds up to flood_connections_ open, topping up as the server closes them (at
  // the limit at once, the rest at their handshake timeout); the server's Error
  // says which.
  struct Held {
    int fd;
    protocol::Bytes received;
  };
  std::vector<Held> held;
  while (!stopping_) {
    while (held.size() < flood_connections_ && !stopping_) {
      const int fd = connect_to(port_);
      ++counts.attempts;
      if (fd < 0) break;
      held.push_back({fd, {}});
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    std::erase_if(held, [&](Held& h) {
      std::byte buffer[1024];
      for (;;) {
        const auto n = ::recv(h.fd, buffer, sizeof buffer, MSG_DONTWAIT);
        if (n > 0) {
          h.received.insert(h.received.end(), buffer, buffer + n);
          continue;
        }
        if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) return false;  // still open
        break;  // closed (or reset) by the server
      }
      bool at_limit = false;
      std::span<const std::byte> rest(h.received);
      for (auto r = protocol::decode(rest); r.status == protocol::DecodeStatus::Good; r = protocol::decode(rest)) {
        if (const auto* e = std::get_if<protocol::ErrorMessage>(&r.envelope.message)) {
          at_limit = at_limit || e->code == protocol::ErrorCode::LimitExceeded;
        }
        rest = rest.subspan(r.consumed);
      }
      ++(at_limit ? counts.refused : counts.closed_by_server);
      ::close(h.fd);
      return true;
    });
  }
  for (const auto& h : held) ::close(h.fd);
}

}  // namespace aquapool::bench::faults
