#pragma once
// Where caller threads wait for the TCP transport's connection. The I/O thread
// opens the gate when the connection is ready and shuts it when the connection drops
// (saying why, and whether the transport gave up: the first attempt failed, or it
// dropped with reconnect off); close() shuts it for good. A caller waits until the
// gate opens or its deadline passes, and learns why not as a ProtocolError.
//
// Thread-safe: the one piece of the transport's state that caller threads and the
// I/O thread share.

#include <chrono>
#include <condition_variable>
#include <mutex>
#include <string>
#include <string_view>

#include "protocol/error.hpp"

namespace aquapool::client::tcp {

class ReadyGate {
 public:
  using Clock = std::chrono::steady_clock;

  // `peer` names the server in messages: "127.0.0.1:7400".
  explicit ReadyGate(std::string peer) : peer_(std::move(peer)) {}

  void open();
  void shut(const protocol::Error& why, bool gave_up);
  // False when it was closed already.
  bool close();
  bool is_open() const;

  // Returns once the gate is open. Throws ProtocolError: Timeout when `deadline`
  // passed first (`limit` is the wait the caller allowed, for the message),
  // ShuttingDown when closed, ConnectionClosed when the transport gave up; the
  // message says why the connection is down.
  void wait(Clock::time_point deadline, std::chrono::milliseconds limit, std::string_view what) const;

 private:
  std::string peer_;
  mutable std::mutex mutex_;
  mutable std::condition_variable changed_;
  bool open_ = false;
  bool closed_ = false;
  bool gave_up_ = false;
  std::string why_down_ = "not connected yet";
};

}  // namespace aquapool::client::tcp
