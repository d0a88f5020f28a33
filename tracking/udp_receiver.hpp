#pragma once
// The UDP input of aquapool-tracker: a bridge from a real tracking system sends
// datagrams of sample lines (tracking/sample_line.hpp, one or more per datagram,
// newline-separated). Bound to loopback unless told otherwise.

#include <chrono>
#include <cstdint>
#include <optional>
#include <string>

namespace aquapool::tracking {

class UdpReceiver {
 public:
  // Throws TrackingError naming the call that failed (bad address, port in use).
  UdpReceiver(const std::string& listen_address, std::uint16_t port);
  ~UdpReceiver();
  UdpReceiver(const UdpReceiver&) = delete;
  UdpReceiver& operator=(const UdpReceiver&) = delete;

  std::uint16_t port() const { return port_; }
  // One datagram, or nullopt when none came within `timeout`. A datagram longer than
  // kMaxDatagram is truncated by the kernel; its last line then fails to parse.
  std::optional<std::string> receive(std::chrono::milliseconds timeout);

  static constexpr std::size_t kMaxDatagram = 2048;

 private:
  int fd_ = -1;
  std::uint16_t port_ = 0;
};

}  // namespace aquapool::tracking
