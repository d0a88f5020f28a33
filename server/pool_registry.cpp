#include "server/pool_registry.hpp"

#include <algorithm>
#include <stdexcept>
#include <random>

#include "pools/elements.hpp"
#include "protocol/codec.hpp"
#include "server/pool_shape.hpp"

namespace aquapool::server {

using protocol::ErrorCode;

const SharedBytes& CommitUpdate::frame() {
  if (!frame_) {
    // Merge the batch's ranges into maximal runs of distinct elements, so that
    // overlapping ranges travel once and the update never outgrows the limits that
    // resolve_pool_shape checked.
    pools::DirtySet changed(pool_.element_count());
    changed.mark(ranges_);
    protocol::Envelope envelope{0, changed.take_update(pool_)};
    frame_ = std::make_shared<const protocol::Bytes>(protocol::encode(envelope));
  }
  return frame_;
}

namespace {

std::uint64_t fresh_history_id() {
  std::random_device device;
  std::uint64_t id = 0;
  while (id == 0) id = (std::uint64_t{device()} << 32) | device();
  return id;
}

}  // namespace

PoolRegistry::PoolRegistry(std::uint32_t max_message_size)
    : max_message_size_(max_message_size), history_id_(fresh_history_id()) {}

Result<protocol::PoolInfo> PoolRegistry::allocate(const protocol::Allocate& request, std::string_view owner) {
  if (request.name.empty()) return protocol::Error{ErrorCode::InvalidArgument, "pool name is empty"};
  std::optional<protocol::Error> error;
  const std::uint32_t size =
      resolve_pool_shape(request.kind, request.element_size, request.element_count, max_message_size_, error);
  if (error) return *error;

  if (const pools::Pool* existing = find(request.name)) {
    const auto& info = existing->info();
    if (info.kind != request.kind || info.element_size != size || info.element_count != request.element_count) {
      return protocol::Error{ErrorCode::PoolExists,
                             "pool '" + request.name + "' exists as " + std::to_string(info.element_count) + " " +
                                 std::string(pools::kind_name(info.kind)) + " elements of " +
                                 std::to_string(info.element_size) + " bytes, not " +
                                 std::to_string(request.element_count) + " " +
                                 std::string(pools::kind_name(request.kind)) + " elements of " +
                                 std::to_string(size) + " bytes"};
    }
    return info;
  }

  protocol::PoolInfo info;
  info.pool_id = static_cast<std::uint32_t>(entries_.size() + 1);
  info.name = request.name;
  info.kind = request.kind;
  info.element_size = size;
  info.element_count = request.element_count;
  if (log_ != nullptr) {
    if (auto log_error = log_->pool_created(info, owner)) return *log_error;
  }
  add(pools::Pool(info), std::string(owner));
  return info;
}

void PoolRegistry::add(pools::Pool pool, std::string owner) {
  const auto id = pool.info().pool_id;
  ids_.emplace(pool.info().name, id);
  const std::uint32_t element_count = pool.info().element_count;
  entries_.push_back(std::make_unique<Entry>(Entry{std::move(pool), std::move(owner), {}, ChangeHistory(element_count)}));
}

std::size_t PoolRegistry::owned_by(std::string_view owner) const {
  return static_cast<std::size_t>(
      std::count_if(entries_.begin(), entries_.end(), [&](const auto& e) { return e->owner == owner; }));
}

const std::string& PoolRegistry::owner(std::uint32_t pool_id) const { return entries_.at(pool_id - 1)->owner; }

void PoolRegistry::check_restorable(const protocol::PoolInfo& info) const {
  const std::string what = "pool '" + info.name + "' (id " + std::to_string(info.pool_id) + ")";
  if (info.pool_id != entries_.size() + 1) {
    throw std::runtime_error(what + " is out of order: the next pool id is " + std::to_string(entries_.size() + 1));
  }
  if (info.name.empty() || ids_.contains(info.name)) throw std::runtime_error(what + ": the name is empty or taken");
  std::optional<protocol::Error> error;
  const auto size = resolve_pool_shape(info.kind, info.element_size, info.element_count, max_message_size_, error);
  if (error) throw std::runtime_error(what + ": " + error->message);
  if (size != info.element_size) {
    throw std::runtime_error(what + ": element size " + std::to_string(info.element_size) + " resolves to " +
                             std::to_string(size));
  }
}

void PoolRegistry::restore(pools::PoolState state) {
  check_restorable(state.info);
  try {
    add(pools::Pool(state.info, state.commit_time_ns, state.present_at_ns, std::move(state.data),
                    std::move(state.element_versions)),
        std::move(state.owner));
  } catch (const protocol::ProtocolError& e) {
    throw std::runtime_error(e.what());
  }
}

void PoolRegistry::replay(const pools::PoolCreated& created) {
  if (const pools::Pool* existing = find(created.info.pool_id); existing != nullptr) {
    // Already in the snapshot the journal was compacted into.
    if (existing->info().name == created.info.name) return;
    throw std::runtime_error("pool id " + std::to_string(created.info.pool_id) + " is '" + existing->info().name +
                             "' in the snapshot but '" + created.info.name + "' in the journal");
  }
  protocol::PoolInfo info = created.info;
  info.version = 0;
  check_restorable(info);
  add(pools::Pool(info), created.owner);
}

void PoolRegistry::replay(const pools::CommitRecord& commit) {
  Entry* e = entry(commit.pool_id);
  if (e == nullptr) throw std::runtime_error("a commit to pool id " + std::to_string(commit.pool_id) + ", which does not exist");
  const auto current = e->pool.version();
  if (commit.version <= current) return;
  const std::string what = "pool '" + e->pool.info().name + "': commit of version " + std::to_string(commit.version);
  if (commit.version != current + 1) {
    throw std::runtime_error(what + " follows version " + std::to_string(current) + ": versions are missing");
  }
  if (auto error = e->pool.validate(commit.ranges)) throw std::runtime_error(what + ": " + error->message);
  e->pool.commit(commit.ranges, commit.commit_time_ns, commit.present_at_ns);
}

const pools::Pool* PoolRegistry::find(std::string_view name) const {
  const auto it = ids_.find(name);
  return it == ids_.end() ? nullptr : find(it->second);
}

const pools::Pool* PoolRegistry::find(std::uint32_t pool_id) const {
  if (pool_id == 0 || pool_id > entries_.size()) return nullptr;
  return &entries_[pool_id - 1]->pool;
}

PoolRegistry::Entry* PoolRegistry::entry(std::uint32_t pool_id) {
  if (pool_id == 0 || pool_id > entries_.size()) return nullptr;
  return entries_[pool_id - 1].get();
}

std::vector<protocol::PoolInfo> PoolRegistry::list() const {
  std::vector<protocol::PoolInfo> infos;
  infos.reserve(entries_.size());
  for (const auto& e : entries_) infos.push_back(e->pool.info());
  return infos;
}

Result<protocol::WriteAck> PoolRegistry::commit(const protocol::WriteBatch& batch, std::int64_t commit_time_ns) {
  Entry* e = entry(batch.pool_id);
  if (e == nullptr) {
    return protocol::Error{ErrorCode::UnknownPool, "pool id " + std::to_string(batch.pool_id) + " does not exist"};
  }
  if (auto error = e->pool.validate(batch.ranges)) return *error;
  if (log_ != nullptr) {
    if (auto log_error = log_->committed(batch, e->pool.version() + 1, commit_time_ns)) return *log_error;
  }
  const std::uint64_t version = e->pool.commit(batch.ranges, commit_time_ns, batch.present_at_ns);
  e->history.record(version, batch.ranges);
  return protocol::WriteAck{batch.pool_id, version, commit_time_ns};
}

void PoolRegistry::publish(CommitUpdate& update, const Subscriber* except) {
  Entry* e = entry(update.pool().info().pool_id);
  if (e == nullptr) return;
  for (Subscriber* s : e->subscribers) {
    if (s != except) s->on_commit(update);
  }
}

std::optional<protocol::Resumed> PoolRegistry::resume(const protocol::Resume& request) const {
  if (request.pool_id == 0 || request.pool_id > entries_.size()) return std::nullopt;
  const Entry& e = *entries_[request.pool_id - 1];
  protocol::Resumed resumed;
  resumed.history_id = history_id_;
  resumed.held_version = request.held_version;
  pools::DirtySet changed(e.pool.element_count());
  if (request.history_id == history_id_ &&
      e.history.changes_since(request.held_version, e.pool.version(), changed)) {
    resumed.mode = protocol::ResumeMode::Changes;
    resumed.update = changed.take_update(e.pool);
  } else {
    resumed.mode = protocol::ResumeMode::FullSnapshot;
    changed.mark_all(e.pool.element_count());
    resumed.update = changed.take_update(e.pool);
    resumed.update.commits = 0;
  }
  return resumed;
}

void PoolRegistry::subscribe(std::uint32_t pool_id, Subscriber& subscriber) {
  Entry* e = entry(pool_id);
  if (e == nullptr) return;
  if (std::find(e->subscribers.begin(), e->subscribers.end(), &subscriber) == e->subscribers.end()) {
    e->subscribers.push_back(&subscriber);
  }
}

void PoolRegistry::unsubscribe(std::uint32_t pool_id, Subscriber& subscriber) {
  if (Entry* e = entry(pool_id)) std::erase(e->subscribers, &subscriber);
}

void PoolRegistry::unsubscribe_all(Subscriber& subscriber) {
  for (auto& e : entries_) std::erase(e->subscribers, &subscriber);
}

std::size_t PoolRegistry::subscriber_count(std::uint32_t pool_id) const {
  if (pool_id == 0 || pool_id > entries_.size()) return 0;
  return entries_[pool_id - 1]->subscribers.size();
}

}  // namespace aquapool::server
