#pragma once
// The server's pools: allocation rules, commits, subscriptions and fan-out. No
// sockets: a subscriber is anything implementing Subscriber, so the rules are unit
// tested without a network. Rights are checked by the caller (the session), which
// knows the role. Not thread-safe: the server runs one I/O thread.

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "pools/journal_format.hpp"
#include "pools/pool.hpp"
#include "protocol/messages.hpp"
#include "server/change_history.hpp"

namespace aquapool::server {

using SharedBytes = std::shared_ptr<const protocol::Bytes>;
class SendBatch;

// The Update of one commit, encoded at most once however many subscribers send it.
class CommitUpdate {
 public:
  CommitUpdate(const pools::Pool& pool, std::span<const protocol::ElementRange> ranges)
      : pool_(pool), ranges_(ranges) {}

  const pools::Pool& pool() const { return pool_; }
  std::span<const protocol::ElementRange> ranges() const { return ranges_; }
  // The framed Update (request id 0), encoded on first use.
  const SharedBytes& frame();
  bool encoded() const { return frame_ != nullptr; }
  // Where the subscribers' sends go together (server/send_batch.hpp; opaque here): set
  // for the fan-out, after the writer has had its own update and its ack. Null: each
  // subscriber sends at once.
  void send_through(SendBatch& batch) { batch_ = &batch; }
  SendBatch* batch() const { return batch_; }

 private:
  const pools::Pool& pool_;
  std::span<const protocol::ElementRange> ranges_;
  SharedBytes frame_;
  SendBatch* batch_ = nullptr;
};

class Subscriber {
 public:
  virtual ~Subscriber() = default;
  // Called once per commit of a subscribed pool. Must not (un)subscribe anyone.
  virtual void on_commit(CommitUpdate& update) = 0;
};

// What the registry must not forget (server/journal.hpp implements it). Each call
// comes before the change it records takes effect, and an error returned stops the
// change: nothing is acknowledged that is not recorded.
class CommitLog {
 public:
  virtual ~CommitLog() = default;
  virtual std::optional<protocol::Error> pool_created(const protocol::PoolInfo& info, std::string_view owner) = 0;
  virtual std::optional<protocol::Error> committed(const protocol::WriteBatch& batch, std::uint64_t version,
                                                   std::int64_t commit_time_ns) = 0;
};

template <typename T>
using Result = std::variant<T, protocol::Error>;

class PoolRegistry {
 public:
  explicit PoolRegistry(std::uint32_t max_message_size);

  // Every later allocation and commit is recorded there first; null records nothing.
  void set_log(CommitLog* log) { log_ = log; }

  // Creates the pool, or returns the existing one if kind and shape match
  // (pool_exists otherwise). Shapes are checked by resolve_pool_shape. owner names
  // the allocating client ("" for the config's pools).
  Result<protocol::PoolInfo> allocate(const protocol::Allocate& request, std::string_view owner = {});
  // How many pools `owner` allocated (the per-client quota counts these).
  std::size_t owned_by(std::string_view owner) const;
  const std::string& owner(std::uint32_t pool_id) const;  // pool_id must exist

  // Restoring at start, before anyone connects, recording nothing. Each throws
  // std::runtime_error naming what does not fit: a pool id out of order, a shape
  // resolve_pool_shape refuses, a commit to an unknown pool or one that skips versions.
  void restore(pools::PoolState state);
  void replay(const pools::PoolCreated& created);
  // A commit at or below the pool's version is already in the state and is skipped.
  void replay(const pools::CommitRecord& commit);

  const pools::Pool* find(std::string_view name) const;
  const pools::Pool* find(std::uint32_t pool_id) const;
  std::vector<protocol::PoolInfo> list() const;

  // Validates, records (CommitLog) and applies the batch as one version. Returns the
  // ack or the error; nobody is told yet, so the caller can acknowledge before it
  // publishes, as Redis replies to the publisher before it fans out.
  Result<protocol::WriteAck> commit(const protocol::WriteBatch& batch, std::int64_t commit_time_ns);
  // Hands the update of the commit just made (`update`, of that pool and batch) to
  // every subscriber of its pool but `except`, which the caller served itself.
  void publish(CommitUpdate& update, const Subscriber* except = nullptr);

  // What a subscriber resuming from `request.held_version` starts with: the changes
  // since then, or a full snapshot when this registry's history does not reach back
  // (or request.history_id is not this registry's). nullopt for an unknown pool.
  // The caller checks rights and subscribes.
  std::optional<protocol::Resumed> resume(const protocol::Resume& request) const;
  // Random, fixed for this registry's life, never 0: which server run a version
  // number belongs to.
  std::uint64_t history_id() const { return history_id_; }

  void subscribe(std::uint32_t pool_id, Subscriber& subscriber);
  void unsubscribe(std::uint32_t pool_id, Subscriber& subscriber);
  void unsubscribe_all(Subscriber& subscriber);
  std::size_t subscriber_count(std::uint32_t pool_id) const;

 private:
  struct Entry {
    pools::Pool pool;
    std::string owner;
    std::vector<Subscriber*> subscribers;
    ChangeHistory history;
  };
  Entry* entry(std::uint32_t pool_id);
  void add(pools::Pool pool, std::string owner);
  void check_restorable(const protocol::PoolInfo& info) const;

  std::uint32_t max_message_size_;
  CommitLog* log_ = nullptr;
  std::uint64_t history_id_;
  std::vector<std::unique_ptr<Entry>> entries_;  // pool id = index + 1
  std::map<std::string, std::uint32_t, std::less<>> ids_;
};

}  // namespace aquapool::server
