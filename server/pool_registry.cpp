#include "server/pool_registry.hpp"

#include <algorithm>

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

Result<protocol::PoolInfo> PoolRegistry::allocate(const protocol::Allocate& request) {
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
  entries_.push_back(std::make_unique<Entry>(Entry{pools::Pool(info), {}}));
  ids_.emplace(info.name, info.pool_id);
  return info;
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
  const std::uint64_t version = e->pool.commit(batch.ranges, commit_time_ns, batch.present_at_ns);

  CommitUpdate update(e->pool, batch.ranges);
  for (Subscriber* s : e->subscribers) s->on_commit(update);
  return protocol::WriteAck{batch.pool_id, version, commit_time_ns};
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
