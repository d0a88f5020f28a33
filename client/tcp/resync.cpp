#include "client/tcp/resync.hpp"

#include <algorithm>

namespace aquapool::client::tcp {

using protocol::Message;

namespace {

// A full Resumed update in the form the handlers take.
protocol::Snapshot as_snapshot(protocol::PoolInfo info, const protocol::Update& update) {
  info.version = update.version;
  protocol::Snapshot snapshot{info, update.commit_time_ns, update.present_at_ns,
                              protocol::Bytes(std::size_t{info.element_count} * info.element_size)};
  for (const auto& range : update.ranges) {
    const auto offset = std::size_t{range.first} * info.element_size;
    if (offset + range.bytes.size() > snapshot.data.size()) continue;  // not this pool's shape
    std::copy(range.bytes.begin(), range.bytes.end(), snapshot.data.begin() + static_cast<std::ptrdiff_t>(offset));
  }
  return snapshot;
}

std::string describe(const Message& reply) {
  if (const auto* error = std::get_if<protocol::ErrorMessage>(&reply)) {
    return std::string(protocol::error_code_name(error->code)) + ": " + error->message;
  }
  return "unexpected " + std::string(protocol::message_type_name(protocol::type_of(reply)));
}

}  // namespace

void Delivery::raise() const {
  if (const auto* snapshot = std::get_if<SnapshotDelivery>(&data)) {
    handlers->on_snapshot(snapshot->snapshot, snapshot->after_reconnect);
  } else {
    handlers->on_update(std::get<protocol::Update>(data));
  }
}

Resync::Resync(std::chrono::milliseconds retry_initial, std::chrono::milliseconds retry_max)
    : retry_initial_(retry_initial), retry_max_(retry_max), retry_delay_(retry_initial) {}

void Resync::attached(const protocol::PoolInfo& info, std::optional<protocol::Allocate> allocated) {
  auto& pool = pools_[info.name];
  pool.info = info;
  if (allocated) pool.allocated = std::move(allocated);
  // A pool being brought back, or a subscription waiting to resume, is left to its
  // resync step: marking it attached here would skip the Resume.
  if (pool.state == PoolState::Detached && !pool.subscription) pool.state = PoolState::Attached;
}

Delivery Resync::subscribed(const std::string& pool_name, SubscriptionHandlers handlers,
                            const protocol::Resumed& resumed) {
  auto& pool = pools_[pool_name];
  auto snapshot = as_snapshot(pool.info, resumed.update);
  auto shared = std::make_shared<const SubscriptionHandlers>(std::move(handlers));
  pool.subscription = Subscription{shared, resumed.history_id, snapshot.pool.version};
  subscribed_by_id_[pool.info.pool_id] = &pool;
  return {pool_name, std::move(shared), SnapshotDelivery{std::move(snapshot), false}};
}

void Resync::unsubscribed(const std::string& pool_name) {
  const auto it = pools_.find(pool_name);
  if (it == pools_.end()) return;
  it->second.subscription.reset();
  subscribed_by_id_.erase(it->second.info.pool_id);
}

std::shared_ptr<const SubscriptionHandlers> Resync::pushed(const protocol::Update& update) {
  const auto it = subscribed_by_id_.find(update.pool_id);
  if (it == subscribed_by_id_.end() || !it->second->subscription) return nullptr;
  auto& subscription = *it->second->subscription;
  subscription.held_version = std::max(subscription.held_version, update.version);
  return subscription.handlers;
}

bool Resync::subscribed_any() const { return !subscribed_by_id_.empty(); }

std::optional<std::uint32_t> Resync::pool_id(const std::string& pool_name) const {
  const auto it = pools_.find(pool_name);
  if (it == pools_.end()) return std::nullopt;
  const auto state = it->second.state;
  if (state != PoolState::Attached && state != PoolState::Resuming) return std::nullopt;
  return it->second.info.pool_id;
}

Steps Resync::connected() {
  connected_ = true;
  ready_ = false;
  retry_delay_ = retry_initial_;
  Steps steps;
  attach_detached(steps);
  settle(steps);
  return steps;
}

Steps Resync::attach_reply(const std::string& pool_name, const Message& reply) {
  Steps steps;
  const auto it = pools_.find(pool_name);
  if (!connected_ || it == pools_.end() || it->second.state != PoolState::Attaching) return steps;
  auto& pool = it->second;
  if (const auto* info = std::get_if<protocol::PoolInfo>(&reply)) {
    pool.info = *info;
    if (const auto& sub = pool.subscription) {
      pool.state = PoolState::Resuming;
      steps.send.push_back({pool_name, protocol::Resume{info->pool_id, sub->history_id, sub->held_version}});
    } else {
      pool.state = PoolState::Attached;
    }
  } else {
    pool.state = PoolState::Detached;
    steps.notes.push_back({ResyncNote::Level::Warning,
                           "pool '" + pool_name + "' could not be re-attached: " + describe(reply) + "; retrying"});
  }
  settle(steps);
  return steps;
}

Steps Resync::resume_reply(const std::string& pool_name, const Message& reply) {
  Steps steps;
  const auto it = pools_.find(pool_name);
  if (!connected_ || it == pools_.end() || it->second.state != PoolState::Resuming) return steps;
  auto& pool = it->second;
  const auto* resumed = std::get_if<protocol::Resumed>(&reply);
  if (resumed == nullptr) {
    pool.state = PoolState::Detached;  // try the whole pool again
    steps.notes.push_back({ResyncNote::Level::Warning,
                           "could not resubscribe to '" + pool_name + "': " + describe(reply) + "; retrying"});
    settle(steps);
    return steps;
  }
  pool.state = PoolState::Attached;
  if (pool.subscription) {  // not unsubscribed meanwhile
    auto& sub = *pool.subscription;
    subscribed_by_id_[pool.info.pool_id] = &pool;
    sub.history_id = resumed->history_id;
    const auto& update = resumed->update;
    if (resumed->mode == protocol::ResumeMode::Changes) {
      steps.notes.push_back({ResyncNote::Level::Info, "resumed '" + pool_name + "' at version " +
                                                          std::to_string(update.version) + " from " +
                                                          std::to_string(resumed->held_version) + ": " +
                                                          std::to_string(update.commits) + " commits, " +
                                                          std::to_string(update.ranges.size()) + " changed ranges"});
      sub.held_version = std::max(sub.held_version, update.version);
      steps.deliver.push_back({pool_name, sub.handlers, update});
    } else {
      steps.notes.push_back({ResyncNote::Level::Info,
                             "'" + pool_name + "' resumed with a full snapshot at version " +
                                 std::to_string(update.version) + " (the server has no history back to version " +
                                 std::to_string(resumed->held_version) + ")"});
      auto snapshot = as_snapshot(pool.info, update);
      sub.held_version = snapshot.pool.version;
      steps.deliver.push_back({pool_name, sub.handlers, SnapshotDelivery{std::move(snapshot), true}});
    }
  }
  settle(steps);
  return steps;
}

Steps Resync::retry() {
  Steps steps;
  if (!connected_) return steps;
  attach_detached(steps);
  settle(steps);
  return steps;
}

void Resync::closed() {
  connected_ = false;
  ready_ = false;
  for (auto& [name, pool] : pools_) pool.state = PoolState::Detached;
  subscribed_by_id_.clear();
}

void Resync::attach_detached(Steps& steps) {
  for (auto& [name, pool] : pools_) {
    if (pool.state != PoolState::Detached) continue;
    pool.state = PoolState::Attaching;
    steps.send.push_back({name, pool.allocated ? Message{*pool.allocated} : Message{protocol::Attach{name}}});
  }
}

void Resync::settle(Steps& steps) {
  const auto in_state = [this](PoolState state) {
    return std::any_of(pools_.begin(), pools_.end(), [state](const auto& p) { return p.second.state == state; });
  };
  if (in_state(PoolState::Attaching) || in_state(PoolState::Resuming)) return;
  if (!ready_) {
    ready_ = true;
    steps.ready = true;
  }
  if (in_state(PoolState::Detached)) {
    steps.retry_after = retry_delay_;
    retry_delay_ = std::min(retry_delay_ * 2, retry_max_);
  }
}

}  // namespace aquapool::client::tcp
