#include "agent/agent_client.hpp"

#include <netdb.h>
#include <sys/socket.h>
#include <unistd.h>

#include <openssl/crypto.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "agent/control_protocol.hpp"
#include "protocol/auth_proof.hpp"
#include "protocol/hex.hpp"

namespace aquapool::agent {

namespace {

int connect_to(const std::string& address, std::chrono::milliseconds timeout) {
  const auto colon = address.rfind(':');
  if (colon == std::string::npos || colon == 0) throw std::runtime_error("agent address '" + address + "' is not HOST:PORT");
  const std::string host = address.substr(0, colon), port = address.substr(colon + 1);
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_STREAM;
  addrinfo* found = nullptr;
  if (const int rc = ::getaddrinfo(host.c_str(), port.c_str(), &hints, &found); rc != 0) {
    throw std::runtime_error("agent " + address + ": " + ::gai_strerror(rc));
  }
  int fd = -1;
  std::string error = "no address";
  for (auto* a = found; a != nullptr && fd < 0; a = a->ai_next) {
    fd = ::socket(a->ai_family, a->ai_socktype | SOCK_CLOEXEC, a->ai_protocol);
    if (fd < 0) continue;
    timeval tv{static_cast<time_t>(timeout.count() / 1000), static_cast<suseconds_t>(timeout.count() % 1000 * 1000)};
    ::setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof(tv));
    ::setsockopt(fd, SOL_SOCKET, SO_SNDTIMEO, &tv, sizeof(tv));
    if (::connect(fd, a->ai_addr, a->ai_addrlen) != 0) {
      error = std::strerror(errno);
      ::close(fd);
      fd = -1;
    }
  }
  ::freeaddrinfo(found);
  if (fd < 0) throw std::runtime_error("agent " + address + ": cannot connect: " + error);
  return fd;
}

}  // namespace

AgentClient::AgentClient(const std::string& address, const std::string& token, const std::string& caller,
                         std::chrono::milliseconds timeout)
    : address_(address), fd_(connect_to(address, timeout)) {
  try {
    const auto greeting = read_line();
    if (!greeting.is_object() || !greeting.contains("nonce") || !greeting.at("nonce").is_string()) {
      throw std::runtime_error("agent " + address + ": its greeting is not an agent's");
    }
    const auto agent_nonce = protocol::from_hex<protocol::kNonceSize>(greeting.at("nonce").get<std::string>());
    if (!agent_nonce) throw std::runtime_error("agent " + address + ": its nonce is not 64 hex digits");
    agent_name_ = greeting.value("agent", std::string());
    const auto mine = protocol::fresh_nonce();
    send_line(login(token, caller, *agent_nonce, mine).dump());
    const auto reply = read_line();
    if (!reply.value("ok", false)) {
      throw std::runtime_error("agent " + address + " refused us: " + reply.value("error", std::string("no reason")));
    }
    const auto proof = protocol::from_hex<protocol::kProofSize>(reply.value("proof", std::string()));
    const auto expected = protocol::server_proof(token, mine, *agent_nonce);
    if (!proof || CRYPTO_memcmp(proof->data(), expected.data(), expected.size()) != 0) {
      throw std::runtime_error("agent " + address + " does not hold our token (its proof does not match)");
    }
  } catch (...) {
    ::close(fd_);
    throw;
  }
}

AgentClient::~AgentClient() { ::close(fd_); }

void AgentClient::send_line(const std::string& line) {
  const std::string data = line + "\n";
  std::size_t sent = 0;
  while (sent < data.size()) {
    const auto n = ::send(fd_, data.data() + sent, data.size() - sent, MSG_NOSIGNAL);
    if (n <= 0) throw std::runtime_error("agent " + address_ + ": cannot send: " + std::strerror(errno));
    sent += static_cast<std::size_t>(n);
  }
}

nlohmann::json AgentClient::read_line() {
  for (;;) {
    if (const auto end = buffer_.find('\n'); end != std::string::npos) {
      const std::string line = buffer_.substr(0, end);
      buffer_.erase(0, end + 1);
      try {
        return nlohmann::json::parse(line);
      } catch (const nlohmann::json::parse_error&) {
        throw std::runtime_error("agent " + address_ + " sent a line that is not JSON");
      }
    }
    if (buffer_.size() > kMaxLine * 32) throw std::runtime_error("agent " + address_ + ": a reply without end");
    char chunk[65536];
    const auto n = ::recv(fd_, chunk, sizeof(chunk), 0);
    if (n == 0) throw std::runtime_error("agent " + address_ + " closed the connection");
    if (n < 0) {
      throw std::runtime_error("agent " + address_ + ": " +
                               (errno == EAGAIN || errno == EWOULDBLOCK ? "no reply in time" : std::strerror(errno)));
    }
    buffer_.append(chunk, static_cast<std::size_t>(n));
  }
}

nlohmann::json AgentClient::request(const nlohmann::json& request) {
  send_line(request.dump());
  return read_line();
}

nlohmann::json AgentClient::call(const nlohmann::json& request) {
  auto reply = this->request(request);
  if (!reply.value("ok", false)) {
    throw std::runtime_error("agent " + address_ + ": " + reply.value("error", std::string("failed")));
  }
  return reply;
}

}  // namespace aquapool::agent
