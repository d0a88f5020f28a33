#include "client/tcp/ready_gate.hpp"

namespace aquapool::client::tcp {

using protocol::ErrorCode;
using protocol::ProtocolError;

void ReadyGate::open() {
  {
    std::lock_guard lock(mutex_);
    open_ = true;
    why_down_.clear();
  }
  changed_.notify_all();
}

void ReadyGate::shut(const protocol::Error& why, bool gave_up) {
  {
    std::lock_guard lock(mutex_);
    open_ = false;
    gave_up_ = gave_up_ || gave_up;
    why_down_ = std::string(protocol::error_code_name(why.code)) + ": " + why.message;
  }
  changed_.notify_all();
}

bool ReadyGate::close() {
  {
    std::lock_guard lock(mutex_);
    if (closed_) return false;
    closed_ = true;
    open_ = false;
  }
  changed_.notify_all();
  return true;
}

bool ReadyGate::is_open() const {
  std::lock_guard lock(mutex_);
  return open_;
}

void ReadyGate::wait(Clock::time_point deadline, std::chrono::milliseconds limit, std::string_view what) const {
  std::unique_lock lock(mutex_);
  if (!changed_.wait_until(lock, deadline, [&] { return open_ || closed_ || gave_up_; })) {
    throw ProtocolError(ErrorCode::Timeout, std::string(what) + " failed: not connected to " + peer_ + " within " +
                                                std::to_string(limit.count()) + " ms (" + why_down_ + ")");
  }
  if (closed_) throw ProtocolError(ErrorCode::ShuttingDown, std::string(what) + " failed: the client is closed");
  if (!open_) {
    throw ProtocolError(ErrorCode::ConnectionClosed,
                        std::string(what) + " failed: disconnected from " + peer_ + " (" + why_down_ + ")");
  }
}

}  // namespace aquapool::client::tcp
