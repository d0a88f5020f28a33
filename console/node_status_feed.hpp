#pragma once
// What the nodes publish about themselves (node/node_status.hpp) — their sync mode,
// frame rate, and whether they stopped — read from the room's pool server, for the
// readings of the tap source (the frame tap carries the frames, not the mode).
//
// A thread of its own connects, attaches the node-status pool and subscribes; until
// the first node has published (the pool appears then) or while the server is away,
// it retries once a second, so status() never blocks and is simply empty meanwhile.
// status() may be called from any thread.

#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "client/client.hpp"
#include "node/node_status.hpp"

namespace aquapool::console {

class NodeStatusFeed {
 public:
  explicit NodeStatusFeed(client::ClientOptions options);
  ~NodeStatusFeed();
  NodeStatusFeed(const NodeStatusFeed&) = delete;
  NodeStatusFeed& operator=(const NodeStatusFeed&) = delete;

  // The newest status in `slot` (a node's --status-slot, by default its display).
  std::optional<node::NodeStatus> status(std::uint32_t slot) const;

 private:
  void loop();

  client::ClientOptions options_;
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  bool stopping_ = false;
  std::vector<std::optional<node::NodeStatus>> statuses_;
  std::thread thread_;
};

}  // namespace aquapool::console
