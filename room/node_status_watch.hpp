#pragma once
// Follows a room's node-status pool (node/node_status.hpp) from aquapoold, for `room
// up` (has every display drawn since I started it?), `room status` (fps, drawn
// version, missed presents per display) and the room bench (has the restarted node
// drawn yet?). A status counts as fresh only once it changed after the watch began:
// the pool outlives its nodes (aquapoold's journal keeps it), so what it held at the
// start may be a previous run's.

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "client/client.hpp"
#include "node/node_status.hpp"

namespace aquapool::room {

class NodeStatusWatch {
 public:
  // Connects to aquapoold at HOST:PORT and waits, until `deadline`, for the pool: the
  // nodes allocate it, so it exists once the first node has started. Throws
  // std::runtime_error naming the server when either does not happen in time.
  NodeStatusWatch(const std::string& server, const std::string& token, std::chrono::steady_clock::time_point deadline);
  ~NodeStatusWatch();

  // The newest status of each slot, nullopt for one never written.
  std::vector<std::optional<node::NodeStatus>> latest() const;

  // A slot's status that changed since the watch began (or since forget(slot)) and
  // satisfies `drawn`.
  using Predicate = std::function<bool(const node::NodeStatus&)>;
  // Waits until each of `slots` has one, or `deadline`; returns the slots still
  // without one.
  std::vector<std::uint32_t> wait_fresh(const std::vector<std::uint32_t>& slots, const Predicate& drawn,
                                        std::chrono::steady_clock::time_point deadline);
  // What the slot held so far no longer counts as fresh.
  void forget(std::uint32_t slot);

 private:
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::vector<std::optional<node::NodeStatus>> latest_;
  std::vector<std::vector<node::NodeStatus>> fresh_;  // per slot, changes since it was forgotten
  std::unique_ptr<client::Client> client_;
};

}  // namespace aquapool::room
