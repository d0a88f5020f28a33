#include "node/status_publisher.hpp"

#include <stdexcept>

#include <spdlog/spdlog.h>

#include "protocol/error.hpp"

namespace aquapool::node {

StatusPublisher::StatusPublisher(client::Client& client, std::uint32_t slot, std::function<void()> after_write)
    : client_(client),
      pool_([&] {
        if (slot >= kNodeStatusSlots) {
          throw std::invalid_argument("--status-slot " + std::to_string(slot) + ": the node-status pool has slots 0.." +
                                      std::to_string(kNodeStatusSlots - 1));
        }
        return client.allocate(std::string(kNodeStatusPool), protocol::PoolKind::Data, kNodeStatusSlots,
                               kNodeStatusElementSize);
      }()),
      slot_(slot),
      after_write_(std::move(after_write)),
      thread_([this] { loop(); }) {}

StatusPublisher::~StatusPublisher() {
  std::optional<NodeStatus> last;
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
    last = pending_;
  }
  wake_.notify_all();
  thread_.join();
  if (last && !failed_) {
    last->stopped = true;
    write(*last);
  }
}

void StatusPublisher::update(const NodeStatus& status) {
  bool notify = false;
  {
    std::lock_guard lock(mutex_);
    // The first frame is news too: whoever brings the room up (or back) waits for it.
    const bool first_frame = status.frames > 0 && (!pending_ || pending_->frames == 0);
    pending_ = status;
    if (status.grid_multiple != written_multiple_ || first_frame) notify = urgent_ = true;
  }
  if (notify) wake_.notify_all();
}

void StatusPublisher::loop() {
  constexpr auto kHeartbeat = std::chrono::seconds(1);
  std::unique_lock lock(mutex_);
  while (!stopping_) {
    wake_.wait_for(lock, kHeartbeat, [&] { return stopping_ || urgent_; });
    if (stopping_ || !pending_) continue;
    NodeStatus status = *pending_;
    urgent_ = false;
    lock.unlock();
    const bool ok = write(status);
    if (ok && after_write_) {
      try {
        after_write_();
      } catch (const std::exception& e) {
        spdlog::warn("node: after the status write: {}", e.what());
      }
    }
    lock.lock();
    if (!ok) return;
    written_multiple_ = status.grid_multiple;
  }
}

bool StatusPublisher::write(NodeStatus status) {
  status.written_at_ns = client_.server_now_ns();
  try {
    client_.write_element(pool_, slot_, encode_node_status(status));
    return true;
  } catch (const protocol::ProtocolError& e) {
    // A connection that is down or dropped, or a server going away, passes; the next
    // beat retries.
    if (e.code() == protocol::ErrorCode::Timeout || e.code() == protocol::ErrorCode::ConnectionClosed ||
        e.code() == protocol::ErrorCode::ShuttingDown) {
      return true;
    }
    spdlog::warn("node: status not published to '{}' slot {} (and no longer tried): {}", pool_.name(), slot_,
                 e.what());
    failed_ = true;
    return false;
  } catch (const std::exception& e) {
    spdlog::warn("node: status not published to '{}' slot {} (and no longer tried): {}", pool_.name(), slot_,
                 e.what());
    failed_ = true;
    return false;
  }
}

}  // namespace aquapool::node
