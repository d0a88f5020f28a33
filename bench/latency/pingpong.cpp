#include "bench/latency/pingpong.hpp"

#include <chrono>
#include <stdexcept>
#include <string>
#include <thread>

#include <netinet/in.h>
#include <netinet/tcp.h>
#include <sys/socket.h>
#include <unistd.h>

namespace aquapool::bench::latency {
namespace {

class Socket {
 public:
  explicit Socket(int fd) : fd_(fd) {
    if (fd_ < 0) throw std::runtime_error("socket() failed");
  }
  ~Socket() { close(fd_); }
  Socket(const Socket&) = delete;
  Socket& operator=(const Socket&) = delete;
  int fd() const { return fd_; }

 private:
  int fd_;
};

void no_delay(int fd) {
  int one = 1;
  setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
}

bool transfer_all(int fd, char* data, std::size_t size, bool sending) {
  std::size_t done = 0;
  while (done < size) {
    const ssize_t n = sending ? send(fd, data + done, size - done, MSG_NOSIGNAL) : recv(fd, data + done, size - done, 0);
    if (n <= 0) return false;
    done += static_cast<std::size_t>(n);
  }
  return true;
}

}  // namespace

std::vector<double> raw_tcp_pingpong(std::size_t rounds, std::size_t message_size, double rate_hz) {
  Socket listener(socket(AF_INET, SOCK_STREAM, 0));
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  address.sin_port = 0;
  auto* generic = reinterpret_cast<sockaddr*>(&address);
  socklen_t length = sizeof address;
  if (bind(listener.fd(), generic, length) != 0 || listen(listener.fd(), 1) != 0 ||
      getsockname(listener.fd(), generic, &length) != 0) {
    throw std::runtime_error("raw ping-pong: cannot listen on loopback");
  }

  std::thread echo([&] {
    Socket peer(accept(listener.fd(), nullptr, nullptr));
    no_delay(peer.fd());
    std::string buffer(message_size, '\0');
    while (transfer_all(peer.fd(), buffer.data(), buffer.size(), false) &&
           transfer_all(peer.fd(), buffer.data(), buffer.size(), true)) {
    }
  });

  std::vector<double> rtt_us;
  {
    Socket client(socket(AF_INET, SOCK_STREAM, 0));
    if (connect(client.fd(), generic, length) != 0) {
      echo.detach();
      throw std::runtime_error("raw ping-pong: cannot connect");
    }
    no_delay(client.fd());
    std::string buffer(message_size, 'x');
    rtt_us.reserve(rounds);
    auto next = std::chrono::steady_clock::now();
    const auto period = rate_hz > 0 ? std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                          std::chrono::duration<double>(1.0 / rate_hz))
                                    : std::chrono::steady_clock::duration::zero();
    for (std::size_t i = 0; i < rounds; ++i) {
      std::this_thread::sleep_until(next);
      next += period;
      const auto start = std::chrono::steady_clock::now();
      if (!transfer_all(client.fd(), buffer.data(), buffer.size(), true) ||
          !transfer_all(client.fd(), buffer.data(), buffer.size(), false)) {
        break;
      }
      rtt_us.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count());
    }
  }
  echo.join();
  return rtt_us;
}

}  // namespace aquapool::bench::latency
