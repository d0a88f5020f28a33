#pragma once
// The client's copy of one subscribed pool, readable by a render thread without
// locks.
//
// Threading contract:
//  - The transport's I/O thread is the only writer: it applies snapshots and updates
//    to its own working copy and publishes a complete copy through a triple buffer.
//    The slot it fills is older than the working copy; it copies only the elements
//    that changed since that slot's version, or the whole pool when a snapshot came
//    between (element versions compare only within one history).
//  - ONE reader thread per replica pool calls ReplicaReader::acquire(). It gets the
//    newest published state; the reference stays valid and unchanged until that
//    reader's next acquire(). Client::reader() hands out one ReplicaReader per pool
//    at a time (a second one throws until the first is destroyed), so two threads
//    cannot share a reader by accident. Threads that need the same pool each
//    subscribe through their own Client.
//  - A published state is always the pool as of one version: a commit is published
//    whole or not at all.

#include <atomic>
#include <memory>

#include "client/triple_buffer.hpp"
#include "pools/pool.hpp"

namespace aquapool::client {

class Replica {
 public:
  explicit Replica(const protocol::Snapshot& snapshot);

  // --- writer (I/O thread) ---
  // False when the update is not newer than the replica (already covered by a
  // snapshot); nothing is published then.
  bool apply_update(const protocol::Update& update);
  // A snapshot taken after a reconnect. Returns true when its version is older than
  // the replica's: the server lost its state (a restart without journal, another
  // server), so versions restart. The snapshot is published either way.
  bool apply_snapshot(const protocol::Snapshot& snapshot);
  const pools::Pool& working() const { return working_; }

  // --- reader (one thread) ---
  const pools::Pool& acquire() { return published_.acquire().pool; }
  bool claim_reader() { return !reader_claimed_.exchange(true); }
  void release_reader() { reader_claimed_.store(false); }

 private:
  struct Slot {
    pools::Pool pool;
    std::uint64_t history = 0;  // the snapshots applied before it was filled
  };

  pools::Pool working_;
  std::uint64_t history_ = 0;  // snapshots applied since the first
  TripleBuffer<Slot> published_;
  std::atomic<bool> reader_claimed_{false};

  void publish();
};

// The render thread's handle on one replica pool. Move-only; holds the replica
// alive, so it stays usable after an unsubscribe (it then keeps the last state).
class ReplicaReader {
 public:
  explicit ReplicaReader(std::shared_ptr<Replica> replica);
  ReplicaReader(ReplicaReader&& other) noexcept;
  ReplicaReader& operator=(ReplicaReader&& other) noexcept;
  ReplicaReader(const ReplicaReader&) = delete;
  ReplicaReader& operator=(const ReplicaReader&) = delete;
  ~ReplicaReader();

  // The newest state; valid until the next acquire() on this reader.
  const pools::Pool& acquire() { return replica_->acquire(); }

 private:
  std::shared_ptr<Replica> replica_;
};

}  // namespace aquapool::client
