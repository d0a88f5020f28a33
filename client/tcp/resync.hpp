#pragma once
// The pools a TCP client holds, by name, and the state machine that brings them back
// after every (re)connect: attach each again (re-allocate the ones this client
// allocated, which the server treats as attach when they exist), then resume each
// subscription from the version it holds (docs/PROTOCOL.md, "Resuming a
// subscription"). A resume with the changes since that version raises on_update, one
// with a full snapshot raises on_snapshot(after_reconnect = true); nothing of a new
// connection reaches a subscription before that.
//
// Events in, steps out, no sockets, no clock, no handlers run here: the owner
// (client/tcp_transport.cpp) sends the requests a step asks for and feeds their
// replies back (attach_reply, resume_reply), raises the deliveries in order, logs the
// notes, and calls retry() once retry_after has passed. A pool that cannot be
// brought back (a restarted server without journal has it only once its writer
// allocates it again) is retried with backoff, doubling from `retry_initial` to
// `retry_max`, while the rest of the connection works. The connection may serve
// callers once every pool was tried (Steps::ready).
//
// Not thread-safe: the owner calls it from its I/O thread only.

#include <chrono>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <unordered_map>
#include <variant>
#include <vector>

#include "client/transport.hpp"
#include "protocol/messages.hpp"

namespace aquapool::client::tcp {

// A request the machine needs sent; its reply goes to attach_reply (for an Attach or
// an Allocate) or resume_reply (for a Resume) with the same pool name.
struct ResyncRequest {
  std::string pool;
  protocol::Message request;
};

// A subscription's snapshot: on subscribing, and after a reconnect the server had no
// history for.
struct SnapshotDelivery {
  protocol::Snapshot snapshot;
  bool after_reconnect = false;
};

// One call of a subscription's handlers.
struct Delivery {
  std::string pool;
  std::shared_ptr<const SubscriptionHandlers> handlers;
  std::variant<SnapshotDelivery, protocol::Update> data;

  // Calls on_snapshot or on_update.
  void raise() const;
};

// What happened, for the owner's log.
struct ResyncNote {
  enum class Level { Info, Warning };
  Level level = Level::Info;
  std::string text;
};

struct Steps {
  std::vector<ResyncRequest> send;
  std::vector<Delivery> deliver;
  std::vector<ResyncNote> notes;
  bool ready = false;  // every pool was tried once on this connection
  std::optional<std::chrono::milliseconds> retry_after;  // some pools failed: call retry() then
};

class Resync {
 public:
  Resync(std::chrono::milliseconds retry_initial, std::chrono::milliseconds retry_max);

  // --- the replies to callers' requests on a ready connection ---

  // An Attach or Allocate was answered: the pool is attached on this connection and
  // is brought back after every reconnect, by Allocate when `allocated` is set.
  void attached(const protocol::PoolInfo& info, std::optional<protocol::Allocate> allocated);
  // The first Resume (history id 0) of a subscription was answered: the snapshot for
  // on_snapshot(after_reconnect = false). Pushed updates for the pool count from now.
  Delivery subscribed(const std::string& pool, SubscriptionHandlers handlers, const protocol::Resumed& resumed);
  void unsubscribed(const std::string& pool);
  // The handlers a pushed update goes to (null when no subscription of this
  // connection has its pool id: an update in flight when we unsubscribed); the update
  // counts as held.
  std::shared_ptr<const SubscriptionHandlers> pushed(const protocol::Update& update);
  // The pool's id on this connection; nullopt while it is not attached on it.
  std::optional<std::uint32_t> pool_id(const std::string& pool) const;
  // Whether a subscription is resumed on this connection (its updates may come at any
  // time).
  bool subscribed_any() const;

  // --- the connection's events ---

  // The handshake succeeded: attach every pool again.
  Steps connected();
  Steps attach_reply(const std::string& pool, const protocol::Message& reply);
  Steps resume_reply(const std::string& pool, const protocol::Message& reply);
  // retry_after has passed: try the pools that failed again.
  Steps retry();
  // The connection closed: every pool is detached, and replies still due from it
  // are ignored.
  void closed();

 private:
  enum class PoolState { Detached, Attaching, Resuming, Attached };

  // A subscription and where it resumes from.
  struct Subscription {
    std::shared_ptr<const SubscriptionHandlers> handlers;
    std::uint64_t history_id = 0;  // the server run its versions belong to
    std::uint64_t held_version = 0;
  };

  struct Pool {
    protocol::PoolInfo info;
    PoolState state = PoolState::Detached;
    std::optional<protocol::Allocate> allocated;
    std::optional<Subscription> subscription;
  };

  // Sends an Attach or Allocate for every detached pool.
  void attach_detached(Steps& steps);
  // After a reply: ready once nothing is in flight, and a retry when pools failed.
  void settle(Steps& steps);

  std::chrono::milliseconds retry_initial_;
  std::chrono::milliseconds retry_max_;
  std::chrono::milliseconds retry_delay_;
  bool connected_ = false;
  bool ready_ = false;
  std::map<std::string, Pool> pools_;  // never erased, so the pointers below stay valid
  std::unordered_map<std::uint32_t, Pool*> subscribed_by_id_;  // resumed on this connection
};

}  // namespace aquapool::client::tcp
