#include "client/replica.hpp"

#include <stdexcept>

namespace aquapool::client {

namespace {

pools::Pool pool_from(const protocol::Snapshot& snapshot) {
  pools::Pool pool(snapshot.pool);
  pool.apply_snapshot(snapshot);
  return pool;
}

}  // namespace

Replica::Replica(const protocol::Snapshot& snapshot) : working_(pool_from(snapshot)), published_(Slot{working_, 0}) {}

bool Replica::apply_update(const protocol::Update& update) {
  if (!working_.apply_update(update)) return false;
  publish();
  return true;
}

bool Replica::apply_snapshot(const protocol::Snapshot& snapshot) {
  const bool epoch_changed = snapshot.pool.version < working_.version();
  working_.apply_snapshot(snapshot);
  history_ += 1;
  publish();
  return epoch_changed;
}

void Replica::publish() {
  // The back slot is one or more publications old: within one history it takes only
  // the elements it missed (a sparse commit to a big pool copies a few bytes).
  auto& back = published_.back();
  if (back.history == history_) {
    back.pool.catch_up_to(working_);
  } else {
    back.pool = working_;
    back.history = history_;
  }
  published_.publish();
}

ReplicaReader::ReplicaReader(std::shared_ptr<Replica> replica) : replica_(std::move(replica)) {
  if (!replica_->claim_reader()) {
    throw std::logic_error("pool '" + replica_->working().info().name +
                           "' already has a ReplicaReader; the replica allows one reader thread per pool");
  }
}

ReplicaReader::ReplicaReader(ReplicaReader&& other) noexcept : replica_(std::move(other.replica_)) {}

ReplicaReader& ReplicaReader::operator=(ReplicaReader&& other) noexcept {
  if (this != &other) {
    if (replica_) replica_->release_reader();
    replica_ = std::move(other.replica_);
  }
  return *this;
}

ReplicaReader::~ReplicaReader() {
  if (replica_) replica_->release_reader();
}

}  // namespace aquapool::client
