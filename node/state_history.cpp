#include "node/state_history.hpp"

namespace aquapool::node {

void StateHistory::push(PoolVersionPtr version) {
  std::lock_guard lock(mutex_);
  if (!versions_.empty() && version->version <= versions_.back()->version) {
    // A reconnect to a server that lost its state restarts versions: start over.
    if (version->version < versions_.front()->version) versions_.clear();
    else return;
  }
  versions_.push_back(std::move(version));
  if (versions_.size() > capacity_) versions_.pop_front();
}

PoolVersionPtr StateHistory::newest() const {
  std::lock_guard lock(mutex_);
  return versions_.empty() ? nullptr : versions_.back();
}

PoolVersionPtr StateHistory::newest_stamped_before(std::int64_t time_ns) const {
  std::lock_guard lock(mutex_);
  for (auto it = versions_.rbegin(); it != versions_.rend(); ++it) {
    if ((*it)->present_at_ns <= time_ns) return *it;
  }
  return nullptr;
}

PoolVersionPtr StateHistory::at_version(std::uint64_t version) const {
  std::lock_guard lock(mutex_);
  for (auto it = versions_.rbegin(); it != versions_.rend(); ++it) {
    if ((*it)->version <= version) return *it;
  }
  return nullptr;
}

}  // namespace aquapool::node
