#pragma once
// Writes this node's NodeStatus to its slot of the node-status pool from a thread of
// its own, so a slow write never holds up a frame: at once when the grid multiple it
// needs changes (locked nodes agree on the grid from it) and when it has presented
// its first frame (`room up` waits for that), otherwise once a second
// (the heartbeat that tells the others it is alive). Allocates the pool if it is not
// there yet. A write the server refuses is logged once and publishing stops; the
// node keeps drawing.

#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <optional>
#include <thread>

#include "client/client.hpp"
#include "node/node_status.hpp"

namespace aquapool::node {

class StatusPublisher {
 public:
  // Throws std::invalid_argument for a slot beyond the pool, ProtocolError when the
  // pool cannot be allocated or attached.
  // `after_write`, if given, runs on the publisher's thread after each write (locked
  // mode's leader plans the grid there); its exceptions are logged.
  StatusPublisher(client::Client& client, std::uint32_t slot, std::function<void()> after_write = {});
  // Writes the status once more, marked stopped.
  ~StatusPublisher();
  StatusPublisher(const StatusPublisher&) = delete;
  StatusPublisher& operator=(const StatusPublisher&) = delete;

  // The render thread's newest figures; written_at_ns is set at the write.
  void update(const NodeStatus& status);

 private:
  void loop();
  bool write(NodeStatus status);

  client::Client& client_;
  client::PoolHandle pool_;
  std::uint32_t slot_;
  std::function<void()> after_write_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::optional<NodeStatus> pending_;
  std::uint32_t written_multiple_ = 0;
  bool urgent_ = false, stopping_ = false, failed_ = false;
  std::thread thread_;
};

}  // namespace aquapool::node
